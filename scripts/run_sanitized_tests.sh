#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer + UndefinedBehaviorSanitizer (CMake option
# OMPL_DQN_SANITIZE) in build-asan/ (SANITIZE_BUILD_DIR=DIR to change). Any report fails the test that made it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${SANITIZE_BUILD_DIR:-$root/build-asan}
bash "$root/scripts/install_deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_DQN_SANITIZE=ON -DOMPL_DQN_BUILD_TESTS=ON \
  -DOMPL_DQN_BUILD_BENCHMARKS=OFF -DOMPL_DQN_BUILD_DEMOS=ON >/dev/null
cmake --build "$build" -j"$(nproc)"
cd "$build"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --output-on-failure -j"$(nproc)" --timeout 2400
