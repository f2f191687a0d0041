#!/usr/bin/env bash
# Example Slurm array job: split a batch of independent cases (and sweep points)
# across the tasks of a job array; each task runs one slice on the cores Slurm gave
# it, writes its own CSV, and the last step joins them in row order.
#
#   sbatch --array=0-9 scripts/slurm_array.sh examples/batch examples/sweep_type2_mass_height.toml
#   # after all tasks have finished (or: sbatch --dependency=afterany:JOBID ...):
#   scripts/slurm_array.sh --join results/batch-JOBID
#
# Every task expands the same inputs into the same rows (files of a directory sorted
# by name, sweep points in grid order), so slice K of N is the same set of rows in
# every task; row numbers in the CSV are global, and the joined file equals what one
# `rockshed batch ... -f csv` would have written. A failed row does not fail the task
# (its error is in the table); the task's exit status is still non-zero then, which
# Slurm records as FAILED for that task: `sacct` shows which slices had failed rows.
#
#SBATCH --job-name=rockshed-batch
#SBATCH --cpus-per-task=4
#SBATCH --time=00:30:00
#SBATCH --output=rockshed-%A_%a.log
set -euo pipefail

ROCKSHED=${ROCKSHED:-rockshed}

if [[ "${1:-}" == "--join" ]]; then
  dir=${2:?usage: slurm_array.sh --join RESULTS_DIR}
  first=1
  # slice-0.csv, slice-1.csv, ... in numeric order; the header once.
  for f in $(ls "$dir"/slice-*.csv | sort -t- -k2 -n); do
    if [[ $first == 1 ]]; then cat "$f"; first=0; else tail -n +2 "$f"; fi
  done > "$dir/batch.csv"
  echo "joined $(($(wc -l < "$dir/batch.csv") - 1)) rows into $dir/batch.csv"
  exit 0
fi

: "${SLURM_ARRAY_TASK_ID:?run with sbatch --array=0-(N-1)}"
# Slurm >= 20.11 sets SLURM_ARRAY_TASK_COUNT; otherwise derive it from --array=0-(N-1).
count=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX + 1))}
out=results/batch-${SLURM_ARRAY_JOB_ID:-local}
mkdir -p "$out"
status=0
"$ROCKSHED" batch "$@" --slice "${SLURM_ARRAY_TASK_ID}/${count}" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --format csv --output "$out/slice-${SLURM_ARRAY_TASK_ID}.csv" || status=$?
exit $status
