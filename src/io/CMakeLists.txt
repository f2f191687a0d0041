# rockshed::io — readers (TOML case files, data tables, packing files) and renderers
# (the report document as text, Markdown, CSV, JSON and HTML), and the one writer of
# output files. fmt and toml++ are used here and in the CLI only.
add_library(rockshed_io STATIC
  # case files: one parse, the schema, the readers of each part
  toml_reader.cpp
  case_schema.cpp
  case_schema_check.cpp
  case_file.cpp
  case_reader.cpp
  cushion_sources.cpp
  plausibility.cpp
  dem_case_reader.cpp
  dem_run_case_reader.cpp
  study_reader.cpp
  data_table.cpp
  # reports: the document and its renderer, and each report's mapping
  number_format.cpp
  json_writer.cpp
  report_format.cpp
  report_table.cpp
  report.cpp
  compare_report.cpp
  wave_speed_report.cpp
  dem_pack_report.cpp
  dem_run_report.cpp
  calibration_report.cpp
  study_report.cpp
  figures.cpp
  html_report.cpp
  vtk_writer.cpp
  # the files of the workflows (rockshed::studies): batch cases and speed-against-error scenes
  study_batch.cpp
  case_table.cpp
  speed_error.cpp
  # files: the atomic writer and output sets, the packing cache
  output_file.cpp
  packing_cache.cpp
)
add_library(rockshed::io ALIAS rockshed_io)
target_include_directories(rockshed_io
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rockshed_io
  PUBLIC rockshed::core rockshed::dem rockshed::studies tomlplusplus::tomlplusplus
  PRIVATE fmt::fmt rockshed::warnings)
target_compile_definitions(rockshed_io PRIVATE ROCKSHED_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
