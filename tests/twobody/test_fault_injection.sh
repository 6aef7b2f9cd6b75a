#!/usr/bin/env bash
# The two-body bed runs the production force pass: the same restitution test passes on the real pass and fails on
# one with a deliberate fault (the reaction on j halved, dem/core/force_pass.cpp under ADEM_FAULT_HALF_REACTION),
# in the sphere–sphere collisions the fault breaks and not in the sphere–plane ones it leaves alone.
# Usage: test_fault_injection.sh FAULTY_TEST_BINARY GOOD_TEST_BINARY
set -u
faulty="$1"
good="$2"
name="non-adhesive restitution equals the requested e within 2% for 0.1-10 m/s"
pass=0
fails=0
check() { if eval "$2"; then pass=$((pass + 1)); else fails=$((fails + 1)); echo "FAIL: $1"; fi; }
out_good=$("$good" "$name" 2>&1); rc_good=$?
out_bad=$("$faulty" "$name" -s 2>&1); rc_bad=$?
check "the real pass passes the restitution test" '[ $rc_good -eq 0 ]'
check "the faulty pass fails it" '[ $rc_bad -ne 0 ]'
check "the failures are restitution checks of sphere-sphere collisions" \
  'echo "$out_bad" | grep -q "sphere-sphere e = .* -> " && echo "$out_bad" | grep -q "WithinRel\|within"'
check "no sphere-plane collision fails (the floor branch has no reaction)" \
  '! echo "$out_bad" | grep -B2 "FAILED" | grep -q "sphere-plane"'
echo "$pass passed, $fails failed"
[ "$fails" -eq 0 ]
