#!/usr/bin/env bash
# adem analyze contract: good input → analysis.json + CSV tables (+ PNGs); bad input → exactly one line on
# stderr, exit code 2 and no output at all (not even a partial directory).
# Usage: test_analyze_cli.sh path/to/adem path/to/tests/analysis/data
set -u
adem="$1"
data="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0; passed=0
dump="$data/lammps_deposit_n200.dump"

ok() { passed=$((passed+1)); }
bad() { echo "FAIL: $*"; fail=$((fail+1)); }

expect_error() {  # expect_error "description" "expected text in the message" args...
  local what="$1" text="$2"; shift 2
  local out="$work/err_out"
  rm -rf "$out"
  "$adem" analyze "$@" --no-plots --out "$out" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  local lines
  lines=$(wc -l <"$work/stderr")
  if [ "$rc" -ne 2 ] || [ "$lines" -ne 1 ] || [ -e "$out" ] || ! grep -q -- "$text" "$work/stderr"; then
    bad "$what (rc=$rc, stderr lines=$lines, output exists: $([ -e "$out" ] && echo yes || echo no))"; cat "$work/stderr"
  else
    ok
  fi
}

# Inputs.
printf '' >"$work/empty.csv"
printf '# box: 2e-5, 2e-5\nx,y,radius\n1e-6,1e-6,1e-6\n' >"$work/nocol.csv"
printf '# box: 2e-5, 2e-5\nx,y,z,radius\n1e-6,nan,1e-6,1e-6\n' >"$work/nan.csv"
printf 'x,y,z,radius\n1e-6,1e-6,1e-6,1e-6\n5e-6,5e-6,1e-6,1e-6\n' >"$work/nobox.csv"
printf 'ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp ff\n0 1e-5\n0 1e-5\n0 1e-4\nITEM: ATOMS id x y z\n1 5e-6 5e-6 1e-6\n' >"$work/norad.dump"
printf '{"volume_fraction": 0.3, "coordination_number": 3.0}\n' >"$work/noad.json"

expect_error "empty file"                "empty file"            "$work/empty.csv"
expect_error "missing column"            "missing column"        "$work/nocol.csv"
expect_error "missing radius (LAMMPS)"   "radius (or diameter)"  "$work/norad.dump"
expect_error "NaN"                       "not a finite number"   "$work/nan.csv"
expect_error "no box"                    "--box"                 "$work/nobox.csv"
expect_error "wrong box (unit mix-up)"   "--box: wrong box"      "$dump" --box 2e-6,2e-6
expect_error "malformed box"             "--box"                 "$work/nobox.csv" --box 1,2,3
expect_error "missing file"              "no such file"          "$work/none.csv"
mkdir -p "$work/run-folder" && touch "$work/run-folder/packing.h5"
expect_error "a folder for a file"       "is a folder, not a packing (or summary.json) file (it holds packing.h5)" "$work/run-folder"
expect_error "unknown format"            "--format"              "$dump" --format pdb
expect_error "wrong forced format"       "missing column"        "$dump" --format csv
expect_error "bad fit range"             "--fit-range"           "$dump" --fit-range small=2,1
expect_error "bad fit-range kind"        "--fit-range"           "$dump" --fit-range middle=0,1
expect_error "bad slab"                  "--slab"                "$dump" --slab 0.8,0.3
expect_error "bad contact tolerance"     "--contact-tolerance"   "$dump" --contact-tolerance -1
expect_error "bad phi-rcp"               "--phi-rcp"             "$dump" --phi-rcp high
expect_error "summary without Ad"        "no adhesion parameter" "$work/noad.json"
expect_error "unknown phi reading"       "--phi-reading: must be one of top, surface, equivalent, bulk" "$dump" --phi-reading nope
expect_error "zero profile bin"          "--profile-bin: must be in (0, 1]" "$dump" --profile-bin 0
expect_error "NaN profile bin"           "--profile-bin"         "$dump" --profile-bin nan
expect_error "bad plateau tolerance"     "--plateau-tolerance"   "$dump" --plateau-tolerance 1
# The fixture is 5.4 d thick: no 2-d plateau above the 3-d floor zone, so no bulk reading (but an analysis).
expect_error "bulk reading, thin packing" "--phi-reading: .*needs a bulk plateau and this packing has none" "$dump" --phi-reading bulk
expect_error "equivalent, thin packing"  "--phi-reading"         "$dump" --phi-reading equivalent
expect_error "one bad file among good"   "not a finite number"   "$dump" "$work/nan.csv"

# Good input: the LAMMPS dump, table on stdout, files written.
if "$adem" analyze "$dump" --out "$work/a" >"$work/stdout" 2>"$work/stderr" \
   && grep -q "volume fraction phi" "$work/stdout" && grep -q "coordination Z" "$work/stdout" \
   && [ -s "$work/a/analysis.json" ] && [ -s "$work/a/pz.csv" ] && [ -s "$work/a/gr.csv" ] \
   && grep -q '"volume_fraction"' "$work/a/analysis.json" && [ ! -s "$work/stderr" ]; then ok; else
  bad "LAMMPS dump analysis"; cat "$work/stderr"; fi
# The profiles and readings: profile.csv, the readings in the table (bulk unavailable here) and in the JSON.
if [ -s "$work/a/profile.csv" ] && head -1 "$work/a/profile.csv" | grep -q '^z_m,z_over_d,z_over_h,' \
   && grep -q "phi readings" "$work/stdout" && grep -q "bulk .*unavailable: no bulk plateau" "$work/stdout" \
   && grep -q '"readings"' "$work/a/analysis.json" && grep -q '"phi_reading": "top"' "$work/a/analysis.json"; then ok; else
  bad "profile and readings outputs"; fi
if command -v gnuplot >/dev/null 2>&1; then
  if [ -s "$work/a/pz.png" ] && [ -s "$work/a/gr.png" ] && [ -s "$work/a/profile.png" ]; then ok; else bad "PNG plots"; fi
  # Every script names its data relative to its folder (no absolute data path after a plot command; the titles
  # carry the input file as the user named it): re-runnable there as it stands.
  for gp in "$work"/a/*.gp; do
    png="${gp%.gp}.png"
    if (cd "$work/a" && rm -f "$png" && gnuplot "$(basename "$gp")" 2>/dev/null) && [ -s "$png" ] &&
       ! grep -q -E "(plot|, |for \[[^]]*\]) *['\"]/" "$gp"; then ok; else bad "gnuplot $(basename "$gp") in its folder"; fi
  done
fi
# A simple cubic slab, 4 x 4 x 8 spheres of d = 1 um: a bulk plateau [3 d, 8 d] with phi = pi/6.
awk 'BEGIN { print "# box: 4e-6, 4e-6"; print "x,y,z,radius";
             for (k = 0; k < 8; k++) for (j = 0; j < 4; j++) for (i = 0; i < 4; i++)
               printf "%.17g,%.17g,%.17g,5e-7\n", (i + 0.5) * 1e-6, (j + 0.5) * 1e-6, 5e-7 + k * 1e-6 }' >"$work/lattice.csv"
if "$adem" analyze "$work/lattice.csv" --phi-reading bulk --no-plots --out "$work/l" >"$work/stdout" \
   && grep -q '"phi_reading": "bulk"' "$work/l/analysis.json" && grep -q "0.52360 (bulk reading" "$work/stdout"; then ok; else
  bad "bulk reading of a lattice"; cat "$work/stdout"; fi
# Several packings: each its own profile files.
if "$adem" analyze "$dump" "$work/lattice.csv" --out "$work/m" >/dev/null \
   && [ -s "$work/m/lammps_deposit_n200/profile.csv" ] && [ -s "$work/m/lattice/profile.csv" ]; then ok; else
  bad "profiles of several packings"; ls -R "$work/m"; fi
# --json prints the same document.
if "$adem" analyze "$dump" --json --no-plots --out "$work/b" | grep -q '"coordination_number"'; then ok; else bad "--json"; fi
# --fit-range takes one value per use: a file after it stays a file.
if "$adem" analyze --fit-range small=0,1 "$dump" --fit-range large=1,inf --no-plots --out "$work/f" >/dev/null \
   && [ -s "$work/f/analysis.json" ]; then ok; else bad "--fit-range before the file"; fi
# A CSV with the box on the command line.
printf 'x,y,z,radius\n1e-6,1e-6,1e-6,1e-6\n3e-6,1e-6,1e-6,1e-6\n' >"$work/two.csv"
if "$adem" analyze "$work/two.csv" --box 2e-5,2e-5 --no-plots --out "$work/c" >/dev/null && [ -s "$work/c/analysis.json" ]; then ok; else
  bad "CSV with --box"; fi
# Run summaries → the ensemble fits.
for k in 0 1 2 3 4 5; do
  ad=$(awk -v k=$k 'BEGIN { print 10^(-1.5 + 0.5*k) }')
  phi=$(awk -v a="$ad" 'BEGIN { print 0.64 - 0.134*a^0.513 + 0.002*((k*7)%5 - 2) }' k=$k)
  z=$(awk -v a="$ad" 'BEGIN { print 3.915 - 1.113*log(a)/log(10) }')
  printf '{"volume_fraction": %s, "coordination_number": %s, "adhesion_parameter": %s}\n' "$phi" "$z" "$ad" >"$work/s$k.json"
done
if "$adem" analyze "$work"/s?.json --no-plots --out "$work/e" >"$work/stdout" && [ -s "$work/e/ensemble.csv" ] \
   && grep -q "alpha" "$work/stdout" && grep -q '"phi_fit"' "$work/e/analysis.json"; then ok; else bad "ensemble"; cat "$work/stdout"; fi

echo "$passed passed, $fail failed"
[ "$fail" -eq 0 ]
