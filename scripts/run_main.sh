#!/usr/bin/env bash
# The main job, end to end: install Debian's packages, build, project OctoMap's real scan geb079.bt to a 2D
# grid, and benchmark RRT, RRTConnect, PRM, RRT*, GridDijkstra and GridAStar on it and on the paper's random
# worlds, then train a DQN with similarity-screened replay. Prints the tables; writes logs, databases, models and
# figures to out/ (OUT=DIR to change) and copies the summaries and figures to results/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${OUT:-$root/out}
jobs=$(nproc)

bash "$root/scripts/install_deps.sh"
bash "$root/scripts/build.sh"
bin=$root/build/demos/ompl_dqn

geb=$(dpkg -L liboctomap-dev 2>/dev/null | grep '/geb079\.bt$' || true)
if [ -z "$geb" ] || [ ! -f "$geb" ]; then
  echo "run_main: OctoMap's example scan geb079.bt is missing: it comes with Debian's liboctomap-dev" \
       "(apt-get install liboctomap-dev); images that drop /usr/share/doc lose it" >&2
  exit 1
fi
mkdir -p "$out"
band=(--zmin 0.2 --zmax 1.5)  # the robot's body: from 20 cm above the floor (z = 0) to 1.5 m

echo "== 1. Project $geb (z band [0.2, 1.5) m) to a 2D grid"
"$bin" convert "$geb" "$out/geb079.yaml" "${band[@]}"
"$bin" convert "$geb" "$out/geb079.png" "${band[@]}"

echo "== 2. Benchmark on geb079: 20 random connected start/goal pairs"
"$bin" benchmark --map "$geb" "${band[@]}" --pairs 20 --seed 1 --time 1.0 --output "$out/geb079"

echo "== 3. Benchmark on 100 solvable complex paper worlds (20 x 20, 75 obstacles)"
"$bin" benchmark --random 75 --maps 100 --seed 1 --time 0.5 --output "$out/complex"

echo "== 4. Benchmark on 100 solvable simple paper worlds (20 x 20, 40 obstacles)"
"$bin" benchmark --random 40 --maps 100 --seed 2 --time 0.5 --output "$out/simple"

echo "== 5. The same complex worlds with OMPL's default sampled motion checking, for comparison"
"$bin" benchmark --random 75 --maps 100 --seed 1 --time 0.5 --allow-unsolvable --motion-check sampled \
  --planners RRT,RRTConnect,PRM,GridAStar --output "$out/complex_sampled"
"$bin" benchmark --random 75 --maps 100 --seed 1 --time 0.5 --allow-unsolvable --motion-check exact \
  --planners RRT,RRTConnect,PRM,GridAStar --output "$out/complex_exact"

echo "== 6. Train a DQN with similarity-screened replay (the defaults), evaluated on unseen paper maps"
"$bin" train --output "$out/screened.model" | tee "$out/train_screened.txt"

echo "== 7. The trained model as an OMPL planner, beside the classical ones, on 200 unseen solvable maps of each kind"
for kind in complex simple; do
  model="$out/screened.model"
  "$bin" benchmark --config "$root/demos/experiments/paper_$kind.ini" --output "$out/dqn_$kind" \
    --model dqn="$model" --model dqn_plain="$model" --model dqn_fallback="$model"
done
"$bin" plan --model "$out/screened.model" --random 75 --seed 101 --compare --png "$out/dqn_plan.png" || true

results=$root/results/foundation
mkdir -p "$results" "$root/results/learning"
for f in geb079 complex simple complex_sampled complex_exact; do cp "$out/$f.md" "$out/${f}_summary.png" "$out/${f}_paths.png" "$results/"; done
cp "$out/geb079.png" "$results/"
cp "$out/screened.model.png" "$out/screened.model.csv" "$out/train_screened.txt" "$out"/dqn_*.md "$out"/dqn_*.png \
  "$root/results/learning/"
echo
echo "Logs and databases: $out/*.log, $out/*.db (ompl_benchmark_statistics format; Planner Arena reads them)."
echo "Summaries and figures: $results/"
