#!/bin/bash
# One task of a Slurm job array running the command lines of `symaxis batch --emit-jobs`: task
# K runs line K of the job file given as argument (analyses.txt, pairs.txt or table.txt).
#
#   sbatch --array=1-$(wc -l < jobs/analyses.txt) scripts/slurm/symaxis_batch.sbatch jobs/analyses.txt
#
# scripts/slurm/submit_batch.sh submits the three phases with their dependencies. A failed pair
# fails its task only; the table (the batch run again) maps it again and records it in batch.csv.
#SBATCH --job-name=symaxis
#SBATCH --cpus-per-task=1
#SBATCH --ntasks=1
#SBATCH --output=symaxis-%A_%a.out
set -euo pipefail
file=${1:?usage: sbatch --array=1-N symaxis_batch.sbatch JOB_FILE}
line=$(sed -n "${SLURM_ARRAY_TASK_ID:-1}p" "$file")
[ -n "$line" ] || { echo "symaxis_batch.sbatch: $file has no line ${SLURM_ARRAY_TASK_ID:-1}" >&2; exit 1; }
exec bash -c "$line"
