# rockshed::core — the analytical model, block geometry, wave-speed regression, design
# formulas, parameter studies and the Monte Carlo, and the one hash and median of the
# program. It never parses, prints or exits. Eigen is private: no public header uses it.
find_package(Threads REQUIRED)
add_library(rockshed_core STATIC
  # the model and its inputs
  geometry.cpp
  postures.cpp
  impact_model.cpp
  adaptive_integrator.cpp
  transmitted_force.cpp
  finite_cushion.cpp
  slab_pressure.cpp
  wave_speed_regression.cpp
  design_formulas.cpp
  design_scenario.cpp
  # parameter studies over the model
  study_parameters.cpp
  uncertainty_random.cpp
  uncertainty_distributions.cpp
  uncertainty_correlation.cpp
  uncertainty_draws.cpp
  uncertainty_statistics.cpp
  uncertainty.cpp
  statistics.cpp
)
add_library(rockshed::core ALIAS rockshed_core)
target_include_directories(rockshed_core
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rockshed_core
  PUBLIC Threads::Threads
  PRIVATE Eigen3::Eigen rockshed::warnings)
