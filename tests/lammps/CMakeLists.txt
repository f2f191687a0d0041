# The LAMMPS suite: the generated text and the parser need no LAMMPS; the integration
# test runs `lmp` on a tiny 3D scene and is skipped with a message when it is absent.
rockshed_add_test_suite(test_lammps
  SOURCES
    test_scene3d.cpp
  LIBS rockshed::lammps)
