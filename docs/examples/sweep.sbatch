#!/bin/bash
# One shard of a vecsra sweep per Slurm array task (docs/sweeps.md). Submit with
#   jid=$(sbatch --parsable docs/examples/sweep.sbatch)
#   sbatch --dependency=afterok:$jid docs/examples/sweep-merge.sbatch
# Needs vecsra-cli on PATH. SCENARIO, SEEDS and SWEEP_DIR may be set with
# `sbatch --export=ALL,SEEDS=1..100000 ...`; the array's size is the number of shards.
#SBATCH --job-name=vecsra-sweep
#SBATCH --array=0-7
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=vecsra-sweep-%A_%a.log
set -euo pipefail

SCENARIO=${SCENARIO:-delivery}
SEEDS=${SEEDS:-1..10000}
SWEEP_DIR=${SWEEP_DIR:-vecsra-sweep}
# Slurm sets the array's size; shard K of N is the seeds whose index is K modulo N.
SHARDS=${SLURM_ARRAY_TASK_COUNT}
mkdir -p "$SWEEP_DIR"

status=0
vecsra-cli sweep --scenario "$SCENARIO" --seeds "$SEEDS" \
    --shard "$SLURM_ARRAY_TASK_ID/$SHARDS" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
    --out "$SWEEP_DIR/shard-$SLURM_ARRAY_TASK_ID.jsonl" || status=$?
# Exit 1 means some mission failed: a result, written in the lines. Exit 2 is bad input.
[ "$status" -le 1 ]
