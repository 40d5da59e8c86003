#!/usr/bin/env bash
# One task of a Slurm array running `ompl_dqn benchmark` shards (submitted by scripts/slurm/submit.sh): task i
# of n runs queries k with k % n == i and writes OUTPUT/shard_I_of_N.log (OMPL's log), .db, .md and figures.
# Arguments: BIN OUTPUT [BENCHMARK_ARGS...]
set -euo pipefail
bin=$1 output=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?is not set: run this as a task of a Slurm array (scripts/slurm/submit.sh)}"
: "${SLURM_ARRAY_TASK_COUNT:?is not set: run this as a task of a Slurm array (scripts/slurm/submit.sh)}"
i=$SLURM_ARRAY_TASK_ID n=$SLURM_ARRAY_TASK_COUNT
exec "$bin" benchmark "$@" --shard "$i/$n" --output "$output/shard_${i}_of_$n"
