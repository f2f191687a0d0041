#!/usr/bin/env bash
# The reports of every example, through every command and in every format, with the
# fields that change from run to run (wall clock, date, version, cache paths) removed,
# so that two builds can be compared byte for byte (a refactoring must leave every
# report unchanged).
#   scripts/report_snapshot.sh BINARY OUT_DIR            write the reports into OUT_DIR
#   scripts/report_snapshot.sh BINARY OUT_DIR SUMS       ... and compare their SHA-256
#                                                        with the list SUMS (exit 1 on a
#                                                        difference, naming the reports)
#   ROCKSHED_WRITE_SNAPSHOT=1 scripts/report_snapshot.sh BINARY OUT_DIR SUMS  rewrites SUMS
set -uo pipefail
bin=$(realpath "$1"); out=$(realpath -m "$2"); sums=${3:+$(realpath -m "$3")}
rm -rf "$out"; mkdir -p "$out/cache"
cd "$(dirname "$0")/.."
export ROCKSHED_CACHE_DIR=$out/cache
strip() {
  sed -E -e 's/[0-9]{4}-[0-9]{2}-[0-9]{2} [0-9]{2}:[0-9]{2} UTC/DATE/' \
         -e "s#$out/#OUT/#g" \
         -e 's/"([a-z_]*runtime[a-z_]*|[a-z_]*seconds[a-z_]*)": [0-9.e+-]+/"\1": T/' \
         -e 's/^(  runtime \(wall clock\) +|\| runtime \(wall clock\) \| |runtime_s,)[0-9.e+-]+/\1T/' \
         -e 's/(rockshed|version) [0-9]+\.[0-9]+\.[0-9]+/\1 V/g'
}
run() { # name, command...
  local name=$1; shift
  { "$@" 2>"$out/$name.stderr"; echo "exit $?"; } | strip >"$out/$name.out"
  strip <"$out/$name.stderr" >"$out/$name.err" && rm "$out/$name.stderr"
}
for f in examples/*.toml examples/batch/*.toml; do
  n=$(basename "$f" .toml)
  for fmt in text markdown csv json; do
    run "impact_${n}_$fmt" "$bin" impact "$f" -f $fmt
    run "compare_${n}_$fmt" "$bin" compare "$f" --format $fmt
  done
  run "report_$n" "$bin" report "$f" -o -
  if grep -q '^\[uncertainty\]' "$f"; then
    for fmt in text json csv; do run "uncertainty_${n}_$fmt" "$bin" uncertainty "$f" -f $fmt -n 2000 -j 2; done
  fi
  if grep -q '^\[sweep\]' "$f"; then
    for fmt in text json csv markdown; do run "batch_${n}_$fmt" "$bin" batch "$f" -f $fmt -j 2; done
  fi
  grep -q '^\[dem' "$f" && run "dempack_$n" "$bin" dem pack "$f" --format json
done
for fmt in text json csv markdown; do run "batch_dir_$fmt" "$bin" batch examples/batch -f $fmt -j 2; done
run demimpact_small_json "$bin" dem impact examples/dem_small_box.toml -f json -q
run demimpact_small_text "$bin" dem impact examples/dem_small_box.toml -f text -q
run check_small "$bin" check examples/dem_small_box.toml -f text -q
run demimpact_impact_json "$bin" dem impact examples/dem_small_impact.toml -f json -q
run demimpact_impact_text "$bin" dem impact examples/dem_small_impact.toml -f text -q
run demimpact_impact_markdown "$bin" dem impact examples/dem_small_impact.toml -f markdown -q
run demimpact_impact_csv "$bin" dem impact examples/dem_small_impact.toml -f csv -q
run check_impact_json "$bin" check examples/dem_small_impact.toml -f json -q
for fmt in json csv; do run "calibrate_impact_$fmt" "$bin" dem calibrate examples/dem_small_impact.toml -f $fmt -q; done
run wavespeed_table "$bin" wave-speed table data/seed_paper_table2.csv --format text
run wavespeed_fit "$bin" wave-speed fit data/seed_paper_table2.csv --material sand --predictor Dr --format json
run list_shapes "$bin" list shapes
run list_formulas "$bin" list formulas
rm -rf "$out/cache"
[ -n "$sums" ] || exit 0
if [ "${ROCKSHED_WRITE_SNAPSHOT:-}" = 1 ]; then
  (cd "$out" && sha256sum -- *) >"$sums"; echo "wrote $sums"; exit 0
fi
fails=$(cd "$out" && sha256sum --quiet -c "$sums" 2>&1)
new=$(cd "$out" && comm -13 <(awk '{print $2}' "$sums" | sort) <(ls | sort))
if [ -n "$fails$new" ]; then
  echo "reports differ from $sums:"; echo "$fails"; [ -n "$new" ] && echo "not in the list: $new"
  exit 1
fi
echo "all $(wc -l <"$sums") reports unchanged"
