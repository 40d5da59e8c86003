#!/usr/bin/env bash
# Exit codes and messages of the ompl_dqn command line: usage errors exit 2, bad files exit 1 with one line
# naming the file, good runs exit 0 and write what they promise.
set -u
bin="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
expect() {  # expect CODE DESCRIPTION -- command...
  local want=$1 what=$2
  shift 3
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: $what: exit $got, expected $want"; cat "$tmp/err"; fails=$((fails + 1))
  else
    echo "ok: $what"
  fi
}
expect_err_line() {  # the last command printed exactly one stderr line containing $1
  if [ "$(wc -l <"$tmp/err")" -ne 1 ] || ! grep -q -- "$1" "$tmp/err"; then
    echo "FAIL: expected one stderr line naming '$1', got:"; cat "$tmp/err"; fails=$((fails + 1))
  fi
}

expect 2 "no command" -- "$bin"
expect 0 "top-level help" -- "$bin" --help
expect 2 "unknown command" -- "$bin" frobnicate
for c in convert benchmark train plan reproduce inspect; do
  expect 0 "$c --help" -- "$bin" $c --help
  grep -q "usage: ompl_dqn $c" "$tmp/out" || { echo "FAIL: $c --help shows no usage"; fails=$((fails + 1)); }
done
expect 2 "convert without arguments" -- "$bin" convert
expect 2 "convert with an unknown option" -- "$bin" convert a.map b.yaml --bogus
expect 2 "convert to an unknown output type" -- "$bin" convert a.map b.jpg
expect 2 "convert with an inverted z band" -- "$bin" convert a.bt b.png --zmin 2 --zmax 1
expect 1 "convert a missing file" -- "$bin" convert "$tmp/missing.map" "$tmp/o.yaml"
expect_err_line "missing.map"
printf 'type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n' >"$tmp/bad.map"
expect 1 "convert a malformed map" -- "$bin" convert "$tmp/bad.map" "$tmp/o.yaml"
expect_err_line "bad.map:6"
[ ! -e "$tmp/o.yaml" ] || { echo "FAIL: a failed convert left output"; fails=$((fails + 1)); }
expect 2 "benchmark without a map set" -- "$bin" benchmark --output "$tmp/b"
expect 2 "benchmark with a bad shard" -- "$bin" benchmark --random 40 --maps 2 --shard 3/2 --output "$tmp/b"
expect 2 "benchmark with an unknown planner" -- "$bin" benchmark --random 40 --maps 2 --planners Foo --output "$tmp/b"
expect 2 "benchmark with a bad start" -- "$bin" benchmark --map "$tmp/bad.map" --start 1 --goal 2,2 --output "$tmp/b"

expect 2 "train without --output" -- "$bin" train
expect 2 "train with a negative learning rate" -- "$bin" train --output "$tmp/x.model" --lr -1
expect 2 "train with a batch larger than the buffer" -- "$bin" train --output "$tmp/x.model" --batch 600 --buffer 500
expect 2 "train with a bad replay" -- "$bin" train --output "$tmp/x.model" --replay prioritised
# Every numeric train option has a range, checked before work starts: one line naming the option and range.
train_refuses() {  # train_refuses "MESSAGE PART" OPTIONS...
  local part=$1
  shift
  expect 2 "train $*" -- "$bin" train --output "$tmp/x.model" "$@"
  expect_err_line "$part"
}
train_refuses "--buffer must be an integer in \[1, 10000000\], got '-1'" --buffer -1
train_refuses "--buffer must be an integer" --buffer 1e8
train_refuses "--batch must be an integer in \[1, 4096\], got '-1'" --batch -1
train_refuses "--seed must be an integer in \[0, 2^64-1\], got '-1'" --seed -1
train_refuses "--pairs must be paper, corners or free, got '-1'" --pairs -1
train_refuses "--size must be an integer in \[3, 1024\], got '100000'" --size 100000
train_refuses "--draw-budget must be a number in \[1, 1000\], got 'inf'" --draw-budget inf
train_refuses "--draw-budget must be a number in \[1, 1000\], got '1e15'" --draw-budget 1e15
train_refuses "--hidden must be 1 to 16 layer sizes" --hidden "$(printf '8,%.0s' $(seq 63))8"
train_refuses "--min-pair-distance must be a number in \[0, 10000\], got 'inf'" --min-pair-distance inf
train_refuses "--min-pair-distance 100 exceeds the training worlds' diagonal" --min-pair-distance 100
train_refuses "--curriculum-start must be a number in \[1, 10000\], got 'inf'" --curriculum-start inf
train_refuses "--buffer 10000000: transitions of 8453 floats need" --buffer 10000000 --radius 32
train_refuses "--episodes must be an integer in \[1, 100000000\], got 'nan'" --episodes nan
[ -e "$tmp/x.model" ] && { echo "FAIL: a refused train wrote a model"; fails=$((fails + 1)); }
# Outputs are checked before the work starts, one writer holds OUTPUT.lock, stale temporaries are removed.
micro=(--episodes 3 --hidden 8 --buffer 64 --batch 8 --warmup 8 --radius 1 --eval-every 0 --size 5 --max-obstacles 3)
expect 2 "train --output into a directory name" -- "$bin" train "${micro[@]}" --output "$tmp/outdir/"
expect_err_line "--output must be a file name"
expect 1 "train --output in a missing directory" -- "$bin" train "${micro[@]}" --output "$tmp/missing/x.model"
expect_err_line "cannot write $tmp/missing/x.model: directory $tmp/missing"
mkdir "$tmp/isdir.model"
expect 1 "train --output naming a directory" -- "$bin" train "${micro[@]}" --output "$tmp/isdir.model"
expect_err_line "cannot write $tmp/isdir.model: it is a directory"
exec 9>"$tmp/locked.model.lock"
flock 9
expect 1 "a second writer of one output" -- "$bin" train "${micro[@]}" --output "$tmp/locked.model"
expect_err_line "locked.model is being written by another run"
exec 9>&-
[ -e "$tmp/locked.model" ] || [ -e "$tmp/locked.model.csv" ] && { echo "FAIL: the refused writer wrote"; fails=$((fails + 1)); }
expect 0 "the output once the lock is free" -- "$bin" train "${micro[@]}" --output "$tmp/locked.model"
: >"$tmp/stale.model.csv.tmp.999999"
: >"$tmp/stale.model.tmp.$$"
expect 0 "a run after a killed one" -- "$bin" train "${micro[@]}" --output "$tmp/stale.model"
[ -e "$tmp/stale.model.csv.tmp.999999" ] && { echo "FAIL: a dead run's temporary was left"; fails=$((fails + 1)); }
[ -e "$tmp/stale.model.tmp.$$" ] || { echo "FAIL: a live process's temporary was removed"; fails=$((fails + 1)); }
rm -f "$tmp/stale.model.tmp.$$"
tiny=(--pool 10 --eval-every 10 --eval-maps 4 --warmup 50 --buffer 500 --batch 16 --hidden 16,16 --checkpoint-every 10)
expect 0 "a tiny training run" -- "$bin" train --episodes 30 "${tiny[@]}" --output "$tmp/m.model"
for f in m.model m.model.csv m.model.ckpt m.model.png; do
  [ -s "$tmp/$f" ] || { echo "FAIL: train did not write $f"; fails=$((fails + 1)); }
done
expect 0 "resuming it to 40 episodes" -- "$bin" train --episodes 40 "${tiny[@]}" --output "$tmp/m.model" --resume
rows=$(($(wc -l <"$tmp/m.model.csv") - 1))
[ "$rows" = 40 ] || { echo "FAIL: resumed log has $rows rows, expected 40"; fails=$((fails + 1)); }
expect 1 "resuming with other options" -- "$bin" train --episodes 40 "${tiny[@]}" --lr 0.01 --output "$tmp/m.model" --resume
expect_err_line "m.model.ckpt"

expect 0 "plan with the trained model" -- "$bin" plan --model "$tmp/m.model" --random 40 --seed 3 --fallback search \
  --compare --png "$tmp/plan.png"
[ -s "$tmp/plan.png" ] || { echo "FAIL: plan wrote no picture"; fails=$((fails + 1)); }
expect 2 "plan without --model" -- "$bin" plan --random 40
expect 1 "plan with a corrupt model" -- "$bin" plan --model "$tmp/bad.map" --random 40
expect 0 "benchmark with a model" -- "$bin" benchmark --random 40 --maps 3 --planners GridGreedy \
  --model tiny="$tmp/m.model" --time 0.2 --output "$tmp/bm"
grep -q "| tiny_plain | 3 |" "$tmp/bm.md" || { echo "FAIL: no tiny_plain row"; cat "$tmp/bm.md"; fails=$((fails + 1)); }
expect 2 "benchmark with a bad --model" -- "$bin" benchmark --random 40 --maps 3 --model tiny --output "$tmp/bm"

cat >"$tmp/exp.ini" <<INI
[problem]
random = 40
maps = 3
seed = 5
[benchmark]
time_limit = 0.2
run_count = 2
output = exp
[planner]
fast = 
gridastar =
dqn_tiny = model:m.model,fallback:search
INI
sed -i 's/^fast = $/rrtconnect = range:3.0/' "$tmp/exp.ini"
expect 0 "benchmark from an experiment file" -- "$bin" benchmark --config "$tmp/exp.ini"
expect 0 "an experiment file with its output overridden" -- "$bin" benchmark --config "$tmp/exp.ini" \
  --output "$tmp/exp2" --model dqn_tiny="$tmp/m.model"
[ -s "$tmp/exp2.md" ] || { echo "FAIL: --output did not override the experiment's"; fails=$((fails + 1)); }
grep -q "| dqn_tiny | 6 | 100.0 % |" "$tmp/exp.md" || { echo "FAIL: experiment summary"; cat "$tmp/exp.md"; fails=$((fails + 1)); }
printf '[planner]\nwarp_drive =\n' >"$tmp/bad.ini"
expect 1 "an experiment file with an unknown planner" -- "$bin" benchmark --config "$tmp/bad.ini"
expect_err_line "bad.ini"

# Ctrl-C: a checkpoint is written, the exit status is 130, and --resume continues from it.
"$bin" train --episodes 100000 "${tiny[@]}" --output "$tmp/int.model" >/dev/null 2>"$tmp/int.err" &
pid=$!
for _ in $(seq 300); do [ -s "$tmp/int.model.csv" ] && break; sleep 0.1; done
kill -INT "$pid"
wait "$pid"
rc=$?
[ "$rc" = 130 ] || { echo "FAIL: interrupted training exited $rc, expected 130"; cat "$tmp/int.err"; fails=$((fails + 1)); }
[ -s "$tmp/int.model.ckpt" ] || { echo "FAIL: no checkpoint after SIGINT"; fails=$((fails + 1)); }
done_rows=$(($(wc -l <"$tmp/int.model.csv") - 1))
expect 0 "resuming the interrupted run" -- "$bin" train --episodes $((done_rows + 5)) "${tiny[@]}" \
  --output "$tmp/int.model" --resume

# A stop request while 100000 pool maps are made ends the run there (exit 130), not after them.
"$bin" train --pool 100000 --output "$tmp/pool.model" >/dev/null 2>"$tmp/pool.err" &
pid=$!
for _ in $(seq 300); do [ -s "$tmp/pool.model.maps/world_00000.bt" ] && break; sleep 0.1; done
kill -INT "$pid"
wait "$pid"
rc=$?
[ "$rc" = 130 ] || { echo "FAIL: SIGINT during map generation: exit $rc, expected 130"; cat "$tmp/pool.err"; fails=$((fails + 1)); }
[ "$(ls "$tmp/pool.model.maps" | wc -l)" -lt 100000 ] || { echo "FAIL: the pool was finished despite SIGINT"; fails=$((fails + 1)); }

# inspect and reproduce: usage errors exit 2, unreadable or malformed files exit 1 with one line naming them.
expect 2 "inspect without a model" -- "$bin" inspect
expect 2 "inspect with an unknown option" -- "$bin" inspect "$tmp/m.model" --bogus
expect 1 "inspect a missing model" -- "$bin" inspect "$tmp/nothing.model"
expect_err_line "nothing.model"
expect 1 "inspect a corrupt model" -- "$bin" inspect "$tmp/bad.map"
expect_err_line "bad.map"
head -c 100 "$tmp/m.model" >"$tmp/cut.model"
expect 1 "inspect a truncated model" -- "$bin" inspect "$tmp/cut.model"
expect_err_line "cut.model"
expect 0 "inspect a model" -- "$bin" inspect "$tmp/m.model"
grep -q "weights_crc32: " "$tmp/out" || { echo "FAIL: inspect shows no weights CRC"; fails=$((fails + 1)); }
expect 2 "plan with an unknown planner" -- "$bin" plan --planner Warp --random 40
expect 2 "plan with a bad start" -- "$bin" plan --planner GridAStar --random 40 --start 1
expect 1 "plan on a malformed map" -- "$bin" plan --planner GridAStar --map "$tmp/bad.map" --start 0,0 --goal 1,1
expect_err_line "bad.map"
expect 2 "reproduce with zero seeds" -- "$bin" reproduce --seeds 0 --output "$tmp/r"
expect 2 "reproduce with an unknown kind" -- "$bin" reproduce --kinds cave --output "$tmp/r"
expect 2 "reproduce with an unknown setting" -- "$bin" reproduce --settings magic --output "$tmp/r"
expect 2 "reproduce with a bad shard" -- "$bin" reproduce --shard 2/2 --output "$tmp/r"
[ ! -e "$tmp/r/RESULTS.md" ] || { echo "FAIL: a failed reproduce wrote RESULTS.md"; fails=$((fails + 1)); }

geb=/usr/share/doc/liboctomap-dev/examples/data/geb079.bt
expect 0 "convert the real scan to PGM+YAML" -- "$bin" convert "$geb" "$tmp/geb.yaml" --zmin 0.2 --zmax 1.5
[ -s "$tmp/geb.pgm" ] && [ -s "$tmp/geb.yaml" ] || { echo "FAIL: convert wrote no PGM+YAML"; fails=$((fails + 1)); }
expect 0 "convert the PGM+YAML back to PNG" -- "$bin" convert "$tmp/geb.yaml" "$tmp/geb.png"
expect 0 "benchmark two shards" -- "$bin" benchmark --random 75 --maps 4 --planners RRTConnect,GridAStar --runs 2 \
  --time 0.5 --output "$tmp/s0" --shard 0/2
expect 0 "benchmark the other shard" -- "$bin" benchmark --random 75 --maps 4 --planners RRTConnect,GridAStar \
  --runs 2 --time 0.5 --output "$tmp/s1" --shard 1/2
for f in s0.log s0.db s0.md s0_summary.png s0_paths.png; do
  [ -s "$tmp/$f" ] || { echo "FAIL: benchmark did not write $f"; fails=$((fails + 1)); }
done
ompl_benchmark_statistics "$tmp/s0.log" "$tmp/s1.log" -d "$tmp/all.db" >/dev/null
runs=$(sqlite3 "$tmp/all.db" "SELECT COUNT(*) FROM runs")
[ "$runs" = 16 ] || { echo "FAIL: merged shards hold $runs runs, expected 16"; fails=$((fails + 1)); }
grep -q "| GridAStar | 4 | 100.0 % |" "$tmp/s0.md" || { echo "FAIL: summary row"; cat "$tmp/s0.md"; fails=$((fails + 1)); }

if [ "$fails" -ne 0 ]; then echo "$fails CLI checks failed"; exit 1; fi
echo "all CLI checks passed"
