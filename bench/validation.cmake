# issue 5: the DEM validation runs of docs/validation.md and the DEM impact benchmark.
add_executable(validation_runs validation_runs.cpp)
target_link_libraries(validation_runs PRIVATE rockshed::io rockshed::plot fmt::fmt rockshed::warnings)

add_executable(bench_dem_impact bench_dem_impact.cpp)
target_link_libraries(bench_dem_impact PRIVATE rockshed::io fmt::fmt rockshed::warnings)
target_compile_definitions(bench_dem_impact PRIVATE ROCKSHED_BENCH_FLAGS="${ROCKSHED_BENCH_FLAGS}")
