#!/bin/sh
# The 3D LAMMPS study of docs/lammps-3d.md: exports each scene with bench/lammps3d_scene,
# runs it (sh run.sh, N ranks), and prints one Markdown row of read-outs per scene.
#   sh bench/lammps3d_study.sh BUILD_DIR RUNS_DIR "label:options" ...
# e.g. sh bench/lammps3d_study.sh build/release build/lammps3d_runs "flat_r8_w3:--ratio 8 --width 3"
# READ_ONLY=1 reads folders already run (the table again, e.g. after a new read-out).
set -e
B="$1/bench/lammps3d_scene"; R="$2"; shift 2
for scene in "$@"; do
  label=${scene%%:*}; opts=${scene#*:}
  if [ -z "$READ_ONLY" ]; then
    # shellcheck disable=SC2086
    "$B" export "$R/$label" $opts
    (cd "$R/$label" && sh run.sh > run.out 2>&1)
  fi
  # shellcheck disable=SC2086
  "$B" read "$R/$label" $opts
done
