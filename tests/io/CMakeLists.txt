rockshed_add_test_suite(test_io
  SOURCES test_toml_reader.cpp test_json_writer.cpp test_output_file.cpp test_case_reader.cpp test_report.cpp test_dem_case_reader.cpp
  test_case_schema.cpp test_case_schema_check.cpp test_case_file.cpp test_dem_run_case_reader.cpp
  test_data_table.cpp test_wave_speed_report.cpp test_cushion_sources.cpp test_compare_report.cpp
  test_packing_cache.cpp
  LIBS rockshed::io)
include(${CMAKE_CURRENT_SOURCE_DIR}/studies.cmake OPTIONAL) # issue 6: parameter studies, Monte Carlo
# The reports: the number formatter, the table of formats, the report document and its
# renderer, and each report's mapping from its result struct.
target_sources(test_io PRIVATE test_number_format.cpp test_report_format.cpp test_report_table.cpp
  test_dem_run_report.cpp test_study_report.cpp test_figures.cpp test_html_report.cpp
  test_dem_pack_report.cpp test_speed_error.cpp)
