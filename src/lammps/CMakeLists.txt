# rockshed::lammps — drives LAMMPS (docs/lammps-3d.md): writes its inputs as text and
# parses the text it writes. Depends on rockshed::core and fmt only; no file I/O, no
# process is started here (the caller writes the run folder and runs it).
add_library(rockshed_lammps STATIC
  # the 3D scene: definition and block, LAMMPS scripts, the run's output
  scene3d.cpp
  scene3d_scripts.cpp
  scene3d_output.cpp
)
add_library(rockshed::lammps ALIAS rockshed_lammps)
target_include_directories(rockshed_lammps
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rockshed_lammps PUBLIC rockshed::core PRIVATE fmt::fmt rockshed::warnings)
