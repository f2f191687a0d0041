# Benchmark programs: speed is measured by programs, not by timed tests.
# Each writes its table (Markdown/CSV, with the machine named) for bench/results/.
add_executable(bench_model bench_model.cpp)
target_link_libraries(bench_model PRIVATE rockshed::core fmt::fmt rockshed::warnings)

add_executable(bench_dem bench_dem.cpp)
target_link_libraries(bench_dem PRIVATE rockshed::dem fmt::fmt rockshed::warnings)
