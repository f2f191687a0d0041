# The input test suite: one file per source unit (case readers fed TOML inline), and the
# reference-data regressions (the paper's case files against its tables, tests/data/).
rockshed_add_test_suite(test_input
  SOURCES
    test_toml_reader.cpp
    test_toml_syntax.cpp
    test_case_schema.cpp
    test_case_schema_check.cpp
    test_case_file.cpp
    test_case_reader.cpp
    test_settings_fields.cpp
    test_cushion_sources.cpp
    test_plausibility.cpp
    test_dem_case_reader.cpp
    test_dem_run_case_reader.cpp
    test_dem3d_case_reader.cpp
    test_study_reader.cpp
    test_data_table.cpp
    test_case_table.cpp
    test_paper_examples.cpp
  # test_study_reader renders the batch and Monte Carlo tables of the cases it reads
  LIBS rockshed::input rockshed::report)
