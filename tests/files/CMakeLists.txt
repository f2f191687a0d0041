# The files test suite: the atomic writer and output sets, the packing cache.
rockshed_add_test_suite(test_files
  SOURCES
    test_file_name.cpp
    test_output_file.cpp
    test_packing_cache.cpp
  LIBS rockshed::files)
