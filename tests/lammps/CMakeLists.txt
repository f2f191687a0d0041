# The LAMMPS suite: the export parsed back, the import of a hand-made folder
# (tests/data/lammps_run) and its error paths, the runner, the 3D scene's texts, parser
# and field table (with the schema and the case reader that follow it: rockshed::input);
# the real runs (a small 2D scene, a tiny 3D scene) skip themselves with a message when
# `lmp` is absent.
rockshed_add_test_suite(test_lammps
  SOURCES test_export.cpp test_script.cpp test_import.cpp test_run.cpp
    test_scene3d.cpp test_scene3d_fields.cpp test_slab3d_study.cpp
  LIBS rockshed::lammps rockshed::input)
