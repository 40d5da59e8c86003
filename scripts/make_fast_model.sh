#!/usr/bin/env bash
# Makes the shipped fast model, models/fast.model: the default recipe without the window prior and with two
# hidden layers of 64 (`ompl_dqn train --window-prior off --hidden 64,64`), a rollout step about 2.5 x cheaper
# than the default model's for somewhat longer paths (README, "The fast model"). CMake installs it beside the
# default model (share/ompl_dqn/models/fast.model). Extra arguments are passed on to `ompl_dqn train`.
set -euo pipefail
MODEL_NAME=fast exec bash "$(dirname "$0")/make_default_model.sh" --window-prior off --hidden 64,64 "$@"
