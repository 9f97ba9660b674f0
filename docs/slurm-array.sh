#!/bin/bash
# The paper's experiment (examples/paper.toml: PPO and ResidualPPO x 10
# seeds x 50,000 steps) as a Slurm job array, then its report.
#
# Submit from the login node, with SHARED a folder every node sees:
#
#     SHARED=/scratch/$USER bash docs/slurm-array.sh
#
# Run that way (outside a job), the script submits itself as the array and
# a report job that starts once every task has succeeded. Each array task
# trains its shard of the 20 (method, seed) units into $SHARED/paper; a task
# stopped by its time limit (SIGTERM) checkpoints, and resubmitting resumes
# it while finished runs are skipped. See docs/experiments.md.
#
#SBATCH --job-name=aidrl-paper
#SBATCH --array=0-3
#SBATCH --cpus-per-task=4
#SBATCH --mem-per-cpu=500M
#SBATCH --time=00:30:00
#SBATCH --output=aidrl-paper-%A_%a.out
set -euo pipefail

: "${SHARED:?set SHARED to a folder that every node sees}"
AIDRL=${AIDRL:-aidrl}                            # the installed program, or build/bin/aidrl
EXPERIMENT=${EXPERIMENT:-examples/paper.toml}    # relative to the submit folder
OUT=${OUT:-$SHARED/paper}

if [[ -z "${SLURM_ARRAY_TASK_ID:-}" ]]; then
  # On the login node: the array, then the report after all of it
  # (afterok: only if every task succeeded; use afterany to report partial results).
  # A task stopped by its time limit fails, so that report can never run:
  # --kill-on-invalid-dep takes it out of the queue (else it stays pending
  # forever beside the one the resubmission makes).
  EXPERIMENT=$(realpath "$EXPERIMENT")
  export SHARED AIDRL EXPERIMENT OUT
  array=$(sbatch --parsable --export=ALL "$0")
  report=$(sbatch --parsable --export=ALL --dependency=afterok:"${array%%;*}" --kill-on-invalid-dep=yes \
                  --job-name=aidrl-report \
                  --cpus-per-task=1 --time=00:15:00 --output=aidrl-report-%j.out \
                  --wrap "\"$AIDRL\" report \"$OUT\" --out \"$OUT/report\"")
  echo "submitted array job $array and report job $report; the report goes to $OUT/report/report.md"
  exit 0
fi

# One array task: shard I of N, one run per allocated core. With
# --array=0-3 this is --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT;
# counting from the array's first index keeps --array=1-4 right too, and
# MAX-MIN+1 stands in for SLURM_ARRAY_TASK_COUNT on old Slurm versions.
index=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
count=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
exec "$AIDRL" experiment "$EXPERIMENT" --out "$OUT" \
  --shard "$index/$count" --jobs "${SLURM_CPUS_PER_TASK:-1}"

# Without Slurm: the same shards with GNU parallel over ssh, one per host,
# writing into the shared folder, then the report:
#
#   parallel -j1 -S node1,node2,node3,node4 --workdir "$SHARED" \
#     'aidrl experiment paper.toml --out '"$SHARED"'/paper --shard {}/4 --jobs $(nproc)' ::: 0 1 2 3
#   aidrl report "$SHARED/paper"
