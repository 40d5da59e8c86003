#!/usr/bin/env bash
# The paper's experiment (issue 5) and the general planner's ablations (issue 11): install, build, then
# `ompl_dqn reproduce` with its defaults, on both cores: the paper-world settings paper, curriculum and defaults
# (5 seeds x 2 replays x 2 map kinds, and the defaults' 4 arms x 3 seeds: 72 runs, about 78 minutes of one
# core) and the general setting (5 seeds x 2 replays and its 9 arms regret-weight=0, margin-loss,
# label-visit-penalty=0, window-prior=off, canonical-frame=off, visit-cap=1, step-cost=0.01, coarse-radius=2, dueling=on x 3
# seeds: 37 runs of 15000 episodes, about 11 minutes of one core each, about 400 minutes), so about four
# hours on 2 idle cores. Writes results/RESULTS.md, its tables and figures under results/reproduce/, and the
# trained runs under results/reproduce/runs/ (not committed). Extra arguments go to `ompl_dqn reproduce`, e.g.
#   --quick                                            a smoke run (no general setting)
#   --settings general --output results/general        the general planner and its ablations alone (~3.4 h)
#   --shard 0/2                                        one slice of the runs (collect without --shard)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install_deps.sh"
bash "$root/scripts/build.sh"
cd "$root"
exec "$root/build/demos/ompl_dqn" reproduce "$@"
