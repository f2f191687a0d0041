# DEM test suite (issue 4) is added here by the DEM engine.
