#!/bin/sh
# The LAMMPS engine against the embedded DEM (docs/dem.md "LAMMPS engine",
# bench/results/lammps.md): the seed paper's Sect. 5.2 type-1 and type-2 scenes on packing
# seeds 1-3, each packing run by both engines, and the wall times of the export, of
# LAMMPS on 1 and 2 ranks and of the embedded DEM over 100 ms of the type-2 scene.
#
#   bench/lammps_equivalence.sh BUILD_DIR [CACHE_DIR] > table.md
#
# Needs `lmp` (Debian package lammps) and python3 for the tables.
set -eu
build=${1:?usage: lammps_equivalence.sh BUILD_DIR [CACHE_DIR]}
cache=${2:-${TMPDIR:-/tmp}/rockshed-lammps-bench-cache}
src=$(cd "$(dirname "$0")/.." && pwd)
rockshed=$build/src/cli/rockshed
work=$(mktemp -d "${TMPDIR:-/tmp}/rockshed-lammps-bench-XXXXXX")
trap 'rm -rf "$work"' EXIT

now() { date +%s.%N; }
elapsed() { python3 -c "print(f'{$2 - $1:.3f}')"; }

for type in 1 2; do
  for seed in 1 2 3; do
    case_file=$work/type${type}_s$seed.toml
    sed "s/^seed = 1$/seed = $seed/" "$src/examples/dem_paper_5_2_type$type.toml" > "$case_file"
    "$rockshed" dem impact "$case_file" -q -f json --cache-dir "$cache" > "$work/emb_t${type}_s$seed.json"
    "$rockshed" dem export "$case_file" -q --out "$work/run_t${type}_s$seed" --end-ms 80 --cache-dir "$cache"
    (cd "$work/run_t${type}_s$seed" && sh run.sh > screen.txt 2>&1)
    "$rockshed" dem import "$work/run_t${type}_s$seed" -f json > "$work/lmp_t${type}_s$seed.json"
  done
done

# Wall times on the type-2 scene, seed 1, 100 ms after the launch.
case_file=$work/type2_100ms.toml
sed "s/^\[dem.scene\]$/[dem.scene]\nduration = 0.1/" "$src/examples/dem_paper_5_2_type2.toml" > "$case_file"
t0=$(now); "$rockshed" dem export "$case_file" -q --out "$work/t100" --cache-dir "$cache"; t1=$(now)
export_s=$(elapsed "$t0" "$t1")
(cd "$work/t100" && t0=$(now) && sh run.sh > screen1.txt 2>&1 && t1=$(now) && elapsed "$t0" "$t1" > wall1)
(cd "$work/t100" && t0=$(now) && N=2 sh run.sh > screen2.txt 2>&1 && t1=$(now) && elapsed "$t0" "$t1" > wall2)
t0=$(now); "$rockshed" dem impact "$case_file" -q -f json --cache-dir "$cache" > "$work/emb_100.json"; t1=$(now)
embedded_s=$(elapsed "$t0" "$t1")

python3 - "$work" "$export_s" "$embedded_s" <<'EOF'
import json, statistics, sys, re, os
work, export_s, embedded_s = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
keys = [("peak_impact_force_N", "F_f peak [kN/m]", 1e-3), ("peak_transmitted_force_N", "F_t peak [kN/m]", 1e-3),
        ("max_penetration_m", "S_max [m]", 1.0), ("rebound_velocity_m_s", "rebound [m/s]", 1.0),
        ("wave_speed_arrival_m_s", "T/t_p [m/s]", 1.0), ("static_transmitted_force_N", "F_t static [kN/m]", 1e-3)]
for t in (1, 2):
    print(f"\n### Type {t}\n")
    print("| quantity | embedded seeds 1, 2, 3 | LAMMPS seeds 1, 2, 3 | embedded mean ± sd | mean LAMMPS − embedded | / sd |")
    print("|---|---|---|---|---|---|")
    emb = [json.load(open(f"{work}/emb_t{t}_s{s}.json")) for s in (1, 2, 3)]
    lmp = [json.load(open(f"{work}/lmp_t{t}_s{s}.json")) for s in (1, 2, 3)]
    for k, label, f in keys:
        e = [r[k] * f for r in emb]; l = [r[k] * f for r in lmp]
        sd = statistics.stdev(e); d = statistics.mean(l[i] - e[i] for i in range(3))
        fmt = lambda v: ", ".join(f"{x:.4g}" for x in v)
        print(f"| {label} | {fmt(e)} | {fmt(l)} | {statistics.mean(e):.4g} ± {sd:.2g} | {d:+.3g} | {d / sd:+.2f} |")
def loop(path):
    m = re.findall(r"Loop time of ([0-9.eE+-]+)", open(path).read())
    return float(m[-1]) if m else float("nan")
w1 = float(open(f"{work}/t100/wall1").read()); w2 = float(open(f"{work}/t100/wall2").read())
print("\n### Wall times, type 2, seed 1, 100 ms after the launch (5000 steps + 1000 settle steps)\n")
print("| what | wall clock [s] |\n|---|---|")
print(f"| export (`rockshed dem export`, packing from the cache) | {export_s:.3f} |")
print(f"| LAMMPS, 1 rank (`sh run.sh`; of which the two `run` loops) | {w1:.2f} |")
print(f"| LAMMPS, 2 ranks (`N=2 sh run.sh`) | {w2:.2f} |")
print(f"| embedded DEM (`rockshed dem impact`, packing from the cache) | {embedded_s:.2f} |")
EOF
