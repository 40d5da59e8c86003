#!/usr/bin/env bash
# Planner Arena-ready databases: two shards of one map set, benchmarked apart, merge into one database with one
# call of ompl_benchmark_statistics; the union holds every query's runs under the map set's one experiment name,
# with the real OMPL version and the seed, and the same command repeats the sampled runs.
set -u
bin="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

set_args=(--random 75 --maps 5 --seed 3 --planners RRTConnect,GridAStar --runs 2 --time 0.5)
for s in 0 1; do
  "$bin" benchmark "${set_args[@]}" --shard "$s/2" --output "$tmp/s$s" >"$tmp/out$s" 2>"$tmp/err$s" ||
    { fail "shard $s/2: exit $?"; cat "$tmp/err$s"; }
  for f in s$s.log s$s.db s$s.md s${s}_summary.png s${s}_paths.png; do
    [ -s "$tmp/$f" ] || fail "shard $s/2 did not write $f"
  done
  grep -q "OMPL warning" "$tmp/err$s" && { fail "shard $s/2 warned"; cat "$tmp/err$s"; }
done
# Progress on stderr, once at the end at least: runs done of the total, the planner, the queries.
grep -q "^benchmark: 12 of 12 runs, GridAStar (planner 2 of 2) at query 3 of 3, [0-9]* s elapsed$" "$tmp/err0" ||
  { fail "no final progress line"; cat "$tmp/err0"; }
grep -q "| GridAStar | 6 | 100.0 % |" "$tmp/s0.md" || { fail "summary row of shard 0"; cat "$tmp/s0.md"; }
grep -q 'experiment `5_random_20x20_worlds_75_obstacles_seed_3`' "$tmp/s0.md" || fail "the summary names no experiment"

ompl_benchmark_statistics "$tmp/s0.log" "$tmp/s1.log" -d "$tmp/all.db" >/dev/null || fail "merge: exit $?"
version=$(dpkg-query -W -f='${Version}' libompl-dev 2>/dev/null | sed 's/[+~-].*//')
python3 - "$tmp/all.db" "$tmp/s0.db" "${version:-}" <<'PY' || fails=$((fails + 1))
import sqlite3, sys
db, shard0, version = sys.argv[1], sys.argv[2], sys.argv[3]
c = sqlite3.connect(db)
bad = []
def expect(what, got, want):
    if got != want:
        bad.append(f"{what}: got {got!r}, expected {want!r}")
name = "5_random_20x20_worlds_75_obstacles_seed_3"
expect("experiments", c.execute("SELECT name, shard, shards, map_set_queries, queries, seed, sampling_seed "
                                "FROM experiments ORDER BY shard").fetchall(),
       [(name, 0, 2, 5, 3, "3", 3), (name, 1, 2, 5, 2, "3", 3)])
expect("name in the shard's own database",
       sqlite3.connect(shard0).execute("SELECT name FROM experiments").fetchall(), [(name,)])
versions = {v for (v,) in c.execute("SELECT version FROM experiments")}
if version:
    expect("version", versions, {"OMPL " + version})
else:
    expect("version looks like OMPL X.Y.Z", all(v.startswith("OMPL ") and v[5:7] != "ve" for v in versions), True)
for planner in ("geometric_RRTConnect", "geometric_GridAStar"):
    rows = c.execute("SELECT runs.query, COUNT(*) FROM runs JOIN plannerConfigs ON plannerConfigs.id = runs.plannerid "
                     "WHERE plannerConfigs.name = ? GROUP BY runs.query ORDER BY runs.query", (planner,)).fetchall()
    expect(planner + " runs per query", rows, [(q, 2) for q in range(5)])
expect("queries of each shard",
       c.execute("SELECT experiments.shard, group_concat(DISTINCT runs.query) FROM runs JOIN experiments ON "
                 "experiments.id = runs.experimentid GROUP BY experiments.shard ORDER BY experiments.shard").fetchall(),
       [(0, "0,2,4"), (1, "1,3")])
expect("planner configurations", c.execute("SELECT COUNT(*) FROM plannerConfigs").fetchone(), (2,))
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
PY

# The same command again: the same sampled paths, run for run.
"$bin" benchmark "${set_args[@]}" --shard 0/2 --output "$tmp/again" >/dev/null 2>&1 || fail "shard 0/2 again: exit $?"
lengths() { python3 -c 'import sqlite3, sys; print([r for r in sqlite3.connect(sys.argv[1]).execute(
  "SELECT plannerid, query, solution_length FROM runs ORDER BY id")])' "$1"; }
[ "$(lengths "$tmp/s0.db")" = "$(lengths "$tmp/again.db")" ] ||
  { fail "the same command gave other paths"; lengths "$tmp/s0.db"; lengths "$tmp/again.db"; }

[ "$fails" -eq 0 ] && echo "shard merge: all checks passed"
exit "$fails"
