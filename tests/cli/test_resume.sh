#!/usr/bin/env bash
# kill -9 during a deposition, then --resume: the same packing as an uninterrupted run (bit-identical final
# state, compared through summary.json's state_digest); a resume with another scene is refused with the key named.
# Usage: test_resume.sh path/to/adem
set -u
adem="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene=(--set deposition.count=700 --set run.seed=11 --set run.checkpoint_interval=0.2)
"$adem" deposit "${scene[@]}" --out "$work/full" --quiet || { echo "FAIL: uninterrupted run"; exit 1; }
"$adem" deposit "${scene[@]}" --out "$work/killed" --quiet &
pid=$!
for _ in $(seq 1 100); do  # wait for the first checkpoints, then kill hard
  sleep 0.1
  [ -f "$work/killed/checkpoint.bin" ] && break
done
sleep 0.5
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
if [ -f "$work/killed/summary.json" ]; then echo "0 passed, 1 failed"; echo "FAIL: the run finished before the kill; nothing tested"; exit 1; fi
[ -f "$work/killed/checkpoint.bin" ] || { echo "0 passed, 1 failed"; echo "FAIL: no checkpoint written"; exit 1; }
[ -e "$work/killed/packing.h5" ] && { echo "0 passed, 1 failed"; echo "FAIL: a killed run left a packing"; exit 1; }
# A resume with another scene is refused, naming the key that differs (and leaves the checkpoint).
"$adem" deposit "${scene[@]}" --set material.restitution=0.6 --out "$work/killed" --resume --quiet 2>"$work/other.err"
rc=$?
if [ "$rc" -ne 2 ] || ! grep -q "material.restitution = 0.5 there, 0.6 here" "$work/other.err" ||
   [ ! -f "$work/killed/checkpoint.bin" ]; then
  echo "0 passed, 1 failed"; echo "FAIL: resume with another scene (rc=$rc): $(cat "$work/other.err")"; exit 1
fi
"$adem" deposit "${scene[@]}" --out "$work/killed" --resume --quiet || { echo "0 passed, 1 failed"; echo "FAIL: resume"; exit 1; }
a=$(grep '"state_digest"' "$work/full/summary.json")
b=$(grep '"state_digest"' "$work/killed/summary.json")
if [ -n "$a" ] && [ "$a" = "$b" ] && [ ! -e "$work/killed/checkpoint.bin" ]; then
  echo "1 passed, 0 failed"
else
  echo "0 passed, 1 failed"; echo "FAIL: resumed state $b differs from $a"; exit 1
fi
