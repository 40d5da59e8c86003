#!/usr/bin/env bash
# Fuzz every reader and the model loader with libFuzzer (clang, ASan + UBSan): scripts/fuzz.sh [SECONDS] [TARGET...]
# SECONDS per target (default 300). Targets: octomap ros_map movingai ompl_grid_text pnm model checkpoint (default: all).
# Starts from the seed corpus in tests/fuzz/corpus/TARGET (copied, so the committed corpus stays small) and
# writes what it finds to out/fuzz/TARGET/ (crash-*, leak-*, timeout-*, oom-*). Prints executions per target;
# exits 1 when any target found something.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-300}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(octomap ros_map movingai ompl_grid_text pnm model checkpoint)
bash "$root/scripts/install_deps.sh"
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_DQN_BUILD_FUZZERS=ON \
  -DOMPL_DQN_BUILD_TESTS=OFF -DOMPL_DQN_BUILD_DEMOS=OFF -DOMPL_DQN_BUILD_BENCHMARKS=OFF -DOMPL_DQN_NATIVE=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target $(printf 'fuzz_%s ' "${targets[@]}") >/dev/null
status=0
printf '%-16s %12s %10s %s\n' target executions exec/s result
for t in "${targets[@]}"; do
  work=$root/out/fuzz/$t
  rm -rf "$work" && mkdir -p "$work/corpus"
  cp "$root/tests/fuzz/corpus/$t/"* "$work/corpus/"
  set +e
  (cd "$work" && "$build/tests/fuzz/fuzz_$t" corpus -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
     -malloc_limit_mb=1024 -print_final_stats=1 -artifact_prefix="$work/" >"$work/log.txt" 2>&1)
  rc=$?
  set -e
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log.txt" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$work/log.txt" | tail -1)
  found=$(ls "$work" | grep -E '^(crash|leak|timeout|oom|slow-unit)-' || true)
  if [ "$rc" -ne 0 ] || [ -n "$found" ]; then
    status=1
    printf '%-16s %12s %10s %s\n' "$t" "${runs:-?}" "${rate:-?}" "FOUND: $(echo $found) (see $work/log.txt)"
  else
    printf '%-16s %12s %10s %s\n' "$t" "${runs:-?}" "${rate:-?}" "nothing in ${seconds}s"
  fi
done
exit $status
