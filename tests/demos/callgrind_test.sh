#!/usr/bin/env bash
# valgrind's callgrind runs the default build (no instruction it does not know, as -march=native's AVX-512
# would be): a short plan with the shipped default model on a 20 x 20 paper world under callgrind exits 0,
# writes its profile, and prints the same plan and draws the same path as the run without valgrind. Skipped
# (exit 77) where valgrind is not installed.
set -u
bin="$1"
command -v valgrind >/dev/null || { echo "valgrind is not installed: skipped"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
plan=(plan --random 40 --seed 3 --fallback search --time 60 --png "$tmp/path.png")
# valgrind's CPU has no AVX-512: both runs take the AVX2 kernels (the portable ones where the CPU lacks AVX2),
# so that they compute the same sums.
if grep -qw avx2 /proc/cpuinfo 2>/dev/null; then export OMPL_DQN_KERNELS=avx2; else export OMPL_DQN_KERNELS=portable; fi
fails=0
fail() { echo "FAIL: $1"; fails=$((fails + 1)); }

"$bin" "${plan[@]}" >"$tmp/plain.out" 2>"$tmp/plain.err" ||
  { fail "the plan without valgrind exited $?"; cat "$tmp/plain.err"; }
mv "$tmp/path.png" "$tmp/plain.png"
valgrind --tool=callgrind --callgrind-out-file="$tmp/callgrind.out" \
  "$bin" "${plan[@]}" >"$tmp/callgrind.stdout" 2>"$tmp/callgrind.err"
rc=$?
[ "$rc" -eq 0 ] || { fail "valgrind --tool=callgrind exited $rc"; tail -20 "$tmp/callgrind.err"; }
[ -s "$tmp/callgrind.out" ] || fail "callgrind wrote no profile"
grep -q '^events: Ir' "$tmp/callgrind.out" 2>/dev/null || fail "the profile counts no instructions"
# The printed plan (status, length, the rollout's counts) but its solve time.
without_time() { sed -E 's/solution in [0-9.]+ ms/solution in (time) ms/' "$1"; }
grep -q '^length ' "$tmp/plain.out" || fail "the plan printed no length"
if ! diff <(without_time "$tmp/plain.out") <(without_time "$tmp/callgrind.stdout"); then
  fail "the plan under callgrind differs from the plan without it"
fi
cmp -s "$tmp/plain.png" "$tmp/path.png" || fail "the path drawn under callgrind differs"
[ "$fails" -eq 0 ] && echo "ok: callgrind ran the plan ($(grep '^length ' "$tmp/plain.out"))"
exit $((fails > 0))
