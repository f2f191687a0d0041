#!/usr/bin/env bash
# Writes the JSON report of every example through every command into OUT_DIR, with
# wall-clock fields removed, so that two builds can be compared with `diff -r`
# (a refactoring must leave every number unchanged).
#   scripts/report_snapshot.sh BINARY OUT_DIR [CACHE_DIR]
set -uo pipefail
bin=$(realpath "$1"); out=$(realpath -m "$2"); cache=${3:-$out/cache}
mkdir -p "$out" "$cache"
cd "$(dirname "$0")/.."
export ROCKSHED_CACHE_DIR=$cache
strip() { grep -v -E '"[a-z_]*(runtime|seconds)[a-z_]*"|"(date|rockshed_version|version|machine|cache_file|path|from_cache)"' ; }
run() { # name, command...
  local name=$1; shift
  { "$@" 2>"$out/$name.stderr"; echo "exit $?"; } | strip >"$out/$name.json"
}
for f in examples/*.toml examples/batch/*.toml; do
  n=$(basename "$f" .toml)
  run "impact_$n" "$bin" impact "$f" -f json
  run "compare_$n" "$bin" compare "$f" --format json
  grep -q '^\[uncertainty\]' "$f" && run "uncertainty_$n" "$bin" uncertainty "$f" -f json -n 2000 -j 2
  grep -q '^\[sweep\]' "$f" && run "batch_$n" "$bin" batch "$f" -f json -j 2
  grep -q '^\[dem' "$f" && run "dempack_$n" "$bin" dem pack "$f" --format json
done
run batch_dir "$bin" batch examples/batch -f json -j 2
for f in examples/dem_paper_5_2_type1.toml examples/dem_paper_5_2_type2.toml examples/dem_paper_3_flat_D1.0.toml examples/dem_paper_4_type2.toml; do
  n=$(basename "$f" .toml)
  run "demimpact_$n" "$bin" dem impact "$f" -f json -q
  run "check_$n" "$bin" check "$f" -f json -q
done
run calibrate_type2 "$bin" dem calibrate examples/dem_paper_5_2_type2.toml -f json -q
run wavespeed_table "$bin" wave-speed table data/seed_paper_table2.csv --format json
run wavespeed_fit "$bin" wave-speed fit data/seed_paper_table2.csv --material sand --predictor Dr --format json
