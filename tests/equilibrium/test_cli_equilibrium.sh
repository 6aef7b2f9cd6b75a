#!/usr/bin/env bash
# CLI contract of `adem equilibrium`: bad input -> one line on stderr, non-zero exit, no output file;
# good input -> the data files and figures; the diagram runs in well under a few seconds.
# Usage: test_cli_equilibrium.sh path/to/adem
set -u
adem="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0; passed=0

expect_error() {  # expect_error "description" args...   (the output goes to $work/out)
  local what="$1"; shift
  rm -rf "$work/out"
  "$adem" "$@" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  local lines
  lines=$(wc -l <"$work/stderr")
  if [ "$rc" -eq 0 ] || [ "$lines" -ne 1 ] || [ -e "$work/out" ]; then
    echo "FAIL: $what (rc=$rc, stderr lines=$lines)"; cat "$work/stderr"; fail=$((fail+1))
  else
    passed=$((passed+1))
  fi
}

o="$work/out"
expect_error "negative radius in --radii"   equilibrium diagram --radii 1e-6,-1e-6 --out "$o"
expect_error "unknown axis"                 equilibrium diagram --axis furlong --out "$o"
expect_error "no adhesion for the diagram"  equilibrium diagram --work-of-adhesion 0 --out "$o"
expect_error "--radius instead of --radii"  equilibrium diagram --radius 1e-6 --out "$o"
expect_error "bad force range"              equilibrium diagram --force-min 10 --force-max 1 --out "$o"
expect_error "NaN friction"                 equilibrium diagram --friction nan --out "$o"
expect_error "missing --out"                equilibrium diagram
expect_error "theta above 90"               equilibrium point --theta 95 --force 1e-9 --out "$o"
expect_error "negative force"               equilibrium point --theta 30 --force -1 --out "$o"
expect_error "bad lever"                    equilibrium point --theta 30 --force 1e-9 --lever arm --out "$o"
expect_error "bad rolling model"            equilibrium point --theta 30 --force 1e-9 --rolling-model magic --out "$o"
expect_error "direction out of range"       equilibrium point --theta 30 --force 1e-9 --direction 120 --out "$o"
expect_error "bad geometry"                 equilibrium point --theta 30 --force 1e-9 --geometry floppy --out "$o"
expect_error "verify bad min angle"         equilibrium verify --min-angle 0 --out "$o"
expect_error "verify without adhesion"      equilibrium verify --model hertz --out "$o"
expect_error "verify bad mechanism"         equilibrium verify --mechanism twisting --out "$o"
expect_error "verify bad margin"            equilibrium verify --margin 1.5 --out "$o"

# Good input: the diagram's files, fast.
start=$(date +%s%N)
if "$adem" equilibrium diagram --out "$work/d" >"$work/stdout" 2>"$work/stderr"; then
  end=$(date +%s%N)
  ok=1
  for f in equilibrium_lines.csv equilibrium_forces.csv equilibrium.h5 summary.json; do
    [ -s "$work/d/$f" ] || { echo "FAIL: diagram did not write $f"; ok=0; }
  done
  if command -v gnuplot >/dev/null 2>&1; then
    for f in equilibrium_diagram.png equilibrium_diagram.svg equilibrium_schematic.png equilibrium_schematic.svg; do
      [ -s "$work/d/$f" ] || { echo "FAIL: diagram did not make $f"; ok=0; }
    done
  fi
  ls "$work/d" | grep -q '\.tmp\.' && { echo "FAIL: temporary files left"; ok=0; }
  head -1 "$work/d/equilibrium_lines.csv" | grep -q '^force_over_fc,force_n_1um,theta_sliding_deg_1um' \
    || { echo "FAIL: lines CSV header"; ok=0; }
  ms=$(( (end - start) / 1000000 ))
  if [ "$ms" -gt 5000 ]; then echo "FAIL: diagram took $ms ms"; ok=0; fi
  grep -q '"max_rel_disagreement_nlopt_vs_closed_forms"' "$work/d/summary.json" || { echo "FAIL: summary"; ok=0; }
  [ "$ok" -eq 1 ] && passed=$((passed+1)) || fail=$((fail+1))
else
  echo "FAIL: diagram"; cat "$work/stderr"; fail=$((fail+1))
fi

# point: JSON contract.
if "$adem" equilibrium point --theta 30 --force 2e-9 --json --out "$work/p.json" | grep -q '"holds": true' \
   && grep -q '"closest_limit": "rolling"' "$work/p.json" \
   && "$adem" equilibrium point --theta 30 --force 5e-9 --json | grep -q '"holds": false'; then
  passed=$((passed+1))
else
  echo "FAIL: point"; fail=$((fail+1))
fi

# The reading of the rolling yield: with xi_crit = theta_crit R the rolling lines of all sizes coincide in F/F_C (0.02 F_C
# at 90 degrees for each), with one length for every size (the paper's Fig. 10) they shift left as r_p grows
# (4 xi_crit/r_p: 0.2, 0.02, 0.004 F_C for 1, 10, 50 um at 50 nm), and the title says which reading it draws.
if "$adem" equilibrium diagram --out "$work/r1" > "$work/r1.txt" && "$adem" equilibrium diagram --critical-rolling-length 5e-8 \
     --out "$work/r3" > "$work/r3.txt" \
   && [ "$(grep -c 'rolling 0.02 F_C' "$work/r1.txt")" = 3 ] \
   && grep -q 'r_p = 1 µm .*rolling 0.2 F_C' "$work/r3.txt" && grep -q 'r_p = 10 µm .*rolling 0.02 F_C' "$work/r3.txt" \
   && grep -q 'r_p = 50 µm .*rolling 0.004 F_C' "$work/r3.txt" \
   && grep -q 'set title.*θ_{crit} = 0.01 (ξ_{crit} = θ_{crit} R)' "$work/r1/equilibrium_diagram.gp" \
   && grep -q 'set title.*ξ_{crit} = 50 nm, one length for every size' "$work/r3/equilibrium_diagram.gp"; then
  passed=$((passed+1))
else
  echo "FAIL: rolling-yield readings in the diagram"; cat "$work/r1.txt" "$work/r3.txt"; fail=$((fail+1))
fi

# verify: a small run agrees.
if "$adem" equilibrium verify --radius 10e-6 --angles 3 --out "$work/v" >/dev/null && [ -s "$work/v/verification.csv" ] \
   && grep -q '"agree": 12' "$work/v/verification.json"; then
  passed=$((passed+1))
else
  echo "FAIL: verify"; fail=$((fail+1))
fi

echo "$passed passed, $fail failed"
[ "$fail" -eq 0 ]
