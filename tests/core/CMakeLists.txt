# The core test suite: one file per source unit, and the reference-data regressions
# (tests/data/) of the model and the design formulas.
rockshed_add_test_suite(test_core
  SOURCES
    test_geometry.cpp
    test_postures.cpp
    test_impact_model.cpp
    test_adaptive_integrator.cpp
    test_dormand_prince.cpp
    test_wave_speed_regression.cpp
    test_design_formulas.cpp
    test_study_parameters.cpp
    test_uncertainty_random.cpp
    test_uncertainty_distributions.cpp
    test_uncertainty_correlation.cpp
    test_uncertainty_draws.cpp
    test_uncertainty_statistics.cpp
    test_uncertainty.cpp
    test_parallel.cpp
    test_hash.cpp
    test_table_row.cpp
    test_statistics.cpp
    test_transmitted_force.cpp
    test_wave_column.cpp
    test_finite_cushion.cpp
    test_finite_cushion_strike.cpp
    test_slab_pressure.cpp
  LIBS rockshed::core)
