# rockshed::files — the one writer of output files (whole or not at all, an output set
# committed together) and the packing cache. Used by input and report.
add_library(rockshed_files STATIC
  file_name.cpp
  output_file.cpp
  packing_cache.cpp
)
add_library(rockshed::files ALIAS rockshed_files)
target_include_directories(rockshed_files PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(rockshed_files
  PUBLIC rockshed::core rockshed::dem
  PRIVATE fmt::fmt rockshed::warnings)
