# Issue 6: parameter studies and Monte Carlo over the analytical model (pure, no I/O).
find_package(Threads REQUIRED)
target_sources(rockshed_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/study_parameters.cpp
  ${CMAKE_CURRENT_LIST_DIR}/uncertainty.cpp)
target_link_libraries(rockshed_core PUBLIC Threads::Threads)
