#!/usr/bin/env bash
# The job that collects a `benchmark` array (submitted by scripts/slurm/submit.sh, after every task succeeded):
# one call of OMPL's ompl_benchmark_statistics reads the N shards' logs into OUTPUT/benchmark.db, one experiment
# per shard, every run of every query once. The database is written beside and renamed into place, so a
# collect job run again replaces it instead of adding the runs twice.
# Arguments: OUTPUT N
set -euo pipefail
output=$1 n=$2
logs=()
for ((i = 0; i < n; ++i)); do
  log=$output/shard_${i}_of_$n.log
  [ -s "$log" ] || { echo "benchmark_collect: $log is missing or empty" >&2; exit 1; }
  logs+=("$log")
done
db=$output/benchmark.db
rm -f "$db.partial"
ompl_benchmark_statistics "${logs[@]}" -d "$db.partial"
mv -f "$db.partial" "$db"
echo "benchmark_collect: merged ${#logs[@]} shard logs into $db"
