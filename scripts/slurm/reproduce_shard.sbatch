#!/usr/bin/env bash
# One task of a Slurm array running `ompl_dqn reproduce` shards (submitted by scripts/slurm/submit.sh):
# task i of n trains and evaluates runs i, i+n, ... into OUTPUT/reproduce/runs/ and writes no report.
# Arguments: BIN OUTPUT [REPRODUCE_ARGS...]. exec, so that Slurm's SIGTERM at the time limit reaches ompl_dqn,
# which keeps its finished runs and leaves checkpoints the next submission resumes from.
set -euo pipefail
bin=$1 output=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?is not set: run this as a task of a Slurm array (scripts/slurm/submit.sh)}"
: "${SLURM_ARRAY_TASK_COUNT:?is not set: run this as a task of a Slurm array (scripts/slurm/submit.sh)}"
exec "$bin" reproduce "$@" --output "$output" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT"
