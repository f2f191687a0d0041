# rockshed::lammps — drives LAMMPS (docs/dem.md "LAMMPS engine", docs/lammps-3d.md): writes
# its inputs as text and parses the text it writes; the runner starts LAMMPS in a
# temporary folder of its own. Depends on core, dem and fmt (not on input, report or
# files: the CLI writes a run folder through files' output set).
add_library(rockshed_lammps STATIC
  # the 2D scene of the embedded DEM
  export.cpp
  script.cpp
  import.cpp
  run.cpp
  # the 3D scene: definition and block, LAMMPS scripts, the run's output
  scene3d.cpp
  scene3d_fields.cpp
  scene3d_scripts.cpp
  scene3d_output.cpp
  # the 3D thickness study's scenes, cushions and read-outs (docs/slab3d/README.md)
  slab3d_study.cpp
)
add_library(rockshed::lammps ALIAS rockshed_lammps)
target_include_directories(rockshed_lammps
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rockshed_lammps PUBLIC rockshed::dem PRIVATE fmt::fmt rockshed::warnings)
