#!/bin/bash
# Submits the command lines of `symaxis batch ... --cache DIR --emit-jobs JOBS` to Slurm: the
# analyses as one job array, the pairs as a second array that starts when the first has ended,
# and the table (batch.csv) after both. Prints the three job ids.
#
#   usage: submit_batch.sh JOBS [extra sbatch options, e.g. --partition=P --time=0:30:00]
set -euo pipefail
jobs=${1:?usage: submit_batch.sh JOBS [sbatch options]}
shift
here=$(cd "$(dirname "$0")" && pwd)
task="$here/symaxis_batch.sbatch"
count() { grep -c . "$1" || true; }
n_analyses=$(count "$jobs/analyses.txt")
n_pairs=$(count "$jobs/pairs.txt")
dependency=()
if [ "$n_analyses" -gt 0 ]; then
  a=$(sbatch --parsable "$@" --array=1-"$n_analyses" --output="$jobs/analysis-%a.out" "$task" "$jobs/analyses.txt")
  dependency=(--dependency=afterany:"$a")
  echo "analyses: job $a ($n_analyses tasks)"
fi
if [ "$n_pairs" -gt 0 ]; then
  p=$(sbatch --parsable "$@" "${dependency[@]}" --array=1-"$n_pairs" --output="$jobs/pair-%a.out" "$task" "$jobs/pairs.txt")
  dependency=(--dependency=afterany:"$p")
  echo "pairs: job $p ($n_pairs tasks)"
fi
t=$(sbatch --parsable "$@" "${dependency[@]}" --array=1 --output="$jobs/table.out" "$task" "$jobs/table.txt")
echo "table: job $t (writes batch.csv)"
