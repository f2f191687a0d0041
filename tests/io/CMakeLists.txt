rockshed_add_test_suite(test_io
  SOURCES test_toml_reader.cpp test_json_writer.cpp test_output_file.cpp test_case_reader.cpp test_report.cpp test_dem_case_reader.cpp
  test_data_table.cpp test_wave_speed_report.cpp test_cushion_sources.cpp test_compare_report.cpp
  test_packing_cache.cpp
  LIBS rockshed::io)
include(${CMAKE_CURRENT_SOURCE_DIR}/studies.cmake OPTIONAL) # issue 6: parameter studies, Monte Carlo
