rockshed_add_test_suite(test_core
  SOURCES test_geometry.cpp test_impact_model.cpp test_wave_speed_regression.cpp test_design_formulas.cpp
  LIBS rockshed::core)
include(${CMAKE_CURRENT_SOURCE_DIR}/studies.cmake OPTIONAL) # issue 6: parameter studies, Monte Carlo
