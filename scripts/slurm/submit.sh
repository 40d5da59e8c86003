#!/usr/bin/env bash
# Submits `ompl_dqn reproduce` or `ompl_dqn benchmark` to Slurm as an array of shards and a dependent job that
# collects them. Every program is run with an argument vector; nothing goes through a shell string.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)

usage() {
  cat <<'EOF'
Usage: scripts/slurm/submit.sh reproduce|benchmark --shards N --output DIR [options] [-- ARGS...]

Submits a Slurm array of N tasks, task i running `ompl_dqn MODE ARGS... --shard i/N`
(i/N = $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT), and a collect job that starts once every task
succeeded (--dependency=afterok:ARRAY --kill-on-invalid-dep=yes: a failed task cancels it, it never waits
forever). Prints both job ids and where the outputs land.

  reproduce  task i trains and evaluates runs i, i+N, ... into DIR/reproduce/runs/; the collect job runs
             `ompl_dqn reproduce ARGS... --output DIR` without --shard, which trains nothing and writes
             DIR/RESULTS.md, DIR/reproduce/runs.csv and the figures from the finished runs.
  benchmark  task i runs queries k with k % N == i into DIR/shard_I_of_N.log (.db, .md, figures); the
             collect job merges the N logs into DIR/benchmark.db with one call of ompl_benchmark_statistics
             (one experiment per shard).
Slurm's logs of every job: DIR/slurm/.

Options:
  --shards N    number of array tasks, 1..1000 (a benchmark needs at least N queries)
  --output DIR  where everything lands. The jobs run in the current directory (sbatch --chdir), so a
                relative DIR is relative to it; both must be on a file system the nodes share.
  --bin FILE    the ompl_dqn program (default: ompl_dqn on PATH, else this checkout's build/demos/ompl_dqn)
  --cpus C      CPUs of each array task (default 1); reproduce gets --jobs C unless ARGS give --jobs
  --time LIMIT  time limit of each task and of the collect job, as sbatch --time takes it (30, 2:00:00)
  --wait        wait until the collect job has ended (sbatch --wait) and exit with its status
  -h, --help    this text

ARGS go to ompl_dqn unchanged, except --output and --shard, which this script sets. Other sbatch settings
come from sbatch's environment variables (SBATCH_PARTITION, SBATCH_ACCOUNT, SBATCH_QOS, ...); SLURM_CONF names
another cluster's slurm.conf.

Exit status: 0 submitted (with --wait: the collect job succeeded), 1 a submission or the collect job failed,
2 bad usage.
EOF
}

die() {
  echo "submit.sh: $*" >&2
  exit 2
}

mode="" shards="" output="" bin="" cpus=1 time="" wait_collect=0
args=()
[ $# -gt 0 ] || {
  usage >&2
  exit 2
}
case $1 in
  -h | --help)
    usage
    exit 0
    ;;
  reproduce | benchmark) mode=$1 ;;
  *) die "the first argument is reproduce or benchmark, got '$1' (see --help)" ;;
esac
shift
while [ $# -gt 0 ]; do
  case $1 in
    -h | --help)
      usage
      exit 0
      ;;
    --shards | --output | --bin | --cpus | --time)
      [ $# -ge 2 ] || die "$1 needs a value"
      case $1 in
        --shards) shards=$2 ;;
        --output) output=$2 ;;
        --bin) bin=$2 ;;
        --cpus) cpus=$2 ;;
        --time) time=$2 ;;
      esac
      shift 2
      ;;
    --wait)
      wait_collect=1
      shift
      ;;
    --)
      shift
      args=("$@")
      break
      ;;
    *) die "unknown option '$1' (ompl_dqn's own options go after --; see --help)" ;;
  esac
done

if ! [[ $shards =~ ^[0-9]{1,4}$ ]] || [ "$((10#$shards))" -lt 1 ] || [ "$((10#$shards))" -gt 1000 ]; then
  die "--shards must be a number in [1, 1000], got '$shards'"
fi
shards=$((10#$shards))
[ -n "$output" ] || die "--output DIR is required"
if ! [[ $cpus =~ ^[0-9]{1,4}$ ]] || [ "$((10#$cpus))" -lt 1 ]; then
  die "--cpus must be a number in [1, 9999], got '$cpus'"
fi
cpus=$((10#$cpus))
has_jobs=0
for a in "${args[@]}"; do
  case $a in
    --output | --output=* | --shard | --shard=*)
      die "'$a' after --: submit.sh sets --shard itself, and --output is its own option (before --)"
      ;;
    --jobs | --jobs=*) has_jobs=1 ;;
  esac
done
if [ "$mode" = reproduce ] && [ "$has_jobs" = 0 ]; then args+=(--jobs "$cpus"); fi

if [ -z "$bin" ]; then
  bin=$(command -v ompl_dqn || true)
  [ -n "$bin" ] || bin=$here/../../build/demos/ompl_dqn
fi
if [ ! -x "$bin" ] || [ -d "$bin" ]; then die "--bin: '$bin' is not an executable program"; fi
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
command -v sbatch >/dev/null || {
  echo "submit.sh: sbatch is not installed (Debian: slurm-client, part of slurm-wlm)" >&2
  exit 1
}

mkdir -p "$output/slurm"
common=(--parsable --chdir "$PWD")
[ -z "$time" ] || common+=(--time "$time")

# The array: tasks 0..N-1, so that $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT is i/N.
array=$(sbatch "${common[@]}" --job-name "ompl_dqn_$mode" --array "0-$((shards - 1))" --cpus-per-task "$cpus" \
  --output "$output/slurm/%x_%A_%a.out" "$here/${mode}_shard.sbatch" "$bin" "$output" "${args[@]}") || {
  echo "submit.sh: sbatch refused the array job" >&2
  exit 1
}
array=${array%%;*}
echo "array job $array: $shards tasks of ompl_dqn $mode ${args[*]} --shard i/$shards;" \
  "Slurm logs $output/slurm/ompl_dqn_${mode}_${array}_I.out"

collect=(sbatch "${common[@]}" --job-name "ompl_dqn_${mode}_collect" --dependency "afterok:$array"
  --kill-on-invalid-dep=yes --output "$output/slurm/%x_%j.out")
[ "$wait_collect" = 0 ] || collect+=(--wait)
if [ "$mode" = reproduce ]; then
  collect+=("$here/reproduce_collect.sbatch" "$bin" "$output" "${args[@]}")
  lands="$output/RESULTS.md, $output/reproduce/runs.csv and the figures in $output/reproduce/"
else
  collect+=("$here/benchmark_collect.sbatch" "$output" "$shards")
  lands="$output/benchmark.db (the shards' own outputs: $output/shard_I_of_$shards.*)"
fi
refused() {
  echo "submit.sh: sbatch refused the collect job; cancelling array job $array" >&2
  scancel "$array" || true
  exit 1
}
announce() {
  echo "collect job $1 (after every task of $array succeeded): $lands;" \
    "Slurm log $output/slurm/ompl_dqn_${mode}_collect_$1.out$2"
}
if [ "$wait_collect" = 0 ]; then
  id=$("${collect[@]}") || refused
  announce "${id%%;*}" ""
  exit 0
fi
# sbatch --wait prints the id when the job is submitted and returns the job's exit status when it has ended;
# the reading end of the pipe runs in this shell (lastpipe), so that it keeps the id.
shopt -s lastpipe
id=""
set +e
"${collect[@]}" | {
  IFS=';' read -r id _
  [ -z "$id" ] || announce "$id" "; waiting"
}
status=${PIPESTATUS[0]}
set -e
[ -n "$id" ] || refused
# A collect job cancelled because a task failed never ran, and sbatch --wait returns 0 for it: its state
# says what happened.
state=$(scontrol -o show job "$id" 2>/dev/null | grep -o 'JobState=[A-Z_]*' || true)
if [ "$status" -ne 0 ] || { [ -n "$state" ] && [ "$state" != JobState=COMPLETED ]; }; then
  echo "submit.sh: collect job $id did not succeed (sbatch --wait: exit $status, ${state:-JobState unknown});" \
    "Slurm's logs are in $output/slurm/" >&2
  exit 1
fi
echo "collected: $lands"
