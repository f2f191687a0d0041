rockshed_add_test_suite(test_io
  SOURCES test_toml_reader.cpp test_json_writer.cpp test_case_reader.cpp test_report.cpp
  LIBS rockshed::io)
