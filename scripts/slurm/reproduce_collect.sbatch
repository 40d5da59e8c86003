#!/usr/bin/env bash
# The job that collects a `reproduce` array (submitted by scripts/slurm/submit.sh, after every task succeeded):
# the same command without --shard finds every run finished in OUTPUT/reproduce/runs/, trains nothing, and
# writes OUTPUT/RESULTS.md, OUTPUT/reproduce/runs.csv and the figures.
# Arguments: BIN OUTPUT [REPRODUCE_ARGS...]
set -euo pipefail
bin=$1 output=$2
shift 2
exec "$bin" reproduce "$@" --output "$output"
