# rockshed::core — the analytical model, block geometry, wave-speed regression,
# design formulas. Depends on nothing but Eigen: it never parses, prints or exits.
add_library(rockshed_core STATIC
  geometry.cpp
  impact_model.cpp
  wave_speed_regression.cpp
  design_formulas.cpp
)
add_library(rockshed::core ALIAS rockshed_core)
target_include_directories(rockshed_core
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rockshed_core PUBLIC Eigen3::Eigen PRIVATE rockshed::warnings)
include(${CMAKE_CURRENT_SOURCE_DIR}/studies.cmake OPTIONAL) # issue 6: parameter studies, Monte Carlo
