#!/usr/bin/env bash
# Bounded fuzz run of every target: seed corpus from examples/, tests/cli/cases/ and
# data/, copied to a scratch directory (libFuzzer adds its new inputs there, never to
# the repository). Exits non-zero on the first crash, hang (timeout) or sanitizer
# report; the reproducer is left in the scratch directory and its path printed.
# Usage: fuzz/run.sh BUILD_DIR SECONDS_PER_TARGET
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/fuzz}
seconds=${2:-60}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/rockshed-fuzz.XXXXXX")
mkdir -p "$scratch/case" "$scratch/data"
cp examples/*.toml examples/batch/*.toml tests/cli/cases/*.toml "$scratch/case/"
cp data/*.csv tests/cli/cases/*.csv "$scratch/data/"
run() { # target corpus dictionary
  echo "fuzz: $1, ${seconds} s"
  (cd "$scratch" && "$OLDPWD/$build/fuzz/$1" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -dict="$OLDPWD/fuzz/$3" "$2" 2>&1 | grep -E "^(stat::|#[0-9]+ +DONE|==|SUMMARY|artifact|not an InputError)" || true)
  # libFuzzer leaves crash-*/timeout-*/oom-* files on a finding.
  if compgen -G "$scratch/crash-*" >/dev/null || compgen -G "$scratch/timeout-*" >/dev/null ||
     compgen -G "$scratch/oom-*" >/dev/null || compgen -G "$scratch/leak-*" >/dev/null; then
    echo "fuzz: $1 found a problem; reproducer(s) in $scratch:" >&2
    ls "$scratch" | grep -E "^(crash|timeout|oom|leak)-" >&2
    exit 1
  fi
}
run fuzz_case_reader case toml.dict
run fuzz_data_table data csv.dict
rm -rf "$scratch"
echo "fuzz: no findings"
