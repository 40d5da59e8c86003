#!/usr/bin/env bash
# Should the training maps come at finer resolutions too? Trains `ompl_dqn train --refine-max K` (each
# generated map and geb079 crop drawn at k x k cells a cell, k in [1, K]) for K = 2 and 3, seeds 1-3, and the
# default recipe's seeds 2 and 3 (seed 1 is models/default.model), into out/refine/ (OUT=DIR to change;
# REUSE=1 keeps models already trained), and measures the nine with build/bench/ompl_dqn_targets on
# evaluation seed 77 (never the test seed), 400 maps a set: at 32 x 32 with every map refined K = 1, 2, 3
# (--upscale) and at 64 x 64. Writes results/general/refine/upscale_K.md and side_64.md. About 80 minutes on
# 2 idle cores (8 trainings of 11-17 minutes, then the measurements).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${OUT:-$root/out}/refine
bash "$root/scripts/install_deps.sh"
bash "$root/scripts/build.sh"
bin=$root/build/demos/ompl_dqn
mkdir -p "$out" "$root/results/general/refine"
runs=(r1s2 r1s3)  # rKsS: --refine-max K (1: the default), --seed S
for k in 2 3; do for s in 1 2 3; do runs+=("r${k}s$s"); done; done
# shellcheck source=scripts/train_runs.sh
source "$root/scripts/train_runs.sh"
for run in "${runs[@]}"; do
  train_run "$bin" "$out" "$run" --seed "${run:3:1}" --refine-max "${run:1:1}"
done
train_wait
cd "$root"  # relative names in the reports
train_models "$out" "${runs[@]}"
measure() {  # FILE ARGS...: one ompl_dqn_targets report, written whole or not at all
  local file=$1
  shift
  build/bench/ompl_dqn_targets --maps 400 --seed 77 --symmetries 0 "$@" "${models[@]}" >"$file.tmp"
  mv "$file.tmp" "$file"
  echo "wrote $file"
}
for k in 1 2 3; do measure "results/general/refine/upscale_$k.md" --sides 32 --upscale "$k"; done
measure results/general/refine/side_64.md --sides 64
