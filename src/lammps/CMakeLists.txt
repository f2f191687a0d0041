# rockshed::lammps — the block scene written for LAMMPS, run by it, read back. Depends
# on core, dem and fmt (not on input, report or files: the CLI writes the folder through files' output set).
add_library(rockshed_lammps STATIC
  export.cpp
  script.cpp
  import.cpp
  run.cpp
)
add_library(rockshed::lammps ALIAS rockshed_lammps)
target_include_directories(rockshed_lammps
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rockshed_lammps PUBLIC rockshed::dem PRIVATE fmt::fmt rockshed::warnings)
