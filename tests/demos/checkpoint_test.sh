#!/usr/bin/env bash
# A crafted checkpoint never crashes --resume: each of tests/fuzz/regressions/checkpoint (an action 0xff or
# 8 in the replay buffer, huge or negative counts) is refused with one line naming the checkpoint, exit 1;
# the untouched corpus checkpoint resumes.
set -u
bin="$1"
inputs="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
# The options the corpus checkpoint was written with (tests/fuzz/fuzz_checkpoint.cpp).
opts=(--map-set paper --episodes 4 --hidden 8 --buffer 64 --batch 8 --warmup 8 --radius 1 --eval-every 0 --size 5
      --max-obstacles 3 --output "$tmp/c.model")
for f in "$inputs"/regressions/checkpoint/*.ckpt; do
  cp "$f" "$tmp/c.model.ckpt"
  "$bin" train "${opts[@]}" --resume >/dev/null 2>"$tmp/err"
  rc=$?
  if grep -q "written by a run with other options" "$tmp/err"; then
    # The inputs predate an options or format change: they stop at the fingerprint, not at their field.
    echo "FAIL: $(basename "$f") is stale (regenerate with tests/fuzz/make_checkpoint_inputs.py): $(cat "$tmp/err")"
    fails=$((fails + 1))
  elif [ "$rc" != 1 ] || [ "$(wc -l <"$tmp/err")" != 1 ] || ! grep -q "c.model.ckpt: " "$tmp/err"; then
    echo "FAIL: $(basename "$f"): exit $rc, expected 1 with one line naming the checkpoint:"; cat "$tmp/err"
    fails=$((fails + 1))
  else
    echo "ok: $(basename "$f"): $(cat "$tmp/err")"
  fi
  [ -e "$tmp/c.model" ] && { echo "FAIL: $(basename "$f"): a model was written"; fails=$((fails + 1)); }
done
cp "$inputs"/corpus/checkpoint/tiny.ckpt "$tmp/c.model.ckpt"
"$bin" train "${opts[@]}" --resume >/dev/null 2>&1 || { echo "FAIL: the corpus checkpoint does not resume"; fails=$((fails + 1)); }
if [ "$fails" -ne 0 ]; then echo "$fails checkpoint checks failed"; exit 1; fi
echo "all checkpoint checks passed"
