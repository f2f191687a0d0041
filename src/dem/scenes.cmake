# issue 5: DEM impact and loading runs, probes, Vσ calibration.
target_sources(rockshed_dem PRIVATE scene.cpp scene_block.cpp probes.cpp calibration.cpp)
