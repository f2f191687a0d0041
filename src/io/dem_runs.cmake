# issue 5: DEM run case reader, reports (dem impact, dem calibrate, check), VTK snapshots.
target_sources(rockshed_io PRIVATE dem_run_case_reader.cpp dem_run_report.cpp vtk_writer.cpp)
