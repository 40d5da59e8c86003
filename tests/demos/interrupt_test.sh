#!/usr/bin/env bash
# Interrupted training loses nothing: SIGINT, SIGTERM and SIGKILL at several moments of a real `ompl_dqn
# train`. After each, the last checkpoint loads, no half-written model is left, and --resume ends with
# exactly the weights of an uninterrupted run with the same seed (compared by `ompl_dqn inspect`'s CRC).
set -u
bin="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
crc() { "$bin" inspect "$1" | sed -n 's/^  weights_crc32: //p'; }

episodes=150
tiny=(--map-set paper --episodes $episodes --eval-every 25 --eval-maps 4 --warmup 50 --buffer 2000 --batch 16 --hidden 16,16
      --checkpoint-every 10)
"$bin" train "${tiny[@]}" --output "$tmp/ref.model" >/dev/null 2>&1 || fail "the reference run failed"
want=$(crc "$tmp/ref.model")
[ -n "$want" ] || fail "no CRC for the reference model"

# Delays in seconds after the first log row (fixed, so the test is repeatable; they land at different
# episodes and inside updates, checkpoint writes and evaluations).
n=0
for sig in INT TERM KILL; do
  for delay in 0.0 0.3 0.7 1.1; do
    n=$((n + 1))
    out="$tmp/r$n.model"
    "$bin" train "${tiny[@]}" --output "$out" >/dev/null 2>"$tmp/r$n.err" &
    pid=$!
    for _ in $(seq 300); do [ -s "$out.csv" ] && break; sleep 0.02; done
    sleep "$delay"
    kill -"$sig" "$pid" 2>/dev/null
    wait "$pid"
    rc=$?
    case "$sig:$rc" in
      INT:130 | TERM:130 | KILL:137 | *:0) ;;  # 0: it finished before the signal came
      *) fail "SIG$sig after ${delay}s: exit $rc"; cat "$tmp/r$n.err" ;;
    esac
    # Whatever is on disk is whole: a model is complete or absent, a checkpoint loads (resume checks it).
    if [ -e "$out" ] && ! "$bin" inspect "$out" >/dev/null 2>&1; then fail "SIG$sig after ${delay}s: a broken model"; fi
    # A catchable signal cleans up; SIGKILL may leave a NAME.tmp.PID behind, which never passes for the file.
    if [ "$sig" != KILL ] && ls "$tmp" | grep -q "\.tmp\."; then
      fail "SIG$sig after ${delay}s: a temporary file was left: $(ls "$tmp" | grep '\.tmp\.')"
    fi
    rm -f "$tmp"/*.tmp.*
    if [ -e "$out.ckpt" ]; then
      "$bin" train "${tiny[@]}" --output "$out" --resume >/dev/null 2>"$tmp/r$n.resume.err" ||
        { fail "SIG$sig after ${delay}s: resume failed"; cat "$tmp/r$n.resume.err"; continue; }
    else
      "$bin" train "${tiny[@]}" --output "$out" >/dev/null 2>&1 || fail "SIG$sig after ${delay}s: rerun failed"
    fi
    got=$(crc "$out")
    if [ "$got" = "$want" ]; then
      echo "ok: SIG$sig after ${delay}s (exit $rc): resumed to the same weights ($got)"
    else
      fail "SIG$sig after ${delay}s: resumed weights $got differ from the uninterrupted $want"
    fi
    rows=$(($(wc -l <"$out.csv") - 1))
    [ "$rows" = "$episodes" ] || fail "SIG$sig after ${delay}s: the log has $rows rows, expected $episodes"
  done
done
if [ "$fails" -ne 0 ]; then echo "$fails interrupt checks failed"; exit 1; fi
echo "all interrupt checks passed"
