#!/usr/bin/env bash
# `ompl_dqn reproduce --quick` in two shards, then the collecting run: every file is written, the shards'
# runs are reused (nothing retrained) but not under another training configuration, and each table in RESULTS.md is well formed. The numbers themselves are
# measurements and are not checked here. REPRODUCE_TEST_SCALE=small (the sanitized build) trains and tests
# the same runs on fewer episodes and maps.
set -u
bin="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
scale=()
[ "${REPRODUCE_TEST_SCALE:-}" = small ] && scale=(--episodes 60 --test-maps 20 --eval-maps 10 --eval-every 30)

for shard in 0/2 1/2; do
  "$bin" reproduce --quick "${scale[@]}" --shard "$shard" --output "$tmp/r" >"$tmp/out" 2>"$tmp/err" || { fail "shard $shard"; cat "$tmp/err"; }
done
[ ! -e "$tmp/r/RESULTS.md" ] || fail "a shard wrote RESULTS.md"
"$bin" reproduce --quick "${scale[@]}" --output "$tmp/r" >"$tmp/out" 2>"$tmp/err" || { fail "collecting run"; cat "$tmp/err"; }
grep -q " 0 to train" "$tmp/err" || { fail "the collecting run retrained shards' runs"; cat "$tmp/err"; }
# A stored result is reused only under the same training configuration: its signature holds the config's
# CRC, and one stored under another configuration is trained again (exactly that one).
res=$(ls "$tmp"/r/reproduce/runs/*.result | head -1)
grep -q "^signature .*;config=[0-9a-f]*$" "$res" || fail "the signature of $res lacks the training configuration"
sed -i 's/;config=[0-9a-f]*$/;config=0/' "$res"
"$bin" reproduce --quick "${scale[@]}" --output "$tmp/r" >"$tmp/out" 2>"$tmp/err" || { fail "the rerun"; cat "$tmp/err"; }
grep -q " 1 to train" "$tmp/err" || { fail "a result stored under another configuration was reused"; cat "$tmp/err"; }

md=$tmp/r/RESULTS.md
[ -s "$md" ] || fail "no RESULTS.md"
grep -q "^Made by \`ompl_dqn reproduce --quick" "$md" || fail "RESULTS.md does not name its command"
for s in paper curriculum defaults; do
  grep -q "^## Setting: $s" "$md" || fail "no section for the $s setting"
  for k in complex simple; do
    [ -s "$tmp/r/reproduce/figure3_${s}_$k.png" ] || fail "no Figure 3 for $s/$k"
    [ -s "$tmp/r/reproduce/paths_${s}_${k}_1.png" ] || fail "no path figure for $s/$k"
    for row in "uniform (2 seeds)" "screened (2 seeds)" "screened - uniform" "GridGreedy"; do
      grep -q "^| $k | .*$row" "$md" || fail "no '$row' row for $s/$k"
    done
  done
done
grep -q "^## Ablations" "$md" || fail "no ablation table"
# 2 seeds x 2 replays x 2 kinds x 3 settings + 4 ablation arms x 1 seed, and a header.
rows=$(wc -l <"$tmp/r/reproduce/runs.csv")
[ "$rows" = 29 ] || fail "runs.csv has $rows lines, expected 29"
# Every table row has as many cells as its header.
awk -F'|' '/^\|---/ {next} /^\| Kind/ {n = NF; next} /^\|/ && NF != n {print "bad row: " $0; bad = 1} END {exit bad}' "$md" ||
  fail "a table row has the wrong number of cells"
# Every figure RESULTS.md embeds exists.
for f in $(grep -o 'reproduce/[a-z0-9_]*\.png' "$md" | sort -u); do [ -s "$tmp/r/$f" ] || fail "missing $f"; done
if [ "$fails" -ne 0 ]; then echo "$fails reproduce checks failed"; exit 1; fi
echo "all reproduce checks passed"
