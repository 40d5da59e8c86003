#!/usr/bin/env bash
# scripts/slurm/ on a real one-node Slurm cluster: munged, slurmctld and slurmd from Debian's munge and
# slurm-wlm, brought up on localhost in a scratch directory (its own munge key and socket, free ports, a
# slurm.conf whose node line is `slurmd -C`'s), so nothing of the machine's own Slurm or munge is used or
# touched. Through submit.sh it runs
# - a reproduce array of 2 shards (the 2 runs of one setting, kind and seed: the cheapest reproduce in which
#   shards matter) and its collect job; the collected report must equal the single-machine run of the same
#   command (shards 0/2 and 1/2, then the collecting run) in every byte but the wall-clock times;
# - a benchmark array of 3 shards over 6 paper worlds with the deterministic grid planners and the shipped
#   model, and its collect job (one ompl_benchmark_statistics call); the merged database must hold, per
#   planner, the same runs as one unsharded run: the same count and the same success and length attributes;
# - a benchmark array with a shard that holds no query (2 shards of 1 query): the failed task cancels the collect job
#   (--kill-on-invalid-dep) and submit.sh --wait fails instead of waiting forever.
# Skipped (exit 77, with the reason) without the tools, without root, or when the daemons do not start. Every
# wait has a time limit; the trap cancels what is left, stops the daemons by their PIDs and removes the
# scratch directory, and each daemon also runs under `timeout` so that none outlives a killed test.
set -u
bin=$(realpath "$1")
submit=$2/submit.sh
skip() {
  echo "SKIP: $*"
  exit 77
}
for tool in munged mungekey munge slurmctld slurmd sbatch sinfo squeue scancel sqlite3 python3 ompl_benchmark_statistics timeout; do
  command -v "$tool" >/dev/null ||
    skip "$tool is not on PATH (Debian: munge, slurm-wlm, sqlite3, ompl-demos; scripts/install_deps.sh installs them)"
done
[ "$(id -u)" = 0 ] || skip "a Slurm node runs its jobs as their user, so slurmd needs root (this is uid $(id -u))"

fails=0
fail() {
  echo "FAIL: $*"
  fails=$((fails + 1))
}
s=$(mktemp -d)
chmod 755 "$s" # munged wants its socket's directory searchable by every user
daemons=()     # PIDs, in the order to stop them: slurmd, slurmctld, munged
stop() {
  if [ "${#daemons[@]}" -gt 1 ]; then
    scancel --full --user "$(id -un)" >/dev/null 2>&1
    for _ in $(seq 40); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.25
    done
  fi
  for pid in "${daemons[@]}"; do
    kill "$pid" 2>/dev/null
    for _ in $(seq 40); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.25
    done
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
  done
  rm -rf "$s"
}
trap stop EXIT
trap 'exit 130' INT TERM
# A daemon in the foreground of a background `timeout`: its PID is the one to stop, and a test killed before
# its trap runs leaves nothing behind for longer than the limit.
start() {
  local log=$1
  shift
  timeout 600 "$@" >"$log" 2>&1 &
  daemons=("$!" "${daemons[@]}")
}

# munge: a key and a socket of this test's own.
mungekey -c -k "$s/munge.key" >/dev/null 2>&1 || skip "mungekey cannot create a key in $s"
start "$s/munged.out" munged -F --socket="$s/munge.socket" --key-file="$s/munge.key" --log-file="$s/munged.log" \
  --pid-file="$s/munged.pid" --seed-file="$s/munged.seed"
for _ in $(seq 40); do
  [ -S "$s/munge.socket" ] && break
  sleep 0.25
done
munge -n -S "$s/munge.socket" | unmunge -S "$s/munge.socket" >/dev/null 2>&1 ||
  skip "munged does not start: $(tail -n 3 "$s/munged.out")"

# Two free TCP ports for slurmctld and slurmd (a port that accepts a connection is taken).
free_port() {
  local p
  for _ in $(seq 50); do
    p=$((20000 + RANDOM % 30000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null && [ "$p" != "${1:-}" ]; then
      echo "$p"
      return 0
    fi
  done
  return 1
}
ctld_port=$(free_port) || skip "no free TCP port"
slurmd_port=$(free_port "$ctld_port") || skip "no free TCP port"
node=$(slurmd -C 2>/dev/null | grep -m1 '^NodeName=') || skip "slurmd -C does not describe this machine"
mkdir -p "$s/state" "$s/spool"
cat >"$s/slurm.conf" <<EOF
ClusterName=ompl_dqn_test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$s/munge.socket
StateSaveLocation=$s/state
SlurmdSpoolDir=$s/spool
SlurmctldPidFile=$s/slurmctld.pid
SlurmdPidFile=$s/slurmd.pid
SlurmctldLogFile=$s/slurmctld.log
SlurmdLogFile=$s/slurmd.log
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 ${node#NodeName=* }
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$s/slurm.conf
start "$s/slurmctld.out" slurmctld -D -f "$SLURM_CONF"
start "$s/slurmd.out" slurmd -D -N localhost -f "$SLURM_CONF"
state=""
for _ in $(seq 60); do
  state=$(sinfo -h -o %T 2>/dev/null)
  [ "$state" = idle ] && break
  sleep 0.25
done
[ "$state" = idle ] ||
  skip "the Slurm node is not idle after 15 s (state '$state'): $(tail -n 2 "$s/slurmctld.log" "$s/slurmd.log" 2>&1)"
echo "slurm: a one-node cluster on ports $ctld_port/$slurmd_port in $s"

# --- submit.sh's usage (no job submitted) ---
"$submit" --help >"$s/help" 2>&1 || fail "submit.sh --help: exit $?"
grep -q "^Usage: scripts/slurm/submit.sh reproduce|benchmark" "$s/help" || fail "submit.sh --help prints no usage"
for bad in "reproduce" "bogus --shards 2 --output x" "reproduce --shards 0 --output x" "benchmark --shards 2" \
  "reproduce --shards 2 --output x -- --shard 0/2"; do
  # shellcheck disable=SC2086
  (cd "$s" && "$submit" $bad >"$s/out" 2>"$s/err")
  rc=$?
  if [ "$rc" != 2 ] || [ "$(wc -l <"$s/err")" != 1 ]; then
    fail "submit.sh $bad: exit $rc, expected 2 with one line: $(cat "$s/err")"
  fi
done
[ -z "$(squeue -h -o %i)" ] || fail "a refused submit.sh submitted a job"

# --- the arrays, submitted at once; the single-machine runs meanwhile ---
# --jobs 1 is given, so that submit.sh adds nothing and the collect job's command line (the report's
# "Made by" line) is the single-machine run's; the same relative --output r, in two directories.
reproduce=(--settings defaults --kinds simple --seeds 1 --ablation-seeds 0 --episodes 100 --test-maps 20
  --eval-maps 10 --eval-every 50 --protocol-maps 4 --jobs 1)
# shellcheck disable=SC2054 # the planner list is one argument
benchmark=(--random 75 --maps 6 --seed 3 --planners GridAStar,GridGreedy,GridWindow,DQN --runs 2 --time 0.5)
mkdir -p "$s/slurm_r" "$s/local_r" "$s/slurm_b" "$s/local_b" "$s/slurm_bad"
limit=(timeout 240) # each submit.sh --wait; the jobs themselves have --time 4 (minutes)
(cd "$s/slurm_r" && "${limit[@]}" "$submit" reproduce --shards 2 --output r --bin "$bin" --time 4 --wait \
  -- "${reproduce[@]}" >"$s/submit_r.out" 2>&1) &
wait_r=$!
(cd "$s/slurm_b" && "${limit[@]}" "$submit" benchmark --shards 3 --output b --bin "$bin" --time 4 --wait \
  -- "${benchmark[@]}" >"$s/submit_b.out" 2>&1) &
wait_b=$!
# 2 shards of 1 query: shard 1 holds none and fails.
(cd "$s/slurm_bad" && "${limit[@]}" "$submit" benchmark --shards 2 --output b --bin "$bin" --time 4 --wait \
  -- --random 75 --maps 1 --planners GridAStar >"$s/submit_bad.out" 2>&1) &
wait_bad=$!

(
  cd "$s/local_r" || exit 1
  for shard in 0/2 1/2; do "$bin" reproduce "${reproduce[@]}" --output r --shard "$shard" || exit 1; done
  "$bin" reproduce "${reproduce[@]}" --output r
) >"$s/local_r.out" 2>&1 || fail "the single-machine reproduce: $(tail -n 3 "$s/local_r.out")"
(cd "$s/local_b" && "$bin" benchmark "${benchmark[@]}" --output all >"$s/local_b.out" 2>&1) ||
  fail "the single-machine benchmark: $(tail -n 3 "$s/local_b.out")"

wait "$wait_r" || fail "submit.sh reproduce --wait: exit $?: $(cat "$s/submit_r.out")"
wait "$wait_b" || fail "submit.sh benchmark --wait: exit $?: $(cat "$s/submit_b.out")"
wait "$wait_bad"
rc=$?
[ "$rc" = 1 ] || fail "submit.sh --wait on a failing array: exit $rc, expected 1: $(cat "$s/submit_bad.out")"
grep -q "^array job [0-9]*: 2 tasks of ompl_dqn reproduce " "$s/submit_r.out" ||
  fail "submit.sh does not print the array job's id: $(cat "$s/submit_r.out")"
grep -q "^collect job [0-9]* (after every task of [0-9]* succeeded): r/RESULTS.md" "$s/submit_r.out" ||
  fail "submit.sh does not print the collect job's id and the report: $(cat "$s/submit_r.out")"

# --- reproduce: every shard trained its run, the collect job none, and the report is the single machine's ---
r=$s/slurm_r/r
for i in 0 1; do
  grep -q "reproduce: shard $i/2 done" "$r"/slurm/ompl_dqn_reproduce_*_"$i".out 2>/dev/null ||
    fail "array task $i did not run shard $i/2"
done
grep -q " 0 to train" "$r"/slurm/ompl_dqn_reproduce_collect_*.out 2>/dev/null ||
  fail "the collect job trained runs: $(cat "$r"/slurm/ompl_dqn_reproduce_collect_*.out 2>&1)"
# What is left out, and why: wall-clock times, which differ between any two runs of the same command:
# RESULTS.md's "Training time (s)" column (a run's training time) and its "Training the N runs took ..."
# line (their sum and this invocation's time); runs.csv's wall_time_s column. Nothing in them is a path (the
# same relative --output), so nothing else is left out. The figures are compared byte for byte.
mask_md() {
  awk -F'|' -v OFS='|' '
    /^Training the [0-9]+ runs took / {print "(wall-clock line)"; next}
    !/^\|/ {col = 0; print; next}
    !col {for (i = 1; i <= NF; ++i) if ($i == " Training time (s) ") col = i}
    col {$col = " (wall clock) "}
    {print}' "$1"
}
mask_csv() {
  awk -F, -v OFS=, 'NR == 1 {for (i = 1; i <= NF; ++i) if ($i == "wall_time_s") col = i} col {$col = "-"} {print}' "$1"
}
l=$s/local_r/r
if [ -s "$r/RESULTS.md" ] && [ -s "$l/RESULTS.md" ]; then
  if ! grep -q "Training time (s)" "$l/RESULTS.md" || ! grep -q "^Training the 2 runs took " "$l/RESULTS.md"; then
    fail "RESULTS.md no longer has the wall-clock column and line this test masks"
  fi
  mask_md "$l/RESULTS.md" | grep -q "^| simple | screened (1 seeds) | .* | (wall clock) | 90 |$" ||
    fail "the masked report lost its rows: $(mask_md "$l/RESULTS.md")"
  diff <(mask_md "$l/RESULTS.md") <(mask_md "$r/RESULTS.md") >"$s/diff" ||
    fail "RESULTS.md from Slurm differs from the single machine's: $(cat "$s/diff")"
  diff <(mask_csv "$l/reproduce/runs.csv") <(mask_csv "$r/reproduce/runs.csv") >"$s/diff" ||
    fail "runs.csv from Slurm differs from the single machine's: $(cat "$s/diff")"
  [ "$(wc -l <"$r/reproduce/runs.csv")" = 3 ] || fail "runs.csv has not a header and 2 runs"
  figures=$(cd "$l" && ls reproduce/*.png)
  [ "$(echo "$figures" | wc -l)" = 5 ] || fail "expected 5 figures, found: $figures"
  for f in $figures; do cmp -s "$l/$f" "$r/$f" || fail "$f from Slurm differs from the single machine's"; done
else
  fail "no RESULTS.md from Slurm or from the single machine"
fi

# --- benchmark: the merged database holds every query's runs, as one unsharded run does ---
db=$s/slurm_b/b/benchmark.db
for i in 0 1 2; do [ -s "$s/slurm_b/b/shard_${i}_of_3.log" ] || fail "no log of benchmark shard $i/3"; done
grep -q "merged 3 shard logs into b/benchmark.db" "$s"/slurm_b/b/slurm/ompl_dqn_benchmark_collect_*.out 2>/dev/null ||
  fail "the benchmark collect job did not merge the 3 logs"
if [ -s "$db" ] && [ -s "$s/local_b/all.db" ]; then
  # Per planner, the sorted runs' deterministic attributes; left out: the times (time, solve_time: wall
  # clock), memory, the row ids and query (a shard numbers its queries from 0). 6 queries x 2 runs each.
  python3 - "$s/local_b/all.db" "$db" <<'EOF' || fail "the merged benchmark database differs from the unsharded run's"
import sqlite3, sys
columns = ("solved, approximate_solution, correct_solution, correct_solution_strict, status, solution_length, "
           "optimal_length, length_ratio, path_cells, solution_segments, steps, fallback_used")
def runs(path):
    db = sqlite3.connect(path)
    experiments = db.execute("SELECT COUNT(*) FROM experiments").fetchone()[0]
    out = {}
    for planner, *row in db.execute(f"SELECT p.name, {columns} FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id"):
        out.setdefault(planner, []).append(tuple(row))
    return experiments, {p: sorted(v, key=repr) for p, v in out.items()}
(e1, single), (e3, merged) = runs(sys.argv[1]), runs(sys.argv[2])
ok = e1 == 1 and e3 == 3
ok &= sorted(single) == sorted(merged) == sorted("geometric_" + p for p in ("GridAStar", "GridGreedy", "GridWindow", "DQN"))
for p in single:
    n = len(merged.get(p, []))
    if n != 12 or len(single[p]) != 12:
        print(f"{p}: {len(single[p])} runs in the unsharded database, {n} merged, expected 12"); ok = False
    elif single[p] != merged[p]:
        print(f"{p}: the runs differ: {single[p]} against {merged[p]}"); ok = False
    if not any(r[0] and r[5] for r in single[p]):
        print(f"{p}: no solved run with a length"); ok = False
print(f"experiments: {e1} unsharded, {e3} merged")
sys.exit(0 if ok else 1)
EOF
else
  fail "no merged database from Slurm or no single-machine one"
fi
[ ! -e "$s/slurm_bad/b/benchmark.db" ] || fail "the collect job of a failed array merged a database"
grep -q "holds no query" "$s"/slurm_bad/b/slurm/ompl_dqn_benchmark_*_1.out 2>/dev/null ||
  fail "the failing shard does not say why"

if [ "$fails" -ne 0 ]; then
  echo "$fails Slurm checks failed"
  exit 1
fi
echo "all Slurm checks passed"
