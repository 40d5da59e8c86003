#!/usr/bin/env bash
# The general planner's targets (issue 11: T1 paper protocol, T2 generated families at 32^2 and 64^2, T3
# geb079, T4 the octant balance, the complete mode's length) for the shipped models and the ablations, against
# GridGreedy and GridWindow (without and with its visited-cell penalty, the network's prior). Trains the
# ablation arms of the defaults (seed 1, the same 15000 episodes) into out/ablations/:
#   no_prior      --window-prior off
#   no_canonical  --canonical-frame off
#   no_regret     --regret-weight 0 (TD and screened replay alone)
#   margin        --regret-weight 0 --margin-weight 10 (DQfD's large-margin loss instead)
#   no_visits     --label-visit-penalty 0 (exact-cost labels blind to the visited cells)
#   binary_visits --visit-cap 1 (a visited channel that says only whether a cell was visited)
# then writes results/general/TARGETS.md with build/bench/ompl_dqn_targets on test seed SEED (2026, the
# tool's default; the defaults were chosen on seed 77). MAPS=N (1000) sets the test maps per set; REUSE=1 keeps arms already trained.
# About 40 minutes on 2 idle cores (6 trainings of about 11 minutes of one core, then the measurement).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${OUT:-$root/out}/ablations
maps=${MAPS:-1000}
seed=${SEED:-2026}
bash "$root/scripts/install_deps.sh"
bash "$root/scripts/build.sh"
bin=$root/build/demos/ompl_dqn
mkdir -p "$out" "$root/results/general"
names=(no_prior no_canonical no_regret margin no_visits binary_visits)
declare -A arms=([no_prior]="--window-prior off" [no_canonical]="--canonical-frame off"
  [no_regret]="--regret-weight 0" [margin]="--regret-weight 0 --margin-weight 10"
  [no_visits]="--label-visit-penalty 0" [binary_visits]="--visit-cap 1")
# shellcheck source=scripts/train_runs.sh
source "$root/scripts/train_runs.sh"
for arm in "${names[@]}"; do
  # shellcheck disable=SC2086
  train_run "$bin" "$out" "$arm" ${arms[$arm]}
done
train_wait
cd "$root"  # relative names in the report
train_models "$out" "${names[@]}"
# The shipped models first (default, then fast: scripts/make_fast_model.sh), then the ablation arms.
build/bench/ompl_dqn_targets --maps "$maps" --seed "$seed" "${models[@]:0:2}" --model models/fast.model \
  "${models[@]:2}" >results/general/TARGETS.md.tmp
mv results/general/TARGETS.md.tmp results/general/TARGETS.md
echo "wrote results/general/TARGETS.md"
