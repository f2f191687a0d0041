#!/bin/sh
# The reaches_slab bound against the 3D DEM (README.md, "The bound against the DEM"): the
# five bound_*.toml scenes of this folder, run by LAMMPS, imported, and their results
# written to dem_results.csv (read by tests/core/test_finite_cushion_strike.cpp) and to
# <scene>.dem.json.
#
#   docs/slab3d/strike/run_bound.sh BUILD_DIR [WORK_DIR]
#
# One pour per cushion: the scenes on the same T share it (their pour scripts differ only
# in the box's top, checked below; the pour is the one with the tallest box, the cap's),
# each impact runs on its settled.restart. One rank unless N is set; as root set
# MPIRUN_FLAGS=--allow-run-as-root. Needs `lmp` (Debian package lammps), python3 (3.11:
# tomllib) and git.
set -eu
build=${1:?usage: run_bound.sh BUILD_DIR [WORK_DIR]}
here=$(cd "$(dirname "$0")" && pwd)
work=${2:-$(mktemp -d "${TMPDIR:-/tmp}/rockshed-strike-XXXXXX")}
rockshed=$(cd "$build" && pwd)/src/cli/rockshed
commit=$(git -C "$here" rev-parse --short HEAD)
mkdir -p "$work"

lmp_run() { # DIR SCRIPT LOG: one LAMMPS run, its wall time appended to WORK/times.txt
  start=$(date +%s)
  (cd "$1" && mpirun -np "${N:-1}" ${MPIRUN_FLAGS:-} lmp -in "$2" -log "$3" > "$3.screen" 2>&1)
  echo "$(basename "$1") $2 $(($(date +%s) - start)) s" >> "$work/times.txt"
}

# cushion: the pouring scene first, then the others on its settled cushion
run_cushion() {
  pour=$1
  for scene in "$@"; do
    rm -rf "${work:?}/$scene"
    "$rockshed" dem export "$here/$scene.toml" --engine lammps --out "$work/$scene" -q
    # the same cushion: the pour scripts differ only in the comment naming the block and
    # the box's top
    grep -v '^# block:\|^region          box' "$work/$pour/pour.in" > "$work/pour.a"
    grep -v '^# block:\|^region          box' "$work/$scene/pour.in" > "$work/pour.b"
    if ! cmp -s "$work/pour.a" "$work/pour.b"; then
      echo "run_bound.sh: $scene's pour differs from $pour's" >&2
      exit 1
    fi
  done
  lmp_run "$work/$pour" pour.in pour.log
  for scene in "$@"; do
    [ "$scene" = "$pour" ] || cp "$work/$pour/settled.restart" "$work/$pour/settle_report.txt" "$work/$scene/"
    lmp_run "$work/$scene" impact.in impact.log
    (cd "$work" && "$rockshed" dem import "$scene" -f json) > "$here/$scene.dem.json"
  done
}

run_cushion bound_10t_cap_v16_T0.35 bound_10t_flat_v22_T0.35 bound_8t_cap_v18_T0.35
run_cushion bound_10t_cap_v20_T0.5 bound_10t_cap_v19_T0.5

python3 - "$here" "$commit" "$work/times.txt" <<'EOF'
import json, re, sys, tomllib
here, commit, times = sys.argv[1:4]
scenes = ["bound_10t_cap_v16_T0.35", "bound_10t_flat_v22_T0.35", "bound_8t_cap_v18_T0.35",
          "bound_10t_cap_v20_T0.5", "bound_10t_cap_v19_T0.5"]
def lost(dem):  # the report's warning "N grains left the box in the impact ..."
    for w in dem.get("warnings", []):
        m = re.match(r"(\d+) grains? left the box", w)
        if m:
            return int(m.group(1))
    return 0
wall = {}
for line in open(times):
    name, script, seconds, _ = line.split()
    wall.setdefault(name, {})[script] = seconds
cols = ["scene", "case_file", "shape", "diameter_m", "cap_radius_m", "cap_height_m", "mass_kg",
        "velocity_m_s", "density_kg_m3", "wave_speed_m_s", "thickness_m",
        "dem_peak_block_force_N", "dem_time_to_peak_block_force_s",
        "dem_peak_transmitted_over_static_N", "dem_time_to_peak_transmitted_s",
        "dem_max_penetration_m", "dem_overlap_diameter_ratio_min", "dem_sand_spheres",
        "dem_grains_lost",
        "lammps_impact_wall_s"]
out = [
    "# The 3D DEM (LAMMPS 20220106, 1 rank) on the scenes of docs/slab3d/strike/ that the",
    "# finite cushion labels reaches_slab. Source: docs/slab3d/strike/run_bound.sh, the",
    "# checkout and the rockshed that ran it at commit " + commit + ":",
    "# `rockshed dem export <case_file> --engine lammps`, pour.in of the first scene on each",
    "# cushion (T), impact.in of each on its settled.restart, `rockshed dem import -f json`",
    "# (<scene>.dem.json beside the case file): peak_impact_force_N, time_to_peak_s,",
    "# peak_transmitted_dynamic_N (F_t over static), time_to_peak_transmitted_s,",
    "# max_penetration_m, overlap_diameter_ratio_min, sand_spheres (settled) and the grains",
    "# pressed out through the base (its warning). The model's inputs are",
    "# the case file's [block], [impact] and [cushion]. Read by",
    "# tests/core/test_finite_cushion_strike.cpp.",
    ",".join(cols)]
for s in scenes:
    case = tomllib.load(open(f"{here}/{s}.toml", "rb"))
    dem = json.load(open(f"{here}/{s}.dem.json"))
    b, c = case["block"], case["cushion"]
    row = [s, f"docs/slab3d/strike/{s}.toml", b["shape"], b["diameter"], b.get("cap_radius", ""),
           b.get("cap_height", ""), b["mass"], case["impact"]["velocity"], c["density"],
           c["wave_speed"], c["thickness"], dem["peak_impact_force_N"], dem["time_to_peak_s"],
           dem["peak_transmitted_dynamic_N"], dem["time_to_peak_transmitted_s"],
           dem["max_penetration_m"], dem["overlap_diameter_ratio_min"], dem["sand_spheres"],
           lost(dem),
           wall.get(s, {}).get("impact.in", "")]
    out.append(",".join(str(v) for v in row))
open(f"{here}/dem_results.csv", "w").write("\n".join(out) + "\n")
EOF
cat "$work/times.txt"
