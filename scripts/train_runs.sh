# shellcheck shell=bash
# Sourced by the scripts that train several models side by side (run_targets.sh, run_refine_study.sh).
# train_run BIN OUT NAME ARGS... starts `BIN train ARGS --output OUT/NAME.model` in the background, its log in
# OUT/NAME.log, unless REUSE=1 and OUT/NAME.model exists; at most nproc run at a time. train_wait waits for
# the rest. A training that fails fails the script (set -e).
train_pids=()
train_run() {
  local bin=$1 out=$2 name=$3
  shift 3
  if [ "${REUSE:-0}" != 1 ] || [ ! -f "$out/$name.model" ]; then
    rm -rf "$out/$name".model*
    "$bin" train "$@" --output "$out/$name.model" >"$out/$name.log" 2>&1 &
    train_pids+=($!)
  fi
  if [ ${#train_pids[@]} -ge "$(nproc)" ]; then
    wait "${train_pids[0]}"
    train_pids=("${train_pids[@]:1}")
  fi
}
train_wait() {
  for p in "${train_pids[@]}"; do wait "$p"; done
  train_pids=()
}
# train_models OUT NAME...: sets the array models to the --model arguments of models/default.model and of each
# OUT/NAME.model, OUT relative to the working directory (the repository's root, where the measurements run).
train_models() {
  local rel
  rel=$(realpath --relative-to=. "$1")
  shift
  models=(--model models/default.model)
  for name in "$@"; do models+=(--model "$rel/$name.model"); done
}
