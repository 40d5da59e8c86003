#!/usr/bin/env bash
# Fuzz every reader and the model loader with libFuzzer (clang, ASan + UBSan): scripts/fuzz.sh [SECONDS] [TARGET...]
# SECONDS per target (default 300). Targets: every fuzz_NAME of tests/fuzz/CMakeLists.txt (default: all), so a
# new target is fuzzed as soon as it is declared there. Starts from the seed corpus tests/fuzz/corpus/NAME plus
# the past findings tests/fuzz/regressions/NAME (copied, so the committed corpus stays small) and writes what it
# finds to out/fuzz/NAME/ (crash-*, leak-*, timeout-*, oom-*), where it stays for a regression input. Prints
# executions per target; exits 1 when any target found something. FUZZ_SKIP_DEPS=1 skips install_deps.sh.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-300}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for name in $(grep -oE '\bfuzz_[a-z0-9_]+\b' "$root/tests/fuzz/CMakeLists.txt" | sed 's/^fuzz_//' | sort -u); do
    [ -f "$root/tests/fuzz/fuzz_$name.cpp" ] && targets+=("$name")
  done
fi
[ "${FUZZ_SKIP_DEPS:-0}" = 1 ] || bash "$root/scripts/install_deps.sh"
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_DQN_BUILD_FUZZERS=ON \
  -DOMPL_DQN_BUILD_TESTS=OFF -DOMPL_DQN_BUILD_DEMOS=OFF -DOMPL_DQN_BUILD_BENCHMARKS=OFF -DOMPL_DQN_NATIVE=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target $(printf 'fuzz_%s ' "${targets[@]}") >/dev/null
status=0
printf '%-16s %12s %10s %s\n' target executions exec/s result
for t in "${targets[@]}"; do
  work=$root/out/fuzz/$t
  rm -rf "$work" && mkdir -p "$work/corpus"
  for seeds in "$root/tests/fuzz/corpus/$t" "$root/tests/fuzz/regressions/$t"; do
    if [ -d "$seeds" ]; then cp -r "$seeds/." "$work/corpus/"; fi
  done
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
    printf '%-16s %12s %10s %s\n' "$t" "${runs:-?}" "${rate:-?}" "FOUND: $(echo $found) (input and log kept in $work)"
  else
    printf '%-16s %12s %10s %s\n' "$t" "${runs:-?}" "${rate:-?}" "nothing in ${seconds}s"
  fi
done
exit $status
