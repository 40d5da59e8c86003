#!/usr/bin/env bash
# A tiny `ompl_dqn reproduce --settings general` (1 seed, 1 ablation seed, 40 episodes, few test maps): the
# general setting's section of RESULTS.md has a row for each replay, the paired difference, every ablation
# arm and the three controls, each row as many cells as the header; runs.csv has the 10 runs with the general
# columns; a second invocation retrains nothing. The numbers themselves are measurements and are not checked.
# REPRODUCE_TEST_SCALE=small (the sanitized build): the same runs on fewer episodes and maps.
set -u
bin="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
tiny=(--settings general --seeds 1 --ablation-seeds 1 --episodes 40 --test-maps 20 --family-maps 10
  --eval-maps 10 --eval-every 20 --jobs 2 --output "$tmp/r")
[ "${REPRODUCE_TEST_SCALE:-}" = small ] && tiny=(--settings general --seeds 1 --ablation-seeds 1 --episodes 10
  --test-maps 5 --family-maps 3 --eval-maps 3 --eval-every 10 --jobs 2 --output "$tmp/r")

"$bin" reproduce "${tiny[@]}" >"$tmp/out" 2>"$tmp/err" || { fail "reproduce --settings general"; cat "$tmp/err"; }
md=$tmp/r/RESULTS.md
[ -s "$md" ] || fail "no RESULTS.md"
grep -q "^## Setting: general" "$md" || fail "no section for the general setting"
grep -q "^## Setting: \(paper\|curriculum\|defaults\)" "$md" && fail "a setting that was not asked for has a section"
for row in "general | uniform (1 seeds)" "general | screened (1 seeds)" "general | \*\*screened - uniform\*\* (paired)" \
  "regret-weight=0 | screened (1 seeds)" "margin-loss | screened (1 seeds)" "label-visit-penalty=0 | screened (1 seeds)" "window-prior=off | screened (1 seeds)" \
  "canonical-frame=off | screened (1 seeds)" "visit-cap=1 | screened (1 seeds)" "step-cost=0.01 | screened (1 seeds)" "coarse-radius=2 | screened (1 seeds)" "dueling=on | screened (1 seeds)" "GridGreedy | (no learning)" "GridWindow | (no learning)" \
  "GridWindow penalty 0.5 | (no learning)"; do
  grep -q "^| $row |" "$md" || fail "no '$row' row"
done
# Every row of the general table has as many cells as its header, and a figure in each test column.
awk -F'|' '/^## Setting: general/ {on = 1; next} /^## / {on = 0} on && /^\| Arm/ {n = NF; next}
  on && /^\|---/ {next} on && /^\|/ {if (NF != n) {print "bad row: " $0; bad = 1}; if ($4 ~ /^ *$/) {print "empty: " $0; bad = 1}}
  END {exit bad}' "$md" || fail "a general table row is malformed"
for f in $(grep -o 'reproduce/[a-z0-9_]*\.png' "$md" | sort -u); do [ -s "$tmp/r/$f" ] || fail "missing $f"; done
grep -q "reproduce/figure3_general_mixture.png" "$md" || fail "no loss figure for the general setting"
# The model selection the runs were given (not the general setting's own 400 / 300) is the one reported.
sel=$([ "${REPRODUCE_TEST_SCALE:-}" = small ] && echo "3 validation queries .*, every 10 episodes" ||
  echo "10 validation queries .*, every 20 episodes")
grep -q "$sel" "$md" || fail "RESULTS.md does not report the selection given ($sel)"

csv=$tmp/r/reproduce/runs.csv
rows=$(wc -l <"$csv")
[ "$rows" = 12 ] || fail "runs.csv has $rows lines, expected 12 (a header, 2 replays, 9 arms)"
head -1 "$csv" | grep -q ",complex_plain,complex_safeguards,simple_plain,simple_safeguards,random_safeguards,rooms_safeguards,mazes_safeguards,corridors_safeguards,offices_safeguards$" ||
  fail "runs.csv lacks the general columns: $(head -1 "$csv")"
for run in general_mixture_uniform_s1,general general_mixture_screened_s1,general \
  regret-weight_0_mixture_screened_s1,regret-weight=0 margin-loss_mixture_screened_s1,margin-loss label-visit-penalty_0_mixture_screened_s1,label-visit-penalty=0 window-prior_off_mixture_screened_s1,window-prior=off \
  canonical-frame_off_mixture_screened_s1,canonical-frame=off visit-cap_1_mixture_screened_s1,visit-cap=1 step-cost_0.01_mixture_screened_s1,step-cost=0.01 \
  coarse-radius_2_mixture_screened_s1,coarse-radius=2 dueling_on_mixture_screened_s1,dueling=on; do
  grep -q "^$run,mixture," "$csv" || fail "runs.csv has no row $run"
done
# A general run's paper-kind figures are measured: its complex_plain column is a number, not nan.
awk -F, 'NR > 1 && ($19 == "nan" || $19 == "") {bad = 1} END {exit bad}' "$csv" || fail "a general run lacks complex_plain"
ls "$tmp/r/reproduce/runs" | grep -q '\.maps$' && fail "a finished run left its training pool"

"$bin" reproduce "${tiny[@]}" >"$tmp/out" 2>"$tmp/err" || { fail "second invocation"; cat "$tmp/err"; }
grep -q " 0 to train" "$tmp/err" || { fail "the second invocation retrained"; cat "$tmp/err"; }

# Bad options: one line, exit 2.
for bad in "--settings general,bogus" "--family-maps 0" "--family-maps 100001" "--eval-maps -1" "--eval-every -1" \
  "--eval-maps 10001" "--episodes -1" "--episodes 100000001" "--paper-episodes 100000001"; do
  # shellcheck disable=SC2086
  "$bin" reproduce $bad --output "$tmp/bad" >"$tmp/out" 2>"$tmp/err"
  rc=$?
  [ "$rc" = 2 ] || fail "reproduce $bad: exit $rc, expected 2"
  [ "$(wc -l <"$tmp/err")" = 1 ] || fail "reproduce $bad: not one line: $(cat "$tmp/err")"
  grep -q -- "${bad%% *}" "$tmp/err" || fail "reproduce $bad: the error does not name ${bad%% *}: $(cat "$tmp/err")"
  [ ! -e "$tmp/bad" ] || fail "reproduce $bad: wrote $tmp/bad"
done
if [ "$fails" -ne 0 ]; then echo "$fails general reproduce checks failed"; exit 1; fi
echo "all general reproduce checks passed"
