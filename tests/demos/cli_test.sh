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
for c in convert benchmark train plan reproduce inspect info; do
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
# --family: generated map families, a third map-set source (issue 11): per-family and per-octant tables.
expect 0 "benchmark_family_writes_family_and_octant_tables" -- "$bin" benchmark --family random,mazes --maps 3 \
  --size 16 --seed 4 --planners GridGreedy,GridAStar --time 0.2 --output "$tmp/fam"
for want in "### Per family" "| random | 3 | GridGreedy |" "| mazes | 3 | GridAStar | 100.0 % | 1.000 | 1.000 |" \
  "| planner | E | NE | N | NW | W | SW | S | SE | spread (max - min) |" "| GridAStar | " "| GridAStar | 6 | 100.0 % |"; do
  grep -qF -- "$want" "$tmp/fam.md" || { echo "FAIL: fam.md lacks '$want'"; cat "$tmp/fam.md"; fails=$((fails + 1)); }
done
# A family's maps do not depend on the other families listed: the mazes rows are the same alone.
expect 0 "benchmark_family_maps_independent_of_the_list" -- "$bin" benchmark --family mazes --maps 3 --size 16 \
  --seed 4 --planners GridGreedy,GridAStar --time 0.2 --output "$tmp/fam1"
[ "$(grep -c '^| mazes ' "$tmp/fam1.md")" = 2 ] && [ "$(grep '^| mazes ' "$tmp/fam.md")" = "$(grep '^| mazes ' "$tmp/fam1.md")" ] ||
  { echo "FAIL: the mazes differ with the family list"; fails=$((fails + 1)); }
printf '[problem]\nfamily = rooms,corridors\nmaps = 2\nsize = 16\ndensity = 0.1\n[benchmark]\ntime_limit = 0.2\n[planner]\ngridastar =\n' >"$tmp/fam.ini"
expect 0 "benchmark_config_family" -- "$bin" benchmark --config "$tmp/fam.ini" --output "$tmp/famini"
grep -q "| corridors | 2 | gridastar | 100.0 % |" "$tmp/famini.md" || { echo "FAIL: no family rows from [problem] family"; cat "$tmp/famini.md"; fails=$((fails + 1)); }
expect 2 "benchmark_family_unknown_name_lists_the_families" -- "$bin" benchmark --family random,forest --output "$tmp/b"
expect_err_line "--family: unknown family 'forest' (families: random, rooms, mazes, corridors, offices)"
expect 2 "benchmark_family_with_random_is_a_usage_error" -- "$bin" benchmark --family random --random 40 --output "$tmp/b"
expect_err_line "give exactly one of --map FILE, --random N or --family A,B,..."
expect 2 "benchmark_family_size_bounded" -- "$bin" benchmark --family rooms --size 8 --output "$tmp/b"
expect_err_line "--family/--size/--density:"
expect 2 "benchmark_family_density_bounded" -- "$bin" benchmark --family random --density 0.6 --output "$tmp/b"
expect_err_line "--density must be"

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
train_refuses "--min-pair-distance 100 exceeds the training worlds' diagonal" --map-set paper --min-pair-distance 100
train_refuses "--curriculum-start must be a number in \[1, 10000\], got 'inf'" --curriculum-start inf
train_refuses "--buffer 10000000: transitions of 8461 floats need" --buffer 10000000 --radius 32
train_refuses "--episodes must be an integer in \[1, 100000000\], got 'nan'" --episodes nan
[ -e "$tmp/x.model" ] && { echo "FAIL: a refused train wrote a model"; fails=$((fails + 1)); }
# Outputs are checked before the work starts, one writer holds OUTPUT.lock, stale temporaries are removed.
micro=(--map-set paper --episodes 3 --hidden 8 --buffer 64 --batch 8 --warmup 8 --radius 1 --eval-every 0 --size 5 --max-obstacles 3)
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
tiny=(--map-set paper --pool 10 --eval-every 10 --eval-maps 4 --warmup 50 --buffer 500 --batch 16 --hidden 16,16 --checkpoint-every 10)
expect 0 "a tiny training run" -- "$bin" train --episodes 30 "${tiny[@]}" --output "$tmp/m.model"
for f in m.model m.model.csv m.model.ckpt m.model.png; do
  [ -s "$tmp/$f" ] || { echo "FAIL: train did not write $f"; fails=$((fails + 1)); }
done
expect 0 "resuming it to 40 episodes" -- "$bin" train --episodes 40 "${tiny[@]}" --output "$tmp/m.model" --resume
rows=$(($(wc -l <"$tmp/m.model.csv") - 1))
[ "$rows" = 40 ] || { echo "FAIL: resumed log has $rows rows, expected 40"; fails=$((fails + 1)); }
expect 1 "resuming with other options" -- "$bin" train --episodes 40 "${tiny[@]}" --lr 0.01 --output "$tmp/m.model" --resume
expect_err_line "m.model.ckpt: .*other options: --lr 0.001 in the checkpoint, 0.01 now; resume with"
expect 1 "resuming with another z band" -- "$bin" train --episodes 40 "${tiny[@]}" --zmin 0.1 --output "$tmp/m.model" --resume
expect_err_line "other options: --zmin -inf in the checkpoint, 0.1 now"

# --- train --map-set general and its --maps files (issue 11): a bad file is one line naming it, exit 1,
# before anything is written; a single user file trains; the log names what was read.
general_run=(--map-set general --max-size 24 --family-pool 6 --eval-every 10 --eval-maps 6 --warmup 50 --buffer 500
  --batch 16 --hidden 16,16)
general=("${general_run[@]}" --checkpoint-every 0)
printf 'type octile\nheight 3\nwidth 3\nmap\n@@@\n@.@\n@@@\n' >"$tmp/walled.map"
printf 'not an octree' >"$tmp/corrupt.bt"
for f in "$tmp/missing_user.yaml" "$tmp/corrupt.bt" "$tmp/walled.map"; do
  name=$(basename "$f")
  expect 1 "train --maps $name" -- "$bin" train --episodes 5 "${general[@]}" --maps "$f" --output "$tmp/bad_$name.model"
  expect_err_line "$name"
  for o in "" .csv .ckpt .png .maps; do
    [ ! -e "$tmp/bad_$name.model$o" ] || { echo "FAIL: train --maps $name wrote $o"; fails=$((fails + 1)); }
  done
done
train_refuses "--maps needs --map-set general" --map-set paper --maps "$tmp/walled.map"
train_refuses "--pairs must be free" --map-set general --pairs corners
train_refuses "--max-size must be an integer in \[16, 128\], got '129'" --map-set general --max-size 129
train_refuses "--refine-max needs --map-set general" --map-set paper --refine-max 2
train_refuses "--refine-max must be an integer in \[1, 4\], got '5'" --map-set general --refine-max 5
printf 'type octile\nheight 8\nwidth 10\nmap\n..........\n..@@@.....\n..........\n......@...\n..........\n..........\n...@......\n..........\n' \
  >"$tmp/user.map"
expect 0 "train --map-set general with one user file" -- "$bin" train --episodes 20 "${general[@]}" \
  --maps "$tmp/user.map" --output "$tmp/g.model"
grep -q "user file $tmp/user.map: 10 x 8 cells" "$tmp/err" || { echo "FAIL: the log does not name the user file"; cat "$tmp/err"; fails=$((fails + 1)); }
grep -q "training maps: general set, 6 generated maps" "$tmp/err" || { echo "FAIL: the log does not count the families"; fails=$((fails + 1)); }
head -1 "$tmp/g.model.csv" | grep -q ",eval_random,eval_rooms,eval_mazes,eval_corridors,eval_offices," ||
  { echo "FAIL: no per-family columns"; head -1 "$tmp/g.model.csv"; fails=$((fails + 1)); }
expect 0 "inspect the general model" -- "$bin" inspect "$tmp/g.model"
grep -q "^  projection: user file $tmp/user.map: a 2D map (no z band); unknown cells: obstacles; inflation 0 m$" "$tmp/out" &&
  grep -q "^  projection: generated maps: written as .bt, read back in z band \[0, 1) m" "$tmp/out" ||
  { echo "FAIL: the general model does not record each map source's projection"; cat "$tmp/out"; fails=$((fails + 1)); }
cp "$tmp/user.map" "$tmp/user2.map"
expect 0 "train --maps with two files in one option" -- "$bin" train --episodes 3 "${general[@]}" \
  --maps "$tmp/user.map" "$tmp/user2.map" --output "$tmp/g2.model"
grep -q "user file $tmp/user2.map" "$tmp/err" || { echo "FAIL: the second --maps token was not read"; fails=$((fails + 1)); }
ls "$tmp/g.model.maps/"*.bt >/dev/null 2>&1 || { echo "FAIL: the general pool was not written as .bt"; fails=$((fails + 1)); }
# A resumed general run names the option that differs, not the option whose metadata carries it.
expect 0 "a general run with a checkpoint" -- "$bin" train --episodes 10 "${general_run[@]}" --checkpoint-every 5 \
  --output "$tmp/gc.model"
expect 1 "resuming it with another --max-size" -- "$bin" train --episodes 20 "${general_run[@]/#24/32}" \
  --checkpoint-every 5 --output "$tmp/gc.model" --resume
expect_err_line "gc.model.ckpt: .*other options: --max-size 24 in the checkpoint, 32 now; resume with"

expect 0 "plan with the trained model" -- "$bin" plan --model "$tmp/m.model" --random 40 --seed 3 --fallback search \
  --compare --png "$tmp/plan.png"
[ -s "$tmp/plan.png" ] || { echo "FAIL: plan wrote no picture"; fails=$((fails + 1)); }
# The shipped default model: plan and benchmark use it when no model is given (DefaultModel.h's lookup order).
source_model=$(cd "$(dirname "$0")/../.." && pwd)/models/default.model
expect 0 "plan_without_model_uses_the_source_tree_default" -- "$bin" plan --random 40 --seed 3
grep -qx "model: $source_model" "$tmp/out" || { echo "FAIL: plan did not use $source_model"; cat "$tmp/out"; fails=$((fails + 1)); }
expect 0 "inspect_shipped_default_model" -- "$bin" inspect "$source_model"
grep -q "^  window_radius: " "$tmp/out" || { echo "FAIL: inspect shows no metadata"; cat "$tmp/out"; fails=$((fails + 1)); }
# Numbers in their shortest round-trip form, in inspect and in help.
grep -q "^  gamma: 0.97$" "$tmp/out" || { echo "FAIL: inspect's gamma is not 0.97"; grep gamma "$tmp/out"; fails=$((fails + 1)); }
grep -q "0000000000\|9999999999" "$tmp/out" && { echo "FAIL: inspect prints a long decimal"; fails=$((fails + 1)); }
"$bin" benchmark --help | grep -q -- "--density arg (=0.2) " || { echo "FAIL: --density default not 0.2"; fails=$((fails + 1)); }
mkdir -p "$tmp/moved/bin"
cp "$bin" "$tmp/moved/bin/ompl_dqn"  # outside its build tree: the source tree's copy no longer counts
expect 1 "default_model_missing_names_where_it_looked" -- "$tmp/moved/bin/ompl_dqn" plan --random 40
expect_err_line "no default model: looked in $tmp/moved/share/ompl_dqn/models/default.model, "
grep -q "OMPL_DQN_MODEL is unset); make one with scripts/make_default_model.sh" "$tmp/err" ||
  { echo "FAIL: the missing default does not say how to make one"; fails=$((fails + 1)); }
expect 1 "default_model_missing_environment_file_named" -- env OMPL_DQN_MODEL="$tmp/none.model" "$bin" plan --random 40
expect_err_line "looked in OMPL_DQN_MODEL=$tmp/none.model (no such file)"
# A shipped model by name: --model fast is models/fast.model wherever the program finds its models.
expect 0 "plan_with_the_shipped_fast_model_by_name" -- "$bin" plan --model fast --random 40 --seed 3
grep -qx "model: ${source_model%default.model}fast.model" "$tmp/out" ||
  { echo "FAIL: --model fast is not models/fast.model"; cat "$tmp/out"; fails=$((fails + 1)); }
expect 1 "shipped_model_by_name_missing_names_where_it_looked" -- "$tmp/moved/bin/ompl_dqn" plan --model fast \
  --random 40
expect_err_line "no shipped model 'fast': looked in $tmp/moved/share/ompl_dqn/models/fast.model, "
expect 0 "benchmark_with_the_shipped_fast_model_by_name" -- "$bin" benchmark --random 40 --maps 2 --planners \
  GridAStar --model quick=fast --time 0.5 --output "$tmp/bmfast"
grep -q "^| quick | 2 | 100.0 % " "$tmp/bmfast.md" ||
  { echo "FAIL: the fast model did not run as planner quick"; cat "$tmp/bmfast.md"; fails=$((fails + 1)); }
# In an experiment file: model:fast; replaced by --model, the shipped model is not looked for (the moved
# program has none).
printf '[planner]\ndqn_quick = model:fast,fallback:search\n' >"$tmp/fast.ini"
expect 0 "experiment_file_names_the_shipped_fast_model" -- "$bin" benchmark --config "$tmp/fast.ini" --random 40 \
  --maps 2 --time 0.5 --output "$tmp/bmfastini"
grep -q "^| dqn_quick | 2 | 100.0 % " "$tmp/bmfastini.md" ||
  { echo "FAIL: model:fast did not run"; cat "$tmp/bmfastini.md"; fails=$((fails + 1)); }
expect 0 "experiment_file_shipped_model_replaced_on_the_command_line" -- "$tmp/moved/bin/ompl_dqn" benchmark \
  --config "$tmp/fast.ini" --model dqn_quick="$tmp/m.model" --random 40 --maps 2 --time 0.5 --output "$tmp/bmfastini2"
expect 1 "experiment_file_shipped_model_missing" -- "$tmp/moved/bin/ompl_dqn" benchmark --config "$tmp/fast.ini" \
  --random 40 --maps 2 --time 0.5 --output "$tmp/bmfastini3"
expect_err_line "no shipped model 'fast': looked in "
mkdir -p "$tmp/moved/share/ompl_dqn/models"
cp "$source_model" "$tmp/moved/share/ompl_dqn/models/default.model"
expect 0 "default_model_installed_beside_the_program" -- "$tmp/moved/bin/ompl_dqn" plan --random 40 --seed 3
grep -qx "model: $tmp/moved/share/ompl_dqn/models/default.model" "$tmp/out" ||
  { echo "FAIL: the installed copy was not used"; cat "$tmp/out"; fails=$((fails + 1)); }
expect 0 "default_model_environment_beats_installed" -- env OMPL_DQN_MODEL="$tmp/m.model" \
  "$tmp/moved/bin/ompl_dqn" plan --random 40 --seed 3 --fallback search
grep -qx "model: $tmp/m.model" "$tmp/out" || { echo "FAIL: OMPL_DQN_MODEL was not used"; cat "$tmp/out"; fails=$((fails + 1)); }
expect 0 "benchmark_DQN_without_model_uses_the_default" -- env OMPL_DQN_MODEL="$tmp/m.model" "$bin" benchmark \
  --random 40 --maps 2 --planners DQN,DQN_plain,GridGreedy --time 0.2 --output "$tmp/bdef"
grep -q "DQN is the default model $tmp/m.model" "$tmp/err" || { echo "FAIL: benchmark names no default model"; cat "$tmp/err"; fails=$((fails + 1)); }
grep -q "| DQN | 2 |" "$tmp/bdef.md" && grep -q "| DQN_plain | 2 |" "$tmp/bdef.md" ||
  { echo "FAIL: no DQN/DQN_plain rows"; cat "$tmp/bdef.md"; fails=$((fails + 1)); }
expect 0 "benchmark_config_dqn_without_model_is_the_default" -- env OMPL_DQN_MODEL="$tmp/m.model" "$bin" benchmark \
  --config "$(dirname "$source_model")/../demos/experiments/default_model.ini" --family offices --size 16 --maps 2 \
  --time 0.2 --output "$tmp/bini"
for p in dqn dqn_plain dqn_fallback gridwindow; do
  grep -q "| $p | 2 |" "$tmp/bini.md" || { echo "FAIL: no $p row"; cat "$tmp/bini.md"; fails=$((fails + 1)); }
done
grep -q " fallback runs | mean expansions | mean scored expansions | gridastar expansions |" "$tmp/bini.md" &&
  grep -q "| offices | 2 | dqn_fallback | 100.0 % |" "$tmp/bini.md" ||
  { echo "FAIL: the fallback did not solve every offices query"; cat "$tmp/bini.md"; fails=$((fails + 1)); }
expect 1 "benchmark_DQN_with_a_missing_default" -- env OMPL_DQN_MODEL="$tmp/none.model" "$bin" benchmark \
  --random 40 --maps 2 --planners DQN --time 0.2 --output "$tmp/bdef"
expect_err_line "no default model"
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
expect 0 "inspect the model Ctrl-C wrote" -- "$bin" inspect "$tmp/int.model"
grep -q "^  interrupted: at episode [0-9]* of 100000; train --resume continues$" "$tmp/out" ||
  { echo "FAIL: Ctrl-C wrote no model marked interrupted"; cat "$tmp/out"; fails=$((fails + 1)); }
grep -q "^  projection: paper worlds: written as .bt, read back in z band \[0, 1) m; unknown cells: obstacles; inflation 0 m$" \
  "$tmp/out" || { echo "FAIL: the model does not record its maps' projection"; cat "$tmp/out"; fails=$((fails + 1)); }
done_rows=$(($(wc -l <"$tmp/int.model.csv") - 1))
expect 0 "resuming the interrupted run" -- "$bin" train --episodes $((done_rows + 5)) "${tiny[@]}" \
  --output "$tmp/int.model" --resume

# A stop request while 100000 pool maps are made ends the run there (exit 130), not after them.
"$bin" train --map-set paper --pool 100000 --output "$tmp/pool.model" >/dev/null 2>"$tmp/pool.err" &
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
grep -q "), head plain$" "$tmp/out" || { echo "FAIL: inspect shows no plain head"; cat "$tmp/out"; fails=$((fails + 1)); }
# --dueling: recorded in the model, shown by inspect, planned with; a bad value is one line, exit 2.
expect 0 "a tiny dueling run" -- "$bin" train --episodes 10 "${tiny[@]}" --dueling on --output "$tmp/d.model"
expect 0 "inspect a dueling model" -- "$bin" inspect "$tmp/d.model"
grep -q " 9 ([0-9]* weights), head dueling (a value and 8 advantages)$" "$tmp/out" ||
  { echo "FAIL: inspect shows no dueling head"; cat "$tmp/out"; fails=$((fails + 1)); }
grep -qx "  dueling: 1" "$tmp/out" || { echo "FAIL: the model does not record --dueling"; fails=$((fails + 1)); }
expect 0 "plan with a dueling model" -- "$bin" plan --model "$tmp/d.model" --random 40 --seed 3
expect 2 "train with a bad --dueling" -- "$bin" train "${tiny[@]}" --dueling maybe --output "$tmp/bad.model"
expect_err_line "--dueling must be on or off"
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
# Without --zmin/--zmax the floor is found and the band printed; a blocked endpoint is one line naming it.
expect 0 "convert the real scan with the detected floor" -- "$bin" convert "$geb" "$tmp/gebf.png"
grep -q "floor found at z = 0 m; z band \[0, 1) m" "$tmp/err" || { echo "FAIL: no detected band"; cat "$tmp/err"; fails=$((fails + 1)); }
# info: the map's size, its band, and free cells of its largest region that plan takes as they are printed.
expect 0 "info on the real scan" -- "$bin" info "$geb"
grep -q "^size: 487 x 187 cells$" "$tmp/out" || { echo "FAIL: info size"; cat "$tmp/out"; fails=$((fails + 1)); }
grep -q "^z band: \[0, 1) m (from the floor found at z = 0 m" "$tmp/out" || { echo "FAIL: info band"; fails=$((fails + 1)); }
first=$(grep -m1 -o '^  ([0-9]*, [0-9]*)' "$tmp/out" | tr -d ' ()')
last=$(grep -o '^  ([0-9]*, [0-9]*)' "$tmp/out" | tail -1 | tr -d ' ()')
expect 0 "plan between two cells info listed" -- "$bin" plan --map "$geb" --planner GridAStar --start "$first" --goal "$last"
expect 1 "info on a missing file" -- "$bin" info "$tmp/missing.map"
expect_err_line "missing.map"
for cmd in "plan --planner GridAStar" "benchmark --planners GridAStar --output $tmp/blocked"; do
  # shellcheck disable=SC2086
  expect 1 "$cmd with an unknown start cell" -- "$bin" $cmd --map "$geb" --start 0,0 --goal 100,100
  grep -q "the start cell (0, 0), at (-7.96, -7.48) m, is unknown" "$tmp/err" ||
    { echo "FAIL: $cmd: the blocked start is not named"; cat "$tmp/err"; fails=$((fails + 1)); }
done
# Shards and their merged database: shard_merge_test.sh.
# The "Made by" line reruns from the working directory: absolute paths under it relative, spaces quoted.
mkdir -p "$tmp/madeby/sub"
(cd "$tmp/madeby" && "$(realpath "$bin")" benchmark --random 40 --maps 2 --planners GridAStar --time 0.2 \
  --title "two worlds, it's" --output "$tmp/madeby/sub/m" >/dev/null 2>&1) ||
  { echo "FAIL: benchmark_made_by: exit $?"; fails=$((fails + 1)); }
grep -qxF "Made by: \`ompl_dqn benchmark --random 40 --maps 2 --planners GridAStar --time 0.2 --title 'two worlds, it'\\''s' --output sub/m\`" \
  "$tmp/madeby/sub/m.md" || { echo "FAIL: benchmark_made_by_is_relative_and_quoted"; grep "Made by" "$tmp/madeby/sub/m.md"; fails=$((fails + 1)); }
grep -q 'experiment `two_worlds_it_s`' "$tmp/madeby/sub/m.md" ||
  { echo "FAIL: the title names no experiment"; fails=$((fails + 1)); }
# --first-solution, on the command line or as [benchmark] first_solution, is recorded in the log.
printf '[problem]\nrandom = 40\nmaps = 2\n[benchmark]\ntime_limit = 5\nfirst_solution = 1\n[planner]\nrrtstar =\n' >"$tmp/first.ini"
expect 0 "benchmark_config_first_solution" -- "$bin" benchmark --config "$tmp/first.ini" --output "$tmp/first"
grep -qx "first_solution BOOLEAN = 1" "$tmp/first.log" || { echo "FAIL: first_solution not in the log"; fails=$((fails + 1)); }
grep -q "optimizing planners stop at their first solution" "$tmp/err" ||
  { echo "FAIL: benchmark does not say it stops at the first solution"; cat "$tmp/err"; fails=$((fails + 1)); }
# --query K: the query PREFIX_paths.png draws, numbered over the map set before --shard (issue 13, item 6).
expect 0 "benchmark_query_draws_that_query" -- "$bin" benchmark --random 40 --maps 3 --planners GridAStar --time 0.2 \
  --query 2 --output "$tmp/q2"
expect 0 "benchmark_query_default_draws_the_first" -- "$bin" benchmark --random 40 --maps 3 --planners GridAStar \
  --time 0.2 --output "$tmp/q0"
grep -qF "![paths on world 2](q2_paths.png)" "$tmp/q2.md" || { echo "FAIL: --query 2 drew another query"; fails=$((fails + 1)); }
grep -qF "![paths on world 0](q0_paths.png)" "$tmp/q0.md" || { echo "FAIL: no --query drew another than the first"; fails=$((fails + 1)); }
cmp -s "$tmp/q0_paths.png" "$tmp/q2_paths.png" && { echo "FAIL: --query 2 drew query 0"; fails=$((fails + 1)); }
expect 1 "benchmark_query_past_the_last_query" -- "$bin" benchmark --random 40 --maps 3 --planners GridAStar \
  --query 3 --output "$tmp/q"
expect_err_line "ompl_dqn benchmark: --query 3: the map set has 3 queries, numbered 0 to 2"
expect 1 "benchmark_query_outside_the_shard" -- "$bin" benchmark --random 40 --maps 4 --planners GridAStar \
  --shard 1/2 --query 2 --output "$tmp/q"
expect_err_line "ompl_dqn benchmark: --query 2: not in --shard 1/2, which holds the queries k with k % 2 = 1"
expect 0 "benchmark_query_inside_the_shard" -- "$bin" benchmark --random 40 --maps 4 --planners GridAStar \
  --time 0.2 --shard 1/2 --query 3 --output "$tmp/q"
grep -qF "![paths on world 3](q_paths.png)" "$tmp/q.md" || { echo "FAIL: --shard 1/2 --query 3 drew another query"; fails=$((fails + 1)); }
printf '[problem]\nrandom = 40\nmaps = 3\n[benchmark]\ntime_limit = 0.2\nquery = 2\n[planner]\ngridastar =\n' >"$tmp/query.ini"
expect 0 "benchmark_config_query" -- "$bin" benchmark --config "$tmp/query.ini" --output "$tmp/qi"
grep -qF "![paths on world 2](qi_paths.png)" "$tmp/qi.md" || { echo "FAIL: [benchmark] query = 2 drew another query"; fails=$((fails + 1)); }
expect 2 "benchmark_query_negative" -- "$bin" benchmark --random 40 --maps 3 --query -1 --output "$tmp/q"
expect_err_line "--query must be in \[0, 100000000\], got -1"

# --- benchmark, plan and convert: hostile outputs and option values (issue 10) ---
# A quote in --output or in an experiment file's output is a character of the name, never shell syntax; no
# stray benchmark.db lands in the working directory.
mkdir -p "$tmp/cwd" "$tmp/O'Brien"
abs_bin=$(realpath "$bin")
hostile="$tmp/O'Brien/r'; touch PWNED; echo '"
(cd "$tmp/cwd" && "$abs_bin" benchmark --random 40 --maps 2 --planners GridAStar --time 0.2 --output "$hostile" \
  >/dev/null 2>&1) || { echo "FAIL: benchmark_output_with_quotes_runs_no_shell: exit $?"; fails=$((fails + 1)); }
[ ! -e "$tmp/cwd/PWNED" ] || { echo "FAIL: a quote in --output ran a shell command"; fails=$((fails + 1)); }
[ ! -e "$tmp/cwd/benchmark.db" ] || { echo "FAIL: benchmark left benchmark.db in the cwd"; fails=$((fails + 1)); }
[ -s "$hostile.db" ] || { echo "FAIL: no database for an output with quotes"; fails=$((fails + 1)); }
printf '[problem]\nrandom = 40\nmaps = 2\n[benchmark]\ntime_limit = 0.2\noutput = r'"'"'; touch PWNED; echo '"'"'\n[planner]\ngridastar =\n' \
  >"$tmp/cwd/inject.ini"
(cd "$tmp/cwd" && "$abs_bin" benchmark --config inject.ini >/dev/null 2>&1) ||
  { echo "FAIL: benchmark_config_output_with_quotes_runs_no_shell: exit $?"; fails=$((fails + 1)); }
[ ! -e "$tmp/cwd/PWNED" ] || { echo "FAIL: a quote in an experiment's output ran a shell command"; fails=$((fails + 1)); }
[ -s "$tmp/cwd/r'; touch PWNED; echo '.db" ] || { echo "FAIL: no database for the experiment"; fails=$((fails + 1)); }
[ ! -e "$tmp/cwd/benchmark.db" ] || { echo "FAIL: benchmark left benchmark.db in the cwd"; fails=$((fails + 1)); }
expect 1 "benchmark_without_ompl_benchmark_statistics" -- env PATH=/nonexistent "$bin" benchmark --random 40 \
  --maps 2 --planners GridAStar --time 0.2 --output "$tmp/nostat"
tail -n 1 "$tmp/err" | grep -q "nostat.db: ompl_benchmark_statistics is not installed" ||
  { echo "FAIL: a missing ompl_benchmark_statistics is not named"; cat "$tmp/err"; fails=$((fails + 1)); }
! grep -q " at line [0-9]* in " "$tmp/err" ||
  { echo "FAIL: ompl_messages_carry_no_build_path"; cat "$tmp/err"; fails=$((fails + 1)); }

# Every numeric option of benchmark has a range, checked before work starts (exit 2 naming option and range).
for bad in "--runs -1" "--maps -1" "--size 100000" "--time 0" "--time -1" "--time nan" "--memory inf" \
  "--seed -1" "--pairs 0" "--maps 100000 --size 2000"; do
  expect 2 "benchmark_option_ranges: $bad" -- "$bin" benchmark --random 40 $bad --planners GridAStar --output "$tmp/rng"
  expect_err_line "${bad%% *}"
done
grep -q "must be in \[1, 100000\], got -1" <("$bin" benchmark --random 40 --runs -1 --output "$tmp/rng" 2>&1) ||
  { echo "FAIL: --runs -1 does not state the range"; fails=$((fails + 1)); }
"$bin" benchmark --help | tr -s " \n" " " | grep -q "runs of each planner on each query \[1, 100000\]" ||
  { echo "FAIL: benchmark --help states no range"; fails=$((fails + 1)); }
# Outputs are checked before the work starts.
expect 2 "benchmark_output_without_a_file_name: ''" -- "$bin" benchmark --random 40 --output ""
expect_err_line "--output"
expect 2 "benchmark_output_without_a_file_name: dir/" -- "$bin" benchmark --random 40 --output "$tmp/outdir/"
expect_err_line "--output"
ls -A "$tmp/outdir" 2>/dev/null | grep -q . && { echo "FAIL: benchmark --output dir/ wrote files"; fails=$((fails + 1)); }
mkdir -p "$tmp/taken.log"
expect 1 "benchmark_output_that_is_a_directory" -- "$bin" benchmark --random 40 --maps 2 --output "$tmp/taken"
expect_err_line "taken.log: --output: exists and is not a regular file"
# A model may not take a planner's name (two identical rows before).
expect 2 "benchmark_model_named_like_a_planner" -- "$bin" benchmark --random 40 --maps 2 --planners GridAStar \
  --model gridastar="$tmp/m.model" --output "$tmp/coll"
expect_err_line "collides with the planner 'GridAStar'"
# Experiment files are read with Boost.Program_options' config parser; the command line overrides them.
printf '[problem]\nrandom = 40\nmaps = 2\nsize = 7\n[benchmark]\nrun_count = -3\noutput = neg\n[planner]\ngridastar =\n' \
  >"$tmp/neg.ini"
expect 2 "benchmark_config_values_are_range_checked" -- "$bin" benchmark --config "$tmp/neg.ini"
expect_err_line "--runs must be in"
expect 0 "benchmark_command_line_overrides_config" -- "$bin" benchmark --config "$tmp/neg.ini" --runs 2 --size 9 \
  --time 0.2
grep -q "| gridastar | 4 |" "$tmp/neg.md" && grep -q "9x9" "$tmp/neg.md" ||
  { echo "FAIL: command-line --runs/--size did not override the file"; cat "$tmp/neg.md"; fails=$((fails + 1)); }
printf '[problem]\nrandom = 40\ncolour = red\n[planner]\ngridastar =\n' >"$tmp/key.ini"
expect 1 "benchmark_config_with_an_unknown_key" -- "$bin" benchmark --config "$tmp/key.ini" --output "$tmp/key"
expect_err_line "key.ini: \[problem\] has no key 'colour'"

# SIGTERM stops a long benchmark between two runs: exit 130, no outputs.
"$bin" benchmark --random 40 --maps 500 --planners RRTConnect,GridAStar --runs 20 --time 0.5 --output "$tmp/long" \
  >/dev/null 2>"$tmp/long.err" &
pid=$!
for _ in $(seq 300); do grep -q "^benchmark: " "$tmp/long.err" && break; sleep 0.1; done
kill -TERM "$pid"
wait "$pid"
rc=$?
[ "$rc" = 130 ] || { echo "FAIL: benchmark_stops_on_sigterm: exit $rc"; cat "$tmp/long.err"; fails=$((fails + 1)); }
ls "$tmp"/long.* 2>/dev/null | grep -v long.err && { echo "FAIL: a stopped benchmark left outputs"; fails=$((fails + 1)); }

# plan and convert: ranged options, a --png that is not .png, the length ratio of approximate and zero-length
# solutions.
for bad in "--time 0" "--time -1" "--time nan" "--size 100000" "--seed -1"; do
  expect 2 "plan_option_ranges: $bad" -- "$bin" plan --planner GridAStar --random 40 $bad
  expect_err_line "${bad%% *} must be in"
done
expect 2 "plan_option_ranges: --random -1" -- "$bin" plan --planner GridAStar --random -1
expect_err_line "--random must be in"
expect 2 "plan_option_ranges: --random 399 on 20 x 20" -- "$bin" plan --planner GridAStar --random 399
expect_err_line "--random must be in \[0, SIZE x SIZE - 2\] = \[0, 398\]"
expect 2 "plan_png_must_end_in_png" -- "$bin" plan --planner GridAStar --random 40 --png "$tmp/p.txt"
expect_err_line "must end in .png"
[ ! -e "$tmp/p.txt" ] || { echo "FAIL: plan wrote a PNG into p.txt"; fails=$((fails + 1)); }
expect 1 "plan_png_in_a_missing_directory" -- "$bin" plan --planner GridAStar --random 40 --png "$tmp/none/p.png"
expect_err_line "none/p.png: --png: cannot create it"
expect 0 "plan_start_equals_goal_has_ratio_1" -- "$bin" plan --planner GridAStar --random 40 --start 3,3 --goal 3,3
grep -q "optimal 0.00 m (0.00 cells; ratio 1.000)" "$tmp/out" || { echo "FAIL: start = goal ratio"; cat "$tmp/out"; fails=$((fails + 1)); }
expect 3 "plan_approximate_solution_has_no_ratio" -- "$bin" plan --planner GridGreedy --random 200 --seed 2
grep -q "Approximate solution" "$tmp/out" && grep -q "; ratio n/a, approximate)" "$tmp/out" ||
  { echo "FAIL: approximate ratio"; cat "$tmp/out"; fails=$((fails + 1)); }
# A rollout that falls short where a path exists points at the complete mode; a query the grid proves
# unreachable says so.
grep -Eq "a path exists \([0-9]+\.[0-9]{2} m at best\) that the rollout did not reach; --fallback search" "$tmp/err" ||
  { echo "FAIL: plan_approximate_names_the_complete_mode"; cat "$tmp/err"; fails=$((fails + 1)); }
printf 'type octile\nheight 3\nwidth 5\nmap\n..@..\n..@..\n..@..\n' >"$tmp/split.map"
expect 3 "plan_unreachable_goal_is_named" -- "$bin" plan --planner GridAStar --map "$tmp/split.map" \
  --start 0,0 --goal 4,0
grep -q "note: no path joins start and goal on this grid" "$tmp/err" ||
  { echo "FAIL: plan_unreachable_goal_is_named"; cat "$tmp/err"; fails=$((fails + 1)); }
expect 2 "convert_cell_pixels_range" -- "$bin" convert "$tmp/bad.map" "$tmp/c.png" --cell-pixels -1
expect_err_line "--cell-pixels must be in \[0, 64\]"

# --- h3 (issue 10, items 5-7): hostile map files get one line naming the file and the true reason, exit 1;
# --max-cells is range-checked and raises or lowers the readers' one grid-size limit.
printf 'discretization(cells): 65536 65536\nstart(cells): 0 0\nend(cells): 1 1\nenvironment:\n0 0\n' >"$tmp/huge.txt"
expect 1 "convert a 91-byte grid text claiming 65536 x 65536 cells" -- "$bin" convert "$tmp/huge.txt" "$tmp/o.png"
expect_err_line "huge.txt: the grid would be 65536 x 65536"
printf 'type octile\nheight 3\nwidth 3\nmap\n...\n...\n...\n' >"$tmp/small.map"
expect 1 "plan on a map above --max-cells" -- "$bin" plan --map "$tmp/small.map" --planner GridAStar \
  --start 0,0 --goal 2,2 --max-cells 8
expect_err_line "small.map: the grid would be 3 x 3 = 9 cells"
expect 2 "convert with --max-cells 0" -- "$bin" convert "$tmp/small.map" "$tmp/o.png" --max-cells 0
expect 2 "convert with --inflate 1e30" -- "$bin" convert "$tmp/small.map" "$tmp/o.png" --inflate 1e30
printf 'P2 2 2 255 254 254 254 254\n' >"$tmp/m.pgm"
printf 'image: m.pgm\nresolution: 1e308\norigin: [0, 0, 0]\n' >"$tmp/far.yaml"
expect 1 "convert a ROS map of resolution 1e308" -- "$bin" convert "$tmp/far.yaml" "$tmp/o.png"
expect_err_line "far.yaml: resolution 1e+308 m is outside"
printf 'type octile\nheight 1\nwidth 1\nmap\n\033]0;x\007\n' >"$tmp/esc.map"
expect 1 "convert a map whose row holds terminal escapes" -- "$bin" convert "$tmp/esc.map" "$tmp/o.png"
if grep -q $'\033' "$tmp/err"; then echo "FAIL: an error echoed a raw escape byte"; fails=$((fails + 1)); fi
ln -s loop2.map "$tmp/loop1.map" && ln -s loop1.map "$tmp/loop2.map"
expect 1 "convert a symlink loop" -- "$bin" convert "$tmp/loop1.map" "$tmp/o.png"
expect_err_line "loop1.map: cannot open for reading (a loop of symbolic links)"
# --- end h3

# --- issue 13 item 1: cells in the file's own numbering, metres in the map's frame.
# A MovingAI map whose rows matter: (0, 0) -> (2, 3) counted from the top is 9 cells (the .scen says so); the
# same numbers read from the bottom would be a 5-cell query.
printf 'type octile\nheight 4\nwidth 5\nmap\n.....\n.@@@.\n.@...\n.@.@.\n' >"$tmp/rows.map"
printf 'version 1\n0\trows.map\t5\t4\t0\t0\t2\t3\t9\n' >"$tmp/rows.scen"
read -r sx sy gx gy want < <(awk -F'\t' 'NR == 2 { print $5, $6, $7, $8, $9 }' "$tmp/rows.scen")
expect 0 "plan a .scen line's cells as typed" -- "$bin" plan --map "$tmp/rows.map" --planner GridAStar \
  --start "$sx,$sy" --goal "$gx,$gy"
grep -q "^length $want.00 m ($want.00 cells), optimal $want.00 m ($want.00 cells; ratio 1.000)" "$tmp/out" ||
  { echo "FAIL: the .scen's cells did not give its optimal length $want"; cat "$tmp/out"; fails=$((fails + 1)); }
grep -q "^start (0, 0) \[cells\] = (0.5, 3.5) m, goal (2, 3) \[cells\] = (2.5, 0.5) m (x = column, y = row from the top" \
  "$tmp/out" || { echo "FAIL: plan does not echo the query in both units"; cat "$tmp/out"; fails=$((fails + 1)); }
expect 0 "benchmark the .scen" -- "$bin" benchmark --map "$tmp/rows.map" --scen "$tmp/rows.scen" \
  --planners GridAStar --output "$tmp/scen"
[ "$(sed -n 2p "$tmp/scen_queries.csv")" = "0,scen 0,,0,0,2,3,0.5,3.5,2.5,0.5,9,9" ] ||
  { echo "FAIL: the queries file does not give the .scen's cells"; cat "$tmp/scen_queries.csv"; fails=$((fails + 1)); }
expect 1 "plan a blocked cell named as typed" -- "$bin" plan --map "$tmp/rows.map" --planner GridAStar \
  --start 1,1 --goal 0,0
expect_err_line "rows.map: the start cell (1, 1), at (1.5, 2.5) m, is occupied"
# geb079 in metres: the centres info lists give the same path as their cells.
expect 0 "info lists cells and metres" -- "$bin" info "$geb" --cells 2
cells=($(grep -o '^  ([0-9]*, [0-9]*) \[cells\]' "$tmp/out" | tr -d ' ()[cels]'))
metres=($(grep -o '= ([-0-9.e]*, [-0-9.e]*) m$' "$tmp/out" | tr -d ' =()m'))
expect 0 "plan on geb079 in cells" -- "$bin" plan --map "$geb" --planner GridAStar --start "${cells[0]}" --goal "${cells[1]}"
grep '^length\|^start' "$tmp/out" >"$tmp/by_cells"
expect 0 "plan on geb079 in metres" -- "$bin" plan --map "$geb" --planner GridAStar --start-m "${metres[0]}" --goal-m "${metres[1]}"
grep '^length\|^start' "$tmp/out" >"$tmp/by_metres"
if [ ! -s "$tmp/by_cells" ] || ! cmp -s "$tmp/by_cells" "$tmp/by_metres"; then
  echo "FAIL: the same query in cells and in metres planned differently"; cat "$tmp/by_cells" "$tmp/by_metres"
  fails=$((fails + 1))
fi
expect 2 "cells and metres mixed" -- "$bin" plan --map "$geb" --start 1,1 --goal-m 0,0
expect 2 "a metric start without its goal" -- "$bin" plan --map "$geb" --start-m 1,1
expect 2 "a metric start that is not X,Y" -- "$bin" benchmark --map "$geb" --start-m 1 --goal-m 1,1 --output "$tmp/m"
expect 1 "a metric start outside the map" -- "$bin" plan --map "$geb" --start-m 100,0 --goal-m 0,0
grep -q -- "--start-m: (100, 0) m is outside the map, which spans x \[-8, 30.96) m" "$tmp/err" ||
  { echo "FAIL: the metric start outside the map is not named"; cat "$tmp/err"; fails=$((fails + 1)); }
expect 2 "a query on random worlds" -- "$bin" benchmark --random 40 --maps 2 --start 0,0 --goal 1,1 --output "$tmp/m"
# The pairs benchmark draws are written beside the summary; each reruns with plan at the length it states.
expect 0 "benchmark random pairs on geb079" -- "$bin" benchmark --map "$geb" --pairs 3 --seed 5 --planners GridAStar \
  --output "$tmp/pairs"
[ "$(wc -l <"$tmp/pairs_queries.csv")" = 4 ] || { echo "FAIL: pairs_queries.csv"; cat "$tmp/pairs_queries.csv"; fails=$((fails + 1)); }
IFS=, read -r _ _ _ _ _ _ _ psx psy pgx pgy pm _ < <(sed -n 2p "$tmp/pairs_queries.csv")
expect 0 "plan a written pair in metres" -- "$bin" plan --map "$geb" --planner GridAStar --start-m "$psx,$psy" --goal-m "$pgx,$pgy"
grep -q "optimal $(printf '%.2f' "$pm") m" "$tmp/out" ||
  { echo "FAIL: the written pair's optimum $pm is not plan's"; cat "$tmp/out"; fails=$((fails + 1)); }
expect 0 "benchmark --planners dqn,dqn_plain (any case)" -- "$bin" benchmark --random 40 --maps 2 --planners dqn,Dqn_Plain \
  --output "$tmp/dqncase"
grep -q "^| DQN | " "$tmp/dqncase.md" && grep -q "^| DQN_plain | " "$tmp/dqncase.md" ||
  { echo "FAIL: lower-case dqn is not the default model"; cat "$tmp/dqncase.md"; fails=$((fails + 1)); }
# --- end issue 13 item 1

# --- review fixes
# Metres name cells exactly far from the origin: the centres info lists are points plan takes in metres.
printf 'P5\n10 10\n255\n' >"$tmp/far.pgm"
head -c 100 /dev/zero | tr '\0' '\376' >>"$tmp/far.pgm"
printf 'image: far.pgm\nresolution: 0.01\norigin: [1000.0, 2000.0, 0.0]\n' >"$tmp/o1k.yaml"
printf 'image: far.pgm\nresolution: 0.05\norigin: [523456.78, 4501234.56, 0.0]\n' >"$tmp/utm.yaml"
for far in o1k utm; do
  expect 0 "metres_exact_info_$far" -- "$bin" info "$tmp/$far.yaml" --cells 3
  cp "$tmp/out" "$tmp/$far.info"
  metres=($(grep -o '= ([-0-9.e+]*, [-0-9.e+]*) m$' "$tmp/out" | tr -d ' =()m'))
  expect 0 "metres_exact_plan_between_listed_centres_$far" -- "$bin" plan --map "$tmp/$far.yaml" --planner GridAStar \
    --start-m "${metres[0]}" --goal-m "${metres[2]}"
done
grep -q '^extent: x \[1000, 1000.1) m, y \[2000, 2000.1) m$' "$tmp/o1k.info" &&
  grep -q '^  (9, 9) \[cells\] = (1000.095, 2000.095) m$' "$tmp/o1k.info" ||
  { echo "FAIL: o1k metres"; cat "$tmp/o1k.info"; fails=$((fails + 1)); }
grep -q '^origin (lower-left corner of cell (0, 0)): (523456.78, 4501234.56) m$' "$tmp/utm.info" &&
  grep -q '^extent: x \[523456.78, 523457.28) m, y \[4501234.56, 4501235.06) m$' "$tmp/utm.info" ||
  { echo "FAIL: UTM metres"; cat "$tmp/utm.info"; fails=$((fails + 1)); }
expect 1 "metres_exact_outside_extent" -- "$bin" plan --map "$tmp/utm.yaml" --start-m 523457.28,4501234.6 \
  --goal-m 523456.8,4501234.6
expect_err_line "--start-m: (523457.28, 4501234.6) m is outside the map, which spans x \[523456.78, 523457.28) m, y \[4501234.56, 4501235.06) m"
# A search the time limit ends says so and how to let it finish.
awk 'BEGIN { W = 1000; H = 1000; print "type octile"; print "height " H; print "width " W; print "map"
  for (y = 0; y < H; ++y) { s = ""
    for (x = 0; x < W; ++x) s = s (((x == 600 && y >= 100 && y <= 900) || ((y == 100 || y == 900) && x >= 100 && x <= 600)) ? "@" : ".")
    print s } }' >"$tmp/cup.map"
expect 3 "plan_fallback_search_stopped_by_time_says_so" -- "$bin" plan --map "$tmp/cup.map" --planner GridGreedy \
  --fallback search --time 0.001 --start 100,500 --goal 900,500
expect_err_line "the time limit (--time 0.001 s) ended the search before it reached the goal; .* raise --time"
# .scen lines are named by their line in the file, with or without the version header and blank lines.
printf '0\trows.map\t5\t4\t0\t0\t2\t3\t9\n\n\n0\trows.map\t5\t4\t1\t1\t0\t0\t3\n' >"$tmp/noheader.scen"
expect 1 "scen_blocked_start_named_by_its_file_line" -- "$bin" benchmark --map "$tmp/rows.map" \
  --scen "$tmp/noheader.scen" --planners GridAStar --output "$tmp/nh"
expect_err_line "noheader.scen line 4: the start cell (1, 1)"
printf '0\trows.map\t6\t4\t0\t0\t2\t3\t9\n' >"$tmp/size.scen"
expect 1 "scen_size_mismatch_named_by_its_file_line" -- "$bin" benchmark --map "$tmp/rows.map" \
  --scen "$tmp/size.scen" --planners GridAStar --output "$tmp/nh"
expect_err_line "size.scen:1: scenario map size differs"
# A .scen whose optimal lengths disagree with the map's is warned about on one line, and the benchmark runs.
expect 0 "benchmark the matching .scen quietly" -- "$bin" benchmark --map "$tmp/rows.map" --scen "$tmp/rows.scen" \
  --planners GridAStar --output "$tmp/scen"
! grep -q "warning" "$tmp/err" || { echo "FAIL: a warning for a matching .scen"; cat "$tmp/err"; fails=$((fails + 1)); }
printf 'version 1\n0\trows.map\t5\t4\t0\t0\t2\t3\t9\n\n0\trows.map\t5\t4\t0\t0\t2\t0\t2.5\n0\trows.map\t5\t4\t0\t0\t4\t0\t5\n' \
  >"$tmp/wrong.scen"
expect 0 "scen_lengths_disagreeing_with_the_map_warn" -- "$bin" benchmark --map "$tmp/rows.map" \
  --scen "$tmp/wrong.scen" --planners GridAStar --output "$tmp/wrong"
[ "$(grep -c 'warning' "$tmp/err")" = 1 ] &&
  grep -q "warning: 2 of 3 scenarios of .*wrong.scen state an optimal length more than 0.1 % from .*rows.map's (first: line 4 states 2.5 cells, the map gives 2 cells)" "$tmp/err" ||
  { echo "FAIL: no one-line warning for the .scen's lengths"; cat "$tmp/err"; fails=$((fails + 1)); }
# A scenario between unconnected cells disagrees whatever it states (the map gives no path).
printf 'type octile\nheight 3\nwidth 5\nmap\n..@..\n..@..\n..@..\n' >"$tmp/split.map"
printf 'version 1\n0\tsplit.map\t5\t3\t0\t0\t4\t0\t4\n' >"$tmp/split.scen"
expect 0 "scen_between_unconnected_cells_warns" -- "$bin" benchmark --map "$tmp/split.map" \
  --scen "$tmp/split.scen" --planners GridAStar --output "$tmp/split"
grep -q "warning: 1 of 1 scenarios of .*split.scen .*(first: line 2 states 4 cells, the map gives no path)" "$tmp/err" ||
  { echo "FAIL: no warning for a scenario the map cannot connect"; cat "$tmp/err"; fails=$((fails + 1)); }
# --- end review fixes

if [ "$fails" -ne 0 ]; then echo "$fails CLI checks failed"; exit 1; fi
echo "all CLI checks passed"
