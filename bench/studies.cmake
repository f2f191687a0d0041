# Issue 6: Monte Carlo throughput (bench/results/uncertainty.md).
add_executable(bench_uncertainty ${CMAKE_CURRENT_LIST_DIR}/bench_uncertainty.cpp)
target_link_libraries(bench_uncertainty PRIVATE rockshed::io fmt::fmt rockshed::warnings)
target_compile_definitions(bench_uncertainty PRIVATE ROCKSHED_BENCH_FLAGS="${ROCKSHED_BENCH_FLAGS}")
