# The LAMMPS runs folder of the workflows (lammps_runs.hpp): shared by the binary and
# bench/slab_study, so it is a library of its own.
add_library(rockshed_lammps_runs STATIC lammps_runs.cpp)
add_library(rockshed::lammps_runs ALIAS rockshed_lammps_runs)
target_include_directories(rockshed_lammps_runs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rockshed_lammps_runs PUBLIC rockshed::lammps rockshed::studies rockshed::files
  PRIVATE fmt::fmt rockshed::warnings)

# The thin `rockshed` binary: one file per subcommand, each with setup_x / run_x.
add_executable(rockshed
  main.cpp
  impact_command.cpp
  list_command.cpp
  dem_command.cpp
  wave_speed_command.cpp
  compare_command.cpp
  dem_runs_command.cpp
  dem_lammps_command.cpp
  check_command.cpp
  batch_command.cpp
  report_command.cpp
  bench_command.cpp
)
target_include_directories(rockshed PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rockshed PRIVATE rockshed::report rockshed::lammps rockshed::lammps_runs rockshed::plot CLI11::CLI11 fmt::fmt rockshed::warnings)
target_compile_definitions(rockshed PRIVATE ROCKSHED_VERSION="${PROJECT_VERSION}")
# CLI11 is header-only in Debian (libcli11-dev) and costs seconds per file that includes
# it: compiled once as a precompiled header for every file of the CLI.
target_precompile_headers(rockshed PRIVATE <CLI/CLI.hpp>)
