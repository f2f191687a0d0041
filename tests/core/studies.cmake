# Issue 6: parameter studies and Monte Carlo.
target_sources(test_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/test_uncertainty.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_study_parameters.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_parallel.cpp)
