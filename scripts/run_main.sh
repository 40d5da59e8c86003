#!/usr/bin/env bash
# The main job, end to end: install Debian's packages, build, project OctoMap's real scan geb079.bt to a 2D
# grid, benchmark the classical planners on it and on the paper's random worlds, then benchmark the shipped
# default model (models/default.model; no training needed) against the controls GridGreedy, GridWindow,
# GridAStar and RRTConnect on geb079, the paper worlds and every generated map family at 32 x 32.
# Prints the tables and writes logs, databases, summaries and figures under out/ (OUT=DIR to change), nothing
# else: no tracked file changes (scripts/refresh_results.sh runs this job and copies its summaries and figures
# into results/). Its last lines list what it wrote. Every command runs from the repository's root with paths
# relative to it, so the summaries' "Made by" lines rerun from there. The classical planners run with
# --first-solution: RRT*, PRM and the other optimizing planners stop at their first solution instead of
# spending the whole time limit on every query. The sizes of the default model's benchmark can be lowered for a
# quick look: GEB_PAIRS (100), PAPER_MAPS (1000 of each kind), FAMILY_MAPS (1000 of each family). About 15
# minutes on 2 cores with the defaults.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${OUT:-$root/out}
geb_pairs=${GEB_PAIRS:-100}
paper_maps=${PAPER_MAPS:-1000}
family_maps=${FAMILY_MAPS:-1000}
families=(random rooms mazes corridors offices)
jobs=$(nproc)
started=$(date +%s.%N)  # what this job wrote is what is newer under $out at the end

# A path as the summaries show it: relative to the repository's root when it lies under it.
shown() { case "$1" in "$root"/*) printf '%s\n' "${1#"$root"/}" ;; *) printf '%s\n' "$1" ;; esac; }
# The command that made the summaries, with the sizes given in the environment.
made_by="bash scripts/run_main.sh"
for v in FAMILY_MAPS PAPER_MAPS GEB_PAIRS; do [ -z "${!v:-}" ] || made_by="$v=${!v} $made_by"; done
[ -z "${OMPL_DQN_MODEL:-}" ] || made_by="OMPL_DQN_MODEL=$(shown "$(realpath -m "$OMPL_DQN_MODEL")") $made_by"

bash "$root/scripts/install_deps.sh"
bash "$root/scripts/build.sh"
bin=$root/build/demos/ompl_dqn
model=${OMPL_DQN_MODEL:-$root/models/default.model}
export OMPL_DQN_MODEL=$model  # the model every dqn planner of default_model.ini uses

geb=$(dpkg -L liboctomap-dev 2>/dev/null | grep '/geb079\.bt$' || true)
if [ -z "$geb" ] || [ ! -f "$geb" ]; then
  echo "run_main: OctoMap's example scan geb079.bt is missing: it comes with Debian's liboctomap-dev" \
       "(apt-get install liboctomap-dev); images that drop /usr/share/doc lose it" >&2
  exit 1
fi
if [ ! -f "$model" ]; then
  echo "run_main: the default model $model is missing: make it with scripts/make_default_model.sh" >&2
  exit 1
fi
mkdir -p "$out"
out=$(cd "$out" && pwd)
o=$(shown "$out")  # the output directory as the commands are given it
cd "$root"
band=(--zmin 0.08 --zmax 1.04)  # the robot's body: from 8 cm above the floor (z = 0) to 1.04 m (issue 11, T3)

echo "== 1. Project $geb (z band [0.08, 1.04) m) to a 2D grid"
"$bin" convert "$geb" "$o/geb079.yaml" "${band[@]}"
"$bin" convert "$geb" "$o/geb079.png" "${band[@]}"

echo "== 2. The classical planners on geb079: 20 random connected start/goal pairs"
"$bin" benchmark --map "$geb" "${band[@]}" --pairs 20 --seed 1 --time 1.0 --first-solution --output "$o/geb079"

echo "== 3. The classical planners on 100 solvable complex paper worlds (20 x 20, 75 obstacles)"
"$bin" benchmark --random 75 --maps 100 --seed 1 --time 0.5 --first-solution --output "$o/complex"

echo "== 4. The classical planners on 100 solvable simple paper worlds (20 x 20, 40 obstacles)"
"$bin" benchmark --random 40 --maps 100 --seed 2 --time 0.5 --first-solution --output "$o/simple"

echo "== 5. The same complex worlds with OMPL's default sampled motion checking, for comparison"
"$bin" benchmark --random 75 --maps 100 --seed 1 --time 0.5 --allow-unsolvable --motion-check sampled \
  --first-solution --planners RRT,RRTConnect,PRM,GridAStar --output "$o/complex_sampled"
"$bin" benchmark --random 75 --maps 100 --seed 1 --time 0.5 --allow-unsolvable --motion-check exact \
  --first-solution --planners RRT,RRTConnect,PRM,GridAStar --output "$o/complex_exact"

echo "== 6. The default model"
"$bin" inspect "$(shown "$model")" | tee "$o/default_model.txt"

echo "== 7. The default model (safeguards, plain, search fallback) beside GridGreedy, GridWindow, GridAStar and"
echo "      RRTConnect: geb079 ($geb_pairs pairs), paper worlds ($paper_maps of each kind), every family at 32 x 32"
echo "      ($family_maps maps each); at most $jobs benchmarks at a time"
ini=demos/experiments/default_model.ini
running=()
declare -A names
finish() {  # waits for the oldest running benchmark; shows its errors and stops when it failed
  local pid=${running[0]}
  running=("${running[@]:1}")
  wait "$pid" || { cat "$o/main_${names[$pid]}.err" >&2; echo "run_main: benchmark ${names[$pid]} failed" >&2; exit 1; }
}
bench() {  # bench NAME ARGS...: one benchmark in the background, at most $jobs at a time; its progress shows here
  local name=$1
  shift
  [ ${#running[@]} -lt "$jobs" ] || finish
  "$bin" benchmark --config "$ini" "$@" --output "$o/main_$name" >"$o/main_$name.txt" \
    2> >(tee "$o/main_$name.err" | sed -u "s/^/  [$name] /" >&2) &
  running+=($!)
  names[$!]=$name
}
bench geb079 --map "$geb" "${band[@]}" --pairs "$geb_pairs" --seed 7
bench complex --random 75 --maps "$paper_maps" --seed 101 --size 20
bench simple --random 40 --maps "$paper_maps" --seed 102 --size 20
for f in "${families[@]}"; do bench "family_$f" --family "$f" --size 32 --maps "$family_maps" --seed 11; done
while [ ${#running[@]} -gt 0 ]; do finish; done
main=(geb079 complex simple "${families[@]/#/family_}")
for m in "${main[@]}"; do cat "$o/main_$m.txt"; done

"$bin" plan --random 75 --seed 101 --fallback search --compare --png "$o/main_plan.png" || true

summary=$o/MAIN.md
{
  echo "# The default model against the controls (main job)"
  echo
  echo "Made by \`$made_by\`: the shipped model \`$(shown "$model")\`"
  echo "(\`ompl_dqn inspect\` below) as \`dqn\` (default safeguards), \`dqn_plain\` (none) and \`dqn_fallback\` (the"
  echo "search fallback), and the shipped fast model \`models/fast.model\` (no window prior, a cheaper step) as"
  echo "\`dqn_fast\` and \`dqn_fast_fallback\`, beside RRTConnect, GridGreedy, GridWindow and GridAStar"
  echo "(\`demos/experiments/default_model.ini\`)."
  echo "Map sets: geb079 (z band [0.08, 1.04) m, $geb_pairs random connected pairs), $paper_maps solvable paper worlds of"
  echo "each kind (corner to corner), and $family_maps generated maps of each family at 32 x 32 (one query each, any"
  echo "direction, at least 8 cells apart). Issue 11's T2 asks 1000 queries per family at 32² and 64²: run"
  echo "\`ompl_dqn benchmark --config demos/experiments/default_model.ini --family random,rooms,mazes,corridors,offices --size 64 --maps 1000 ...\`"
  echo "for the 64² half (left out here for time)."
  echo
  echo '```'
  cat "$o/default_model.txt"
  echo '```'
  for m in "${main[@]}"; do
    echo
    echo "## $m"
    echo
    cat "$o/main_$m.md"
  done
} >"$summary.tmp"
mv "$summary.tmp" "$summary"

# Everything this job wrote, grouped by name: out/complex{.db,.log,.md,_paths.png,_summary.png} and so on.
echo
echo "run_main wrote, under $o/ (the .log and .db files are OMPL benchmark logs and ompl_benchmark_statistics"
echo "databases, which Planner Arena reads; scripts/refresh_results.sh copies the summaries to results/):"
find "$out" -type f -newermt "@$started" | while read -r f; do shown "$f"; done |
  sed -E 's/(_summary\.png|_paths\.png|\.[a-z]+)$/ \1/' | LC_ALL=C sort -k1,1 -k2,2 |
  awk 'function show() { if (n == 1) print "  " stem list; else if (n > 1) print "  " stem "{" list "}" }
       $1 != stem { show(); stem = $1; list = $2; n = 1; next }
       { list = list "," $2; n++ }
       END { show() }'
