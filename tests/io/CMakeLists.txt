# The io test suite: one file per source unit (case readers from TOML given inline,
# reports from hand-built results), and the reference-data regressions (tests/data/).
rockshed_add_test_suite(test_io
  SOURCES
    # case files
    test_toml_reader.cpp
    test_case_schema.cpp
    test_case_schema_check.cpp
    test_case_file.cpp
    test_case_reader.cpp
    test_cushion_sources.cpp
    test_plausibility.cpp
    test_dem_case_reader.cpp
    test_dem_run_case_reader.cpp
    test_study_reader.cpp
    test_data_table.cpp
    test_case_table.cpp
    # reports
    test_number_format.cpp
    test_json_writer.cpp
    test_report_format.cpp
    test_report_table.cpp
    test_report.cpp
    test_compare_report.cpp
    test_wave_speed_report.cpp
    test_dem_pack_report.cpp
    test_dem_run_report.cpp
    test_study_report.cpp
    test_figures.cpp
    test_html_report.cpp
    test_vtk_writer.cpp
    test_speed_error.cpp
    # files
    test_output_file.cpp
    test_packing_cache.cpp
    # reference data: the paper's case files against its tables
    test_paper_examples.cpp
  LIBS rockshed::io)
