#!/usr/bin/env bash
# CLI contract: bad input -> exactly one line on stderr, non-zero exit, no output file; good input -> files.
# Usage: test_cli.sh path/to/adem
set -u
adem="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0; passed=0

expect_error() {  # expect_error "description" args...
  local what="$1"; shift
  local out="$work/out.json"
  rm -f "$out"
  "$adem" "$@" --out "$out" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  local lines
  lines=$(wc -l <"$work/stderr")
  if [ "$rc" -eq 0 ] || [ "$lines" -ne 1 ] || [ -e "$out" ] || ls "$work" | grep -q '\.tmp\.'; then
    echo "FAIL: $what (rc=$rc, stderr lines=$lines)"; cat "$work/stderr"; fail=$((fail+1))
  else
    passed=$((passed+1))
  fi
}

expect_error "negative speed"            contact collide --speed -1
expect_error "restitution above 1"       contact collide --speed 1 --restitution 1.5
expect_error "negative radius"           contact collide --speed 1 --radius -1e-6
expect_error "NaN work of adhesion"      contact collide --speed 1 --work-of-adhesion nan
expect_error "zero Young's modulus"      contact pulloff --youngs-modulus 0
expect_error "non-numeric value"         contact collide --speed abc
expect_error "unknown option"            contact collide --speed 1 --bogus 3
expect_error "unknown model"             contact collide --speed 1 --model dmt
expect_error "unstable time step"        contact collide --speed 1 --time-step-fraction 0.9
echo "not a cost record" > "$work/not-costs.json"
expect_error "validate: a cost record that is not one" validate --case regimes --costs "$work/not-costs.json"
expect_error "validate: --record-costs not a record"   validate --case regimes --record-costs "$work/not-costs.json"
expect_error "validate: unknown case"                  validate --case regime
expect_error "pull-off without adhesion" contact pulloff --model hertz
expect_error "bad threshold mode"        contact threshold --mode spinning
expect_error "unwritable output"         contact curve --out /proc/nonexistent/x.csv

expect_deposit_error() {  # like expect_error, for adem deposit (whose --out is a directory)
  local what="$1"; shift
  local out="$work/dep"
  rm -rf "$out"
  "$adem" deposit "$@" --out "$out" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  local lines
  lines=$(wc -l <"$work/stderr")
  if [ "$rc" -eq 0 ] || [ "$lines" -ne 1 ] || [ -e "$out" ]; then
    echo "FAIL: deposit $what (rc=$rc, stderr lines=$lines)"; cat "$work/stderr"; fail=$((fail+1))
  else
    passed=$((passed+1))
  fi
}
printf '[deposition]\ncount = 10\nspeed = 3\n' > "$work/bad.toml"
expect_deposit_error "unknown key"          --set particle.colour=red
expect_deposit_error "unknown key in file"  --config "$work/bad.toml"
expect_deposit_error "unreadable file"      --config "$work/missing.toml"
expect_deposit_error "a folder for a file"  --config "$work"
if grep -q "is a folder, not the scene file" "$work/stderr"; then passed=$((passed+1)); else
  echo "FAIL: --config FOLDER not said so: $(cat "$work/stderr")"; fail=$((fail+1)); fi
expect_deposit_error "negative radius"      --set particle.radius=-1e-6
expect_deposit_error "restitution above 1"  --set material.restitution=1.5
# A scene error names the dotted key as the user wrote it (not an option name).
if grep -q "material.restitution" "$work/stderr"; then passed=$((passed+1)); else
  echo "FAIL: the deposit error does not name material.restitution: $(cat "$work/stderr")"; fail=$((fail+1)); fi
expect_deposit_error "NaN modulus"          --set material.youngs_modulus=nan
expect_deposit_error "unstable time step"   --set run.time_step_fraction=0.9
expect_deposit_error "resume without checkpoint" --set deposition.count=5 --resume
expect_deposit_error "negative --until"    --set deposition.count=5 --until -1
expect_deposit_error "NaN --until"         --set deposition.count=5 --until nan
expect_deposit_error "negative --log-interval" --set deposition.count=5 --log-interval -1
expect_deposit_error "jkr solver not known" --set run.jkr_solver=fast

# stderr not a terminal: plain progress lines every --log-interval seconds (case a takes ~2 s; one every 0.5 s)
"$adem" deposit --log-interval 0.4 --out "$work/logged" >/dev/null 2>"$work/logged.err"
logged=$(grep -c "^adem: progress: released [0-9]*/1000 " "$work/logged.err")
if [ "$logged" -ge 1 ] && [ "$(grep -vc "^adem: progress:" "$work/logged.err")" = 0 ]; then passed=$((passed+1)); else
  echo "FAIL: expected progress lines (and nothing else) on a redirected stderr: $(head -3 "$work/logged.err")"; fail=$((fail+1)); fi
"$adem" deposit --set deposition.count=300 --log-interval 0.4 --quiet --out "$work/logged-quiet" >/dev/null 2>"$work/quiet.err"
if [ ! -s "$work/quiet.err" ]; then passed=$((passed+1)); else
  echo "FAIL: --quiet still printed: $(head -2 "$work/quiet.err")"; fail=$((fail+1)); fi

# good input writes the files
if "$adem" contact curve --out "$work/c.csv" >/dev/null && [ "$(head -1 "$work/c.csv" | cut -c1-14)" = "branch,delta_m" ] \
   && "$adem" contact collide --speed 0.5 --json --out "$work/c.json" | grep -q '"stuck": true' \
   && grep -q '"outcome": "bound"' "$work/c.json"; then
  passed=$((passed+1))
else
  echo "FAIL: good input did not produce the expected files"; fail=$((fail+1))
fi
# --help exits 0

# A deposition stopped at run.max_time before it came to rest: exit code 4 (not 0), one line, and its files stay,
# marked converged: false.
"$adem" deposit --set deposition.count=50 --set run.max_time=1e-4 --out "$work/incomplete" --quiet \
  >"$work/stdout" 2>"$work/stderr"
rc=$?
if [ "$rc" -eq 4 ] && [ "$(wc -l <"$work/stderr")" -eq 1 ] && grep -q "run.max_time" "$work/stderr" &&
   grep -q '"converged": false' "$work/incomplete/summary.json" && [ -s "$work/incomplete/packing.h5" ]; then
  passed=$((passed+1))
else
  echo "FAIL: incomplete deposition (rc=$rc)"; cat "$work/stderr"; fail=$((fail+1))
fi
# ... and one that came to rest exits 0.
if "$adem" deposit --set deposition.count=20 --out "$work/complete" --quiet 2>"$work/stderr" &&
   grep -q '"converged": true' "$work/complete/summary.json"; then passed=$((passed+1)); else
  echo "FAIL: complete deposition"; cat "$work/stderr"; fail=$((fail+1)); fi
# A finished run is not overwritten without --force: one line, exit 2, its files untouched; with --force it is.
before=$(cat "$work/complete/summary.json")
"$adem" deposit --set deposition.count=10 --out "$work/complete" --quiet >"$work/stdout" 2>"$work/stderr"; rc=$?
if [ "$rc" -eq 2 ] && [ "$(wc -l <"$work/stderr")" -eq 1 ] && grep -q -- "--force replaces it" "$work/stderr" &&
   [ "$(cat "$work/complete/summary.json")" = "$before" ]; then passed=$((passed+1)); else
  echo "FAIL: a finished run was not protected (rc=$rc): $(cat "$work/stderr")"; fail=$((fail+1)); fi
if "$adem" deposit --set deposition.count=10 --out "$work/complete" --quiet --force 2>"$work/stderr" &&
   grep -q '"count": 10' "$work/complete/summary.json"; then passed=$((passed+1)); else
  echo "FAIL: --force did not replace the run: $(cat "$work/stderr")"; fail=$((fail+1)); fi

if "$adem" contact collide --help | grep -q -- "--work-of-adhesion"; then passed=$((passed+1)); else
  echo "FAIL: --help"; fail=$((fail+1)); fi

# The first word: an unknown command is named with the closest one (one line, exit 2); `adem help CMD` is
# `adem CMD --help`.
"$adem" depositt >"$work/stdout" 2>"$work/stderr"; rc=$?
if [ "$rc" -eq 2 ] && [ "$(wc -l <"$work/stderr")" -eq 1 ] && grep -q "unknown command 'depositt' (did you mean 'deposit'?)" "$work/stderr"
then passed=$((passed+1)); else echo "FAIL: adem depositt (rc=$rc): $(cat "$work/stderr")"; fail=$((fail+1)); fi
"$adem" nonsense >"$work/stdout" 2>"$work/stderr"; rc=$?
if [ "$rc" -eq 2 ] && ! grep -q "did you mean" "$work/stderr"; then passed=$((passed+1)); else
  echo "FAIL: adem nonsense (rc=$rc): $(cat "$work/stderr")"; fail=$((fail+1)); fi
if "$adem" help deposit 2>&1 | grep -q -- "--set"; then passed=$((passed+1)); else
  echo "FAIL: adem help deposit does not print the deposit options"; fail=$((fail+1)); fi
# A mistyped scene key is answered with the key meant.
expect_deposit_error "mistyped key"         --set material.restitutio=0.5
if grep -q "did you mean 'material.restitution'?" "$work/stderr"; then passed=$((passed+1)); else
  echo "FAIL: no 'did you mean' for material.restitutio: $(cat "$work/stderr")"; fail=$((fail+1)); fi
printf '[run]\nsleep = 1\n' > "$work/int_bool.toml"
expect_deposit_error "integer for a boolean" --config "$work/int_bool.toml"

echo "$passed passed, $fail failed"
[ "$fail" -eq 0 ]
