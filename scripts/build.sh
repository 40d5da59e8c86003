#!/usr/bin/env bash
# Configures and builds everything (library, tool, tests, benchmarks) in build/ (BUILD_DIR=DIR to change).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DOMPL_DQN_BUILD_TESTS=ON -DOMPL_DQN_BUILD_BENCHMARKS=ON \
  -DOMPL_DQN_BUILD_DEMOS=ON >/dev/null
cmake --build "$build" -j"$(nproc)"
