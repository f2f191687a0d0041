# Benchmark programs: speed is measured by programs, not by timed tests. Each writes its
# table (Markdown/CSV, with the machine named) for bench/results/.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(ROCKSHED_BENCH_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}}")

# rockshed_add_benchmark(NAME LIBS libs...) — NAME.cpp linked with the given libraries.
function(rockshed_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} fmt::fmt rockshed::warnings)
  target_compile_definitions(${name} PRIVATE
    ROCKSHED_BENCH_FLAGS="${ROCKSHED_BENCH_FLAGS}" ROCKSHED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# The analytical model: µs per waveform and the error of each integrator.
rockshed_add_benchmark(bench_model LIBS rockshed::report)
# The Monte Carlo: samples per second on 1 thread and on all cores.
rockshed_add_benchmark(bench_uncertainty LIBS rockshed::report)
# The DEM: the settled cushion's step, and the 100 ms impact of the paper's scene.
rockshed_add_benchmark(bench_dem LIBS rockshed::dem)
rockshed_add_benchmark(bench_dem_impact LIBS rockshed::report)
# Speed against error of every method (bench/results/speed_error.*).
rockshed_add_benchmark(bench_speed_error LIBS rockshed::report rockshed::plot)
# The DEM validation runs of docs/validation.md (its tables and figures).
rockshed_add_benchmark(validation_runs LIBS rockshed::report rockshed::plot)
# The thickness study of the load on the slab (docs/slab-load.md, docs/slab/).
rockshed_add_benchmark(slab_study LIBS rockshed::report rockshed::plot rockshed::lammps rockshed::lammps_runs CLI11::CLI11)
# The transmitted-force model against that study: calibration and validation table.
rockshed_add_benchmark(slab_model_fit LIBS rockshed::studies rockshed::report CLI11::CLI11)
# The 3D LAMMPS scenes (docs/lammps-3d.md): run folders out, read-outs in.
rockshed_add_benchmark(lammps3d_scene LIBS rockshed::lammps rockshed::report CLI11::CLI11)
# The finite-cushion model against the 2D and 3D studies: calibration and validation.
rockshed_add_benchmark(finite_cushion_fit LIBS rockshed::studies rockshed::report CLI11::CLI11)
# The 3D thickness study with LAMMPS (docs/slab3d/README.md, docs/slab3d/).
rockshed_add_benchmark(slab3d_study LIBS rockshed::lammps rockshed::studies rockshed::report rockshed::plot CLI11::CLI11)
