# The report test suite: one file per source unit, each report mapped from a hand-built
# result and rendered.
rockshed_add_test_suite(test_report
  SOURCES
    test_number_format.cpp
    test_json_writer.cpp
    test_report_format.cpp
    test_report_table.cpp
    test_column_table.cpp
    test_report.cpp
    test_finite_cushion_report.cpp
    test_compare_report.cpp
    test_wave_speed_report.cpp
    test_dem_pack_report.cpp
    test_dem_run_report.cpp
    test_dem3d_report.cpp
    test_batch_report.cpp
    test_uncertainty_report.cpp
    test_figures.cpp
    test_html_report.cpp
    test_case_report.cpp
    test_vtk_writer.cpp
    test_speed_error.cpp
  LIBS rockshed::report)
