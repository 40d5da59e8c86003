#!/usr/bin/env bash
# Makes the shipped default model, models/default.model, that `ompl_dqn plan` and `ompl_dqn benchmark` use when
# no model is given (and that CMake installs to share/ompl_dqn/models/default.model). Trains with the defaults of
# `ompl_dqn train`; extra arguments are passed on to it (e.g. --episodes 300 for a quick placeholder).
# Writes models/NAME.model (NAME: MODEL_NAME, default "default"; scripts/make_fast_model.sh sets it) and, beside
# it, its training log and figure (models/NAME.model.csv, .png); the checkpoint, the lock and the written
# training maps are removed. BIN=PATH selects the ompl_dqn program (default: build/demos/ompl_dqn).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${BIN:-$root/build/demos/ompl_dqn}
model="$root/models/${MODEL_NAME:-default}.model"
if [ ! -x "$bin" ]; then
  echo "make_default_model: $bin is not built (bash scripts/build.sh)" >&2
  exit 1
fi
"$bin" train --output "$model" "$@"
rm -rf "$model.ckpt" "$model.lock" "$model.maps"
"$bin" inspect "$model"
