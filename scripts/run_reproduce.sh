#!/usr/bin/env bash
# The paper's experiment (issue 5): install, build, then `ompl_dqn reproduce` with its defaults (5 seeds x
# 2 replays x 2 map kinds x 2 settings, on both cores; about 30 minutes on 2 cores). Writes results/RESULTS.md,
# its tables and figures under results/reproduce/, and the trained runs under results/reproduce/runs/ (not
# committed). Extra arguments go to `ompl_dqn reproduce` (e.g. --quick, --ablations, --shard 0/2).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install_deps.sh"
bash "$root/scripts/build.sh"
cd "$root"
exec "$root/build/demos/ompl_dqn" reproduce "$@"
