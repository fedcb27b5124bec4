#!/bin/bash
# Joins the shards of docs/examples/sweep.sbatch into one sweep (docs/sweeps.md): the lines of
# every run in seed order and the summary in $SWEEP_DIR/sweep.jsonl, the summary alone in
# $SWEEP_DIR/summary.json. Submit after the array with --dependency=afterok:JOBID.
#SBATCH --job-name=vecsra-sweep-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --output=vecsra-sweep-merge-%j.log
set -euo pipefail

SWEEP_DIR=${SWEEP_DIR:-vecsra-sweep}

status=0
vecsra-cli sweep merge "$SWEEP_DIR"/shard-*.jsonl --out "$SWEEP_DIR/sweep.jsonl" --json \
    > "$SWEEP_DIR/summary.json" || status=$?
# Exit 1: some mission failed (see failing_seeds in the summary); 2: a shard is missing,
# repeated, of another sweep, or has a bad line (the message names the file and line).
[ "$status" -le 1 ]
