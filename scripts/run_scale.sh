#!/usr/bin/env bash
# The learned planner at scale (issue 12, item 4): 10 solvable worlds at 256 x 256 and at 1024 x 1024 with 15 %
# obstacle cells, each twice: corner to corner (--random, start top-left, goal bottom-right) and one random
# far pair per map (--family random --density 0.15, at least side / 4 apart). Planners: GridAStar (optimal
# A*), DQN (the shipped model with its safeguards, no fallback) and dqn_fallback (the complete mode: the
# rollout, then weighted A* w 1.5 ordered by the model when the rollout fails or leaves the 1.5 x detour
# bound), each also with its path shortened (shorten_band 1, 2), and the same for the shipped fast model
# (dqn_fast*: models/fast.model). One run each (the grid planners are deterministic), 60 s limit. Then 10 generated 256 x 256 mazes,
# where the rollout fails and the complete mode's weighted A* does the work. Writes out/scale/ (OUT=DIR to
# change) and copies the summaries (PREFIX.md: success, both clocks' medians, length / optimal) and their
# figures into results/scale/ (RESULTS=DIR). SIDES="256 1024" and MAPS=10 pass through. About a minute on 2
# cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${OUT:-$root/out}/scale
results=${RESULTS:-$root/results}/scale
maps=${MAPS:-10}
sides=${SIDES:-256 1024}
bash "$root/scripts/install_deps.sh"
bash "$root/scripts/build.sh"
cd "$root"  # relative paths in the summaries' "Made by" lines
mkdir -p "$out" "$results"
o=$(realpath --relative-to="$root" "$out")
config=demos/experiments/scale.ini  # GridAStar, the dqn and dqn_fast planners; 60 s, one run
for side in $sides; do
  obstacles=$((side * side * 15 / 100))
  echo "== $side x $side, $obstacles obstacle cells: corner to corner"
  build/demos/ompl_dqn benchmark --random "$obstacles" --size "$side" --maps "$maps" --seed 11 \
    --config "$config" --output "$o/corners_$side"
  echo "== $side x $side, 15 % obstacles: one random far pair a map"
  build/demos/ompl_dqn benchmark --family random --density 0.15 --size "$side" --maps "$maps" --seed 12 \
    --config "$config" --output "$o/far_$side"
done
# Where the rollout fails and the complete mode's search does the work: generated mazes (one-cell walls,
# corridors of several widths), one random pair a map over free space.
echo "== 256 x 256 mazes: the complete mode's search"
build/demos/ompl_dqn benchmark --family mazes --size 256 --maps "$maps" --seed 13 \
  --config "$config" --output "$o/mazes_256"
for f in "$out"/*.md "$out"/*.png; do cp "$f" "$results/"; done
echo "run_scale wrote:"
ls -1 "$results"
