#!/usr/bin/env bash
# adem calibrate --sensitivity contracts on a hand-made one-factor-at-a-time sweep (two seeds per point, rows in a
# plan's order: the E series at e = 0.5 first, then the e series at E = 1e8 Pa without its reference point):
# the table's mean +- sample sd, every plotted series in ascending x (the reference point sorted into the e
# series, not drawn first), one error line and no output for a bad reference; --verify runs the scenes of
# table3.toml. Usage: test_calibrate.sh adem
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

# --verify deposits the held-out cases in the scenes of validation/plans/table3.toml (the plan of adem figure
# table3): seven cases, d at r_p = 5 um and 1 m/s, e at 50 um and 0.5 m/s, f and g at 50 um (N = 3: seconds).
grid="$work/grid.csv"  # a 3 x 3 (E, e) grid (the quadratic surrogate needs the cross term)
{
  echo "material.youngs_modulus,material.restitution,seed,volume_fraction,coordination_number"
  for u in 7 8 9; do for e in 0.3 0.5 0.7; do
    awk -v u=$u -v e=$e 'BEGIN { printf "1e%d,%s,1,%.4f,%.4f\n", u, e, 0.1 + 0.01 * u + 0.02 * e, 2.0 + 0.05 * u - 0.1 * e }'
  done; done
} > "$grid"
"$adem" calibrate --sweep "$grid" --verify --count 3 --seeds 1 --out "$work/verify" > "$work/verify.log" 2>&1 \
  || ko "calibrate --verify failed: $(tail -3 "$work/verify.log")"
[ "$(grep -cE '^  [a-g] ' "$work/verify.log")" = 7 ] && ok || ko "expected 7 verified cases: $(cat "$work/verify.log")"
grep -qE '^  d +Table 3 d +2\.4 +5 +1\.000 ' "$work/verify.log" && grep -qE '^  e +Table 3 e +0\.96 +50 +0\.500 ' "$work/verify.log" \
  && ok || ko "d and e are not table3.toml's scenes: $(grep -E '^  [de] ' "$work/verify.log")"
[ -f "$work/verify/verify/g-seed1/summary.json" ] && [ -f "$work/verify/calibration.json" ] && ok \
  || ko "missing verify/g-seed1/summary.json or calibration.json"
# --cases runs only those; an unknown case is one error line naming --cases, nothing written.
"$adem" calibrate --sweep "$grid" --verify --cases b,e --count 3 --seeds 1 --out "$work/two" > "$work/two.log" 2>&1 \
  || ko "calibrate --verify --cases b,e failed: $(tail -3 "$work/two.log")"
[ "$(grep -cE '^  [a-g] ' "$work/two.log")" = 2 ] && grep -qE '^  e ' "$work/two.log" && ok \
  || ko "--cases b,e did not run exactly b and e: $(cat "$work/two.log")"
if "$adem" calibrate --sweep "$grid" --verify --cases b,h --out "$work/badcase" > /dev/null 2> "$work/badcase.err"; then
  ko "--cases h was accepted"
else
  [ "$(wc -l < "$work/badcase.err")" = 1 ] && grep -q -- "--cases" "$work/badcase.err" && [ ! -e "$work/badcase" ] && ok \
    || ko "unknown case: $(cat "$work/badcase.err")"
fi
# A missing plan folder: one error line, nothing written.
if "$adem" calibrate --sweep "$grid" --verify --plans "$work/none" --out "$work/noplans" > /dev/null 2> "$work/noplans.err"; then
  ko "--plans without table3.toml was accepted"
else
  [ "$(wc -l < "$work/noplans.err")" = 1 ] && grep -q -- "--plans" "$work/noplans.err" && [ ! -e "$work/noplans" ] && ok \
    || ko "missing plans: $(cat "$work/noplans.err")"
fi

# Discrete choices: a sweep over two readings (the grid above under rolling-reduced-radius, where the target
# phi = 0.155, Z = 2.24 lies outside the surrogate's range, and shifted by -0.04 in phi and -0.1 in Z under
# rolling-particle-radius, where it lies inside): one calibration each, the reachable reading best, and --verify
# runs under it.
choice="$work/choices.csv"
{
  echo "material.youngs_modulus,material.restitution,seed,reading,volume_fraction,coordination_number"
  for u in 7 8 9; do for e in 0.3 0.5 0.7; do
    awk -v u=$u -v e=$e 'BEGIN { p = 0.1 + 0.01 * u + 0.02 * e; z = 2.0 + 0.05 * u - 0.1 * e;
      printf "1e%d,%s,1,rolling-reduced-radius,%.4f,%.4f\n", u, e, p, z;
      printf "1e%d,%s,1,rolling-particle-radius,%.4f,%.4f\n", u, e, p - 0.04, z - 0.1 }'
  done; done
} > "$choice"
"$adem" calibrate --sweep "$choice" --verify --cases b --count 3 --seeds 1 --out "$work/choice" > "$work/choice.log" 2>&1 \
  || ko "calibrate over readings failed: $(tail -3 "$work/choice.log")"
grep -q "^best reading rolling-particle-radius" "$work/choice.log" && [ "$(grep -c '^  rolling-' "$work/choice.log")" = 2 ] && ok \
  || ko "the reachable reading is not the best: $(cat "$work/choice.log")"
grep -q '"reading": "rolling-particle-radius"' "$work/choice/calibration.json" && grep -q '"choices"' "$work/choice/calibration.json" \
  && ok || ko "calibration.json does not record the choices"
grep -q '"critical_rolling_angle": 0.02' "$work/choice/verify/b-seed1/summary.json" && ok \
  || ko "--verify did not run under the best reading: $(grep -o '"critical_rolling_angle": [0-9.e-]*' "$work/choice/verify/b-seed1/summary.json")"
"$adem" calibrate --sweep "$choice" --readings rolling-reduced-radius --out "$work/one" > "$work/one.log" 2>&1 \
  && grep -q "^best reading rolling-reduced-radius" "$work/one.log" && [ "$(grep -c '^  rolling-' "$work/one.log")" = 1 ] && ok \
  || ko "--readings did not restrict the choice: $(cat "$work/one.log")"
# Bad choices: one error line naming --readings (and the allowed names), nothing written.
for bad in "$choice:rolling-diameter:unknown reading 'rolling-diameter' (one of: rolling-reduced-radius" \
           "$choice:rolling-length-5nm:no run of the sweep is under reading 'rolling-length-5nm' (it has: rolling-reduced-radius, rolling-particle-radius)" \
           "$grid:rolling-reduced-radius:the sweep has no reading column"; do
  file="${bad%%:*}"; rest="${bad#*:}"; name="${rest%%:*}"; want="${rest#*:}"
  rm -rf "$work/badr"
  if "$adem" calibrate --sweep "$file" --readings "$name" --out "$work/badr" > /dev/null 2> "$work/badr.err"; then ko "--readings $name accepted"
  else [ "$(wc -l < "$work/badr.err")" = 1 ] && grep -q -- "--readings" "$work/badr.err" && grep -qF "$want" "$work/badr.err" \
       && [ ! -e "$work/badr" ] && ok || ko "--readings $name: $(cat "$work/badr.err")"; fi
done
# A joint calibration over two cases (--labels a,c against Table 3's a: 0.155 / 2.24 and c: 0.372 / 3.18): the
# synthetic a and c meet their targets at one (E, e) = (10^8.15 Pa, 0.675), which the joint fit finds.
joint="$work/joint.csv"
{
  echo "label,material.youngs_modulus,material.restitution,seed,volume_fraction,coordination_number"
  for u in 7 8 9; do for e in 0.3 0.5 0.7; do
    awk -v u=$u -v e=$e 'BEGIN { p = 0.1 + 0.01 * u + 0.02 * e; z = 2.0 + 0.05 * u - 0.1 * e;
      printf "a,1e%d,%s,1,%.4f,%.4f\n", u, e, p - 0.04, z - 0.1; printf "c,1e%d,%s,1,%.4f,%.4f\n", u, e, p + 0.177, z + 0.84 }'
  done; done
} > "$joint"
"$adem" calibrate --sweep "$joint" --labels a,c --out "$work/joint" > "$work/joint.log" 2>&1 \
  && grep -q "^joint        2 cases, one (E, e): E = 1.413e+08 Pa, e = 0.6750" "$work/joint.log" \
  && grep -q "^  case c    target phi = 0.3720, Z = 3.1800 -> phi = 0.3720, Z = 3.1800" "$work/joint.log" \
  && grep -q '"joint"' "$work/joint/calibration.json" && ok || ko "joint calibration: $(cat "$work/joint.log")"
for bad in "--labels a,h:'h' is not a case of Table 3" "--labels a,d:no run of case 'd'" "--labels a --label a:exclude each other"; do
  opt="${bad%%:*}"; want="${bad#*:}"
  rm -rf "$work/badl"
  if "$adem" calibrate --sweep "$joint" $opt --out "$work/badl" > /dev/null 2> "$work/badl.err"; then ko "$opt accepted"
  else [ "$(wc -l < "$work/badl.err")" = 1 ] && grep -qF -- "$want" "$work/badl.err" && [ ! -e "$work/badl" ] && ok \
       || ko "$opt: $(cat "$work/badl.err")"; fi
done

echo "calibrate contracts: $pass passed, $fail failed"
[ "$fail" = 0 ]
