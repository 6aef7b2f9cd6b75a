#!/usr/bin/env bash
# adem calibrate --sensitivity contracts on a hand-made one-factor-at-a-time sweep (two seeds per point, rows in a
# plan's order: the E series at e = 0.5 first, then the e series at E = 1e8 Pa without its reference point):
# the table's mean +- sample sd, every plotted series in ascending x (the reference point sorted into the e
# series, not drawn first), one error line and no output for a bad reference. Usage: test_calibrate.sh adem
set -u
adem="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
ko() { fail=$((fail + 1)); echo "FAIL: $*"; }

sweep="$work/summary.csv"
{
  echo "label,material.youngs_modulus,material.restitution,seed,volume_fraction,coordination_number"
  for l in x y; do
    for E in 1e7 1e8 1e9 1e10; do
      echo "$l,$E,0.5,1,0.20,3.0"
      echo "$l,$E,0.5,2,0.22,3.2"
    done
    for e in 0.3 0.7 0.9; do
      echo "$l,1e8,$e,1,0.30,4.0"
      echo "$l,1e8,$e,2,0.30,4.0"
    done
  done
} > "$sweep"

"$adem" calibrate --sweep "$sweep" --sensitivity --out "$work/out" > "$work/run.log" 2>&1 \
  || ko "calibrate --sensitivity failed: $(tail -3 "$work/run.log")"
# 14 points (7 per label); the E series' point of (0.20, 0.22) and (3.0, 3.2): mean 0.21, 3.1, sd 0.01 sqrt 2.
rows=$(grep -c '^| [xy] |' "$work/out/sensitivity.md")
[ "$rows" = 14 ] && ok || ko "expected 14 table rows, got $rows"
grep -q '^| x | 1e+10 | 0.50 | 2 | 0.2100 +- 0.0141 | 3.100 +- 0.141 |$' "$work/out/sensitivity.md" && ok \
  || ko "wrong mean +- sd row: $(grep '1e+10' "$work/out/sensitivity.md" | head -1)"
[ "$(grep -c . "$work/out/sensitivity.csv")" = 15 ] && ok || ko "sensitivity.csv is not a header and 14 rows"
# Each block of a .dat (one per label) in ascending x, with 4 points.
for f in sensitivity_E.dat sensitivity_e.dat; do
  awk '/^#/ { if (n && n != 4) bad = 1; n = 0; last = ""; next }
       NF == 5 { if (last != "" && $1 + 0 <= last + 0) bad = 1; last = $1; n++ }
       END { if (n != 4) bad = 1; exit bad }' "$work/out/$f" && ok || ko "$f is not in ascending x: $(tr '\n' '|' < "$work/out/$f")"
done
[ "$(grep -c '^#' "$work/out/sensitivity_e.dat")" = 2 ] && ok || ko "sensitivity_e.dat: expected one block per label"
# The e series of x: 0.3, 0.5 (the E series' reference point, mean 0.21), 0.7, 0.9.
[ "$(awk '/^# x/ { b = 1; next } /^#/ { b = 0 } b && NF == 5 { printf "%s:%s ", $1, $2 }' "$work/out/sensitivity_e.dat")" \
  = "0.3:0.3 0.5:0.21 0.7:0.3 0.9:0.3 " ] && ok || ko "wrong e series: $(cat "$work/out/sensitivity_e.dat")"

# A bad reference: one error line naming the key, non-zero, no output folder.
if "$adem" calibrate --sweep "$sweep" --sensitivity --reference-restitution 1.5 --out "$work/bad" \
  > /dev/null 2> "$work/bad.err"; then
  ko "--reference-restitution 1.5 was accepted"
else
  [ "$(wc -l < "$work/bad.err")" = 1 ] && grep -q "reference-restitution" "$work/bad.err" && [ ! -e "$work/bad" ] && ok \
    || ko "bad reference: $(cat "$work/bad.err")"
fi

echo "calibrate contracts: $pass passed, $fail failed"
[ "$fail" = 0 ]
