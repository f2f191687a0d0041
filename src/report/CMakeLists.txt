# rockshed::report — the report document and its one renderer (text, Markdown, CSV,
# JSON), each report's mapping from its result struct, figures as data, HTML and VTK.
add_library(rockshed_report STATIC
  number_format.cpp
  json_writer.cpp
  report_format.cpp
  report_table.cpp
  report.cpp
  finite_cushion_report.cpp
  compare_report.cpp
  wave_speed_report.cpp
  dem_pack_report.cpp
  dem_run_report.cpp
  dem3d_report.cpp
  calibration_report.cpp
  batch_report.cpp
  uncertainty_report.cpp
  figures.cpp
  html_report.cpp
  case_report.cpp
  vtk_writer.cpp
  speed_error.cpp
)
add_library(rockshed::report ALIAS rockshed_report)
target_include_directories(rockshed_report
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rockshed_report
  PUBLIC rockshed::core rockshed::dem rockshed::studies rockshed::input rockshed::files
  PRIVATE fmt::fmt rockshed::warnings)
