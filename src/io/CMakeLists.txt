# rockshed::io — TOML case files in; text, Markdown, CSV and JSON out.
add_library(rockshed_io STATIC
  toml_reader.cpp
  json_writer.cpp
  case_schema.cpp
  case_schema_check.cpp
  case_file.cpp
  case_reader.cpp
  report.cpp
  output_file.cpp
  packing_cache.cpp
  figures.cpp
  html_report.cpp
  speed_error.cpp
  cushion_sources.cpp
  dem_case_reader.cpp
  data_table.cpp
  report_table.cpp
  report_format.cpp
  dem_pack_report.cpp
  number_format.cpp
  wave_speed_report.cpp
  compare_report.cpp
)
add_library(rockshed::io ALIAS rockshed_io)
target_include_directories(rockshed_io
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rockshed_io
  PUBLIC rockshed::core rockshed::dem tomlplusplus::tomlplusplus
  PRIVATE fmt::fmt rockshed::warnings)
include(${CMAKE_CURRENT_SOURCE_DIR}/studies.cmake OPTIONAL) # issue 6: parameter studies, Monte Carlo
include(${CMAKE_CURRENT_SOURCE_DIR}/dem_runs.cmake OPTIONAL) # issue 5: DEM runs
target_compile_definitions(rockshed_io PRIVATE ROCKSHED_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
# The workflows io reads the cases of and renders the results of.
target_link_libraries(rockshed_io PUBLIC rockshed::studies)
