# Benchmark programs: speed is measured by programs, not by timed tests.
# Each writes its table (Markdown/CSV, with the machine named) for bench/results/.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(ROCKSHED_BENCH_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}}")

add_executable(bench_model bench_model.cpp)
target_link_libraries(bench_model PRIVATE rockshed::io fmt::fmt rockshed::warnings)
target_compile_definitions(bench_model PRIVATE ROCKSHED_BENCH_FLAGS="${ROCKSHED_BENCH_FLAGS}")

add_executable(bench_dem bench_dem.cpp)
target_link_libraries(bench_dem PRIVATE rockshed::dem fmt::fmt rockshed::warnings)
include(${CMAKE_CURRENT_SOURCE_DIR}/studies.cmake OPTIONAL) # issue 6: Monte Carlo throughput
include(${CMAKE_CURRENT_SOURCE_DIR}/validation.cmake OPTIONAL) # issue 5: DEM validation runs, DEM impact benchmark

# Speed against error of every method (issue 6): results in bench/results/speed_error.*
add_executable(bench_speed_error bench_speed_error.cpp)
target_link_libraries(bench_speed_error PRIVATE rockshed::io rockshed::plot fmt::fmt rockshed::warnings)
target_compile_definitions(bench_speed_error PRIVATE ROCKSHED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
