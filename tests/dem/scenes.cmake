# issue 5 tests: scenes, probes, calibration (small cushions, coarse particles, short runs).
target_sources(test_dem PRIVATE test_scene.cpp test_probes.cpp test_calibration.cpp)
