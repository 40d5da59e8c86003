#!/usr/bin/env bash
# The general planner's targets (issue 11: T1 paper protocol, T2 generated families at 32^2 and 64^2, T4 the
# octant balance, the complete mode's length) for the shipped model and its ablations, against GridGreedy and
# GridWindow (without and with its visited-cell penalty, the network's prior). Trains the ablation arms of the
# defaults (seed 1, the same 6000 episodes: --window-prior off, --canonical-frame off, --margin-weight 0) into
# out/ablations/ unless they are there, then writes results/general/TARGETS.md with
# build/bench/ompl_dqn_targets. MAPS=N (1000) sets the test maps per set. About 20 minutes on 2 cores
# (3 minutes when the ablations are already trained).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${OUT:-$root/out}/ablations
maps=${MAPS:-1000}
bash "$root/scripts/install_deps.sh"
bash "$root/scripts/build.sh"
bin=$root/build/demos/ompl_dqn
mkdir -p "$out" "$root/results/general"
declare -A arms=([no_prior]="--window-prior off" [no_canonical]="--canonical-frame off" [no_margin]="--margin-weight 0")
pids=()
for arm in no_prior no_canonical no_margin; do
  if [ ! -f "$out/$arm.model" ]; then
    # shellcheck disable=SC2086
    "$bin" train ${arms[$arm]} --output "$out/$arm.model" >"$out/$arm.log" 2>&1 &
    pids+=($!)
  fi
  if [ ${#pids[@]} -ge "$(nproc)" ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
done
for p in "${pids[@]}"; do wait "$p"; done
cd "$root"  # relative names in the report
rel=$(realpath --relative-to="$root" "$out")
build/bench/ompl_dqn_targets --maps "$maps" --model models/default.model --model "$rel/no_prior.model" \
  --model "$rel/no_canonical.model" --model "$rel/no_margin.model" >results/general/TARGETS.md.tmp
mv results/general/TARGETS.md.tmp results/general/TARGETS.md
echo "wrote results/general/TARGETS.md"
