# The LAMMPS engine's suite: the export parsed back, the import of a hand-made folder
# (tests/data/lammps_run) and its error paths, the runner, and one real LAMMPS run of the
# small scene, which skips itself with a message when `lmp` is absent.
rockshed_add_test_suite(test_lammps
  SOURCES test_export.cpp test_script.cpp test_import.cpp test_run.cpp
  LIBS rockshed::lammps)
