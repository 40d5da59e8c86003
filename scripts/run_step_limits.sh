#!/usr/bin/env bash
# What the step limit decides: the shipped model and the controls (GridGreedy, GridWindow and its penalty
# form) on the targets' test sets (build/bench/ompl_dqn_targets, test seed SEED, 2026) with 1, 2 and 4 times
# the planner's step limit, 4 (W + H) (--step-limit K). Writes results/general/STEP_LIMIT_xK.md. Nothing is
# chosen from these figures: the planner's default stays 4 (W + H); they show how many of the failures
# with safeguards are the step budget running out while a policy still explores. MAPS=N (1000) sets the
# test maps per set. About 20 minutes on 2 idle cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
maps=${MAPS:-1000}
seed=${SEED:-2026}
bash "$root/scripts/install_deps.sh"
bash "$root/scripts/build.sh"
cd "$root"  # relative names in the report
mkdir -p results/general
for k in 1 2 4; do
  out=results/general/STEP_LIMIT_x$k.md
  build/bench/ompl_dqn_targets --maps "$maps" --seed "$seed" --symmetries 0 --step-limit "$k" \
    --model models/default.model >"$out.tmp"
  mv "$out.tmp" "$out"
  echo "wrote $out"
done
