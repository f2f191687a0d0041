rockshed_add_test_suite(test_plot
  SOURCES test_figure.cpp
  LIBS rockshed::plot)
