# The workflows without case files: cases built as structs, the DEM ones on a small
# cushion (1.0 m × 0.2 m, the paper's grains) packed once per executable.
rockshed_add_test_suite(test_studies
  SOURCES test_scene_case.cpp test_model_vs_dem.cpp test_check.cpp test_calibration.cpp
          test_batch.cpp test_speed_error.cpp test_ensemble.cpp test_slab_study.cpp
          test_sample_distribution.cpp test_comparison.cpp test_posture_warnings.cpp
  LIBS rockshed::studies)
