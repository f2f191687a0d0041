rockshed_add_test_suite(test_core
  SOURCES test_geometry.cpp test_impact_model.cpp
  LIBS rockshed::core)
