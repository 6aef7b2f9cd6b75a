#!/usr/bin/env bash
# adem figure contracts on tiny stand-in plans (tests/cli/figure-plans): every figure writes its CSV data and
# its gnuplot script (and a PNG when gnuplot is installed), the tables have one row per case, the index lists
# every figure, a rerun reuses the runs, and a bad name is one error line. Usage: test_figure.sh adem plans_dir
set -u
adem="$1"
plans="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
ko() { fail=$((fail + 1)); echo "FAIL: $*"; }
"$adem" figure all --plans "$plans" --out "$work/f" > "$work/log" 2>&1 || ko "figure all failed: $(tail -3 "$work/log")"
for f in structure/structure_a.csv structure/network_a.csv phi-u-omega/phi_u_omega.csv phi-ad/phi_ad.csv \
         phi-ad/phi_ad_fit.json z-ad/z_ad.csv z-distribution/z_distribution.csv table3/table3.csv table3/table3.md \
         gr/gr.csv signed-forces/signed_forces.csv unsigned-forces/force_tail_fits.csv table1/table1.csv \
         equilibrium/equilibrium_lines.csv profiles/profiles.csv profiles/profile_readings.csv figures.json; do
  [ -s "$work/f/$f" ] && ok || ko "missing $f"
done
for g in structure/structure.gp phi-u-omega/phi_u_omega.gp phi-ad/phi_ad.gp z-ad/z_ad.gp table3/table3.gp; do
  [ -s "$work/f/$g" ] && ok || ko "missing $g"
done
if command -v gnuplot > /dev/null; then
  n=$(ls "$work"/f/*/*.png 2> /dev/null | wc -l)
  [ "$n" -ge 12 ] && ok || ko "only $n PNG figures"
fi
[ "$(($(wc -l < "$work/f/table3/table3.csv") - 1))" = 7 ] && ok || ko "table3.csv does not have 7 cases"
grep -q '^a,48,2,' "$work/f/table3/table3.csv" && ok || ko "table3 case a: Ad 48 over 2 seeds expected: $(grep '^a,' "$work/f/table3/table3.csv")"
[ "$(($(wc -l < "$work/f/phi-ad/phi_ad.csv") - 1))" = 10 ] && ok || ko "phi(Ad) should have the 8 + 2 runs"
# Z(Ad): the paper's fit (Ad >= 1: the 8 grid runs and 2 strong-adhesion runs, all above 1) and the one below the
# paper's asymptote (1 <= Ad <= 20: r5's Ad 17.8, 9.6, 6.4).
{ grep -q '^  "points": 10,' "$work/f/z-ad/z_ad_fit.json" && grep -q '^    "points": 3,' "$work/f/z-ad/z_ad_fit.json"; } \
  && ok || ko "z_ad_fit.json: expected 10 and 3 points: $(cat "$work/f/z-ad/z_ad_fit.json")"
"$adem" figure table3 --plans "$plans" --out "$work/f" > "$work/log2" 2>&1
grep -q "14 already finished, 0 to run" "$work/log2" && ok || ko "rerun did not reuse the runs: $(grep plan "$work/log2")"
# One figure made again into the folder of `figure all` replaces its own entry of the index and keeps the others.
[ "$(grep -c '"figure":' "$work/f/figures.json")" = "$("$adem" figure --list | wc -l)" ] && ok \
  || ko "figure table3 into a figure-all folder dropped index entries: $(grep '"figure":' "$work/f/figures.json")"
# --min-ad: the cases below it are left out (stand-in Table 3: d, e, g have Ad < 11), the note says so, and the
# plan's whole-plan summary table is not written for the subset.
"$adem" figure table3 --min-ad 11 --plans "$plans" --out "$work/m" > "$work/log3" 2>&1 || ko "--min-ad run failed: $(tail -3 "$work/log3")"
[ "$(($(wc -l < "$work/m/table3/table3.csv") - 1))" = 4 ] && ok || ko "--min-ad 11: table3.csv should have a, b, c, f: $(cut -d, -f1 "$work/m/table3/table3.csv" | tr '\n' ' ')"
grep -q "6 of 14 cases below Ad = 11 left out" "$work/log3" && ok || ko "--min-ad note missing: $(grep note "$work/log3")"
[ ! -e "$work/m/runs/table3/summary.csv" ] && ok || ko "--min-ad wrote the whole-plan summary for a subset"
grep -q '"min_ad": 11' "$work/m/figures.json" && ok || ko "figures.json does not record min_ad"
# --min-ad 40 over every figure, reusing the runs: φ(U0, ω) keeps r1's Ad 48, 133, 89 (a left-out case between
# kept ones: cases are looked up by plan index, not by position in the subset).
"$adem" figure all --min-ad 40 --plans "$plans" --out "$work/f" > "$work/log4" 2>&1 || ko "figure all --min-ad 40 failed: $(tail -3 "$work/log4")"
[ "$(($(wc -l < "$work/f/phi-u-omega/phi_u_omega.csv") - 1))" = 3 ] && ok || ko "--min-ad 40: phi_u_omega.csv should have 3 runs: $(cat "$work/f/phi-u-omega/phi_u_omega.csv")"
grep -q "5 of 8 cases below Ad = 40 left out" "$work/log4" && ok || ko "--min-ad 40 note missing: $(grep note "$work/log4")"
grep -q "5 of 8 cases below Ad = 40 left out" "$work/f/figures.json" && ok || ko "--min-ad 40 note not in the index"
# The binary deleted (or rebuilt) while a figure run is going: every case and the equilibrium diagram still run
# on the binary that started (spawned through /proc/self/exe), not on whatever is at the path now.
cp "$adem" "$work/adem-copy"
"$work/adem-copy" figure all --jobs 1 --plans "$plans" --out "$work/d" > "$work/log5" 2>&1 &
runner=$!
for _ in $(seq 200); do [ -d "$work/d/runs" ] && break; sleep 0.05; done
rm -f "$work/adem-copy"
wait "$runner" && [ -s "$work/d/figures.json" ] && [ -s "$work/d/equilibrium/equilibrium_lines.csv" ] && ok \
  || ko "figure run with its binary deleted: $(tail -2 "$work/log5")"
if "$adem" figure table3 --min-ad -1 --plans "$plans" --out "$work/n" > /dev/null 2> "$work/err"; then ko "--min-ad -1 accepted"
else [ "$(wc -l < "$work/err")" = 1 ] && grep -q "min-ad" "$work/err" && [ ! -e "$work/n" ] && ok || ko "bad --min-ad: $(cat "$work/err")"; fi
if "$adem" figure nonsense --plans "$plans" --out "$work/g" > /dev/null 2> "$work/err"; then ko "unknown figure accepted"
else [ "$(wc -l < "$work/err")" = 1 ] && [ ! -e "$work/g" ] && ok || ko "bad name: $(cat "$work/err")"; fi
# Every plot script re-runs as it is: no absolute path in it, and plain `gnuplot NAME.gp` in its own folder
# re-makes its PNG there (docs/formats.md).
abs_paths=$(grep -l -E "(plot|, |for \[[^]]*\]) *['\"]/|output *['\"]/" "$work"/f/*/*.gp 2> /dev/null)
[ -z "$abs_paths" ] && ok || ko "absolute paths in $abs_paths"
if command -v gnuplot > /dev/null; then
  for gp in "$work"/f/*/*.gp; do
    png="${gp%.gp}.png"
    rm -f "$png"
    (cd "$(dirname "$gp")" && gnuplot "$(basename "$gp")" > /dev/null 2>&1) && [ -s "$png" ] && ok \
      || ko "gnuplot $(basename "$gp") in its folder did not re-make $(basename "$png")"
  done
fi
# The figures say which reading and protocol made them.
grep -q "φ, Z: the surface reading" "$work/log" && grep -q '"reading": "surface"' "$work/f/figures.json" && ok \
  || ko "the reading is not announced"
# The profile: announced, recorded in the index, and under it the stand-in Table 3 ran at theta_crit = 0.02.
grep -q "^profile: stand-in (.*paper-profile.toml): rolling-particle-radius" "$work/log" && ok || ko "the profile is not announced: $(grep profile "$work/log")"
grep -q '"rolling-particle-radius"' "$work/f/figures.json" && ok || ko "figures.json does not record the profile"
grep -q 'critical_rolling_angle = 0.02' "$work/f/runs/table3/cases/0000/case.toml" && ok || ko "table3 did not run under the profile"
# Fig. 10 under a fixed rolling length: one rolling line per size (the paper's Fig. 10), and the figure says so;
# under the profile's theta_crit r_p one line for every size.
printf '[profile]\nreadings = ["rolling-length-50nm"]\n' > "$work/length.toml"
"$adem" figure equilibrium --profile "$work/length.toml" --plans "$plans" --out "$work/e" > "$work/log6" 2>&1 || ko "figure equilibrium --profile failed: $(tail -2 "$work/log6")"
grep -q "one rolling line per size" "$work/log6" && grep -q "one rolling line for every size" "$work/log" && ok \
  || ko "the equilibrium figure does not say which rolling lines it draws: $(grep rolling "$work/log6" "$work/log")"
grep -q "5e-08" "$work/e/equilibrium/summary.json" && ok || ko "the diagram did not take the profile's material"
# The rolling limit at 90 deg per size (the diagram's log): three values under the fixed length, one under theta R.
rolls() { grep -o "rolling [0-9.e+-]* F_C" "$1" | sort -u | wc -l; }
[ "$(rolls "$work/e/equilibrium/equilibrium.log")" = 3 ] && [ "$(rolls "$work/f/equilibrium/equilibrium.log")" = 1 ] && ok \
  || ko "rolling limits per size: $(grep -o 'rolling [0-9.e+-]* F_C' "$work/e/equilibrium/equilibrium.log" "$work/f/equilibrium/equilibrium.log")"
# Bad profiles and sets: one error line naming the key (and the allowed names), nothing written.
printf '[profile]\nreadings = ["rolling-diameter"]\n' > "$work/unknown.toml"
printf '[scene]\n"material.rolling_stifness" = 1\n' > "$work/badkey.toml"
for bad in "--profile $work/unknown.toml:profile.readings: unknown reading 'rolling-diameter' (one of: rolling-reduced-radius" \
           "--profile $work/badkey.toml:material.rolling_stifness" "--profile $work/absent.toml:profile: cannot read" \
           "--set material.restitution=2:material.restitution"; do
  opt="${bad%%:*}"; want="${bad#*:}"
  rm -rf "$work/b"
  if "$adem" figure table3 $opt --plans "$plans" --out "$work/b" > /dev/null 2> "$work/err"; then ko "$opt accepted"
  else [ "$(wc -l < "$work/err")" = 1 ] && grep -qF "$want" "$work/err" && [ ! -e "$work/b" ] && ok || ko "$opt: $(cat "$work/err")"; fi
done
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
