#!/usr/bin/env bash
# adem sweep contracts: a local parallel run merges every case; a rerun skips finished cases; mpirun -n 2 splits
# the cases between ranks and merges the same table (wall times aside); a killed sweep resumes without redoing
# finished cases; --case-index runs one case; a bad plan is one error line. Usage: test_sweep.sh adem plans_dir
set -u
adem="$1"
plans="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
ko() { fail=$((fail + 1)); echo "FAIL: $*"; }
# refused WHAT PATTERN ARGS...: `adem ARGS` must fail with PATTERN on stderr and leave the merged table as it was.
refused() {
  local what=$1 pattern=$2
  shift 2
  if "$adem" "$@" > /dev/null 2> "$work/refused.err"; then
    ko "$what was accepted"
  else
    grep -q -- "$pattern" "$work/refused.err" && cmp -s "$work/first.csv" "$work/local/summary.csv" && ok \
      || ko "$what: $(cat "$work/refused.err")"
  fi
}
# The merged CSV without the wall-time column (the only field that differs between identical runs).
physics() { awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "wall_time_s") w = i }
                     { s = ""; for (i = 1; i <= NF; i++) if (i != w) s = s $i ","; print s }' "$1"; }

# 1. local, two jobs
"$adem" sweep --plan "$plans/smoke.toml" --out "$work/local" --jobs 2 > "$work/local.log" 2>&1 || ko "local sweep failed: $(tail -3 "$work/local.log")"
rows=$(($(wc -l < "$work/local/summary.csv") - 1))
[ "$rows" = 4 ] && ok || ko "expected 4 rows in summary.csv, got $rows"
[ -f "$work/local/summary.json" ] && [ -f "$work/local/cases/0003/packing.h5" ] && ok || ko "missing summary.json or case packing"

# 2. rerun: nothing to do, the same table
cp "$work/local/summary.csv" "$work/first.csv"
"$adem" sweep --plan "$plans/smoke.toml" --out "$work/local" > "$work/rerun.log" 2>&1
grep -q "4 already finished, 0 to run" "$work/rerun.log" && ok || ko "rerun did not skip finished cases: $(head -1 "$work/rerun.log")"
cmp -s "$work/first.csv" "$work/local/summary.csv" && ok || ko "rerun changed the merged table"

# 2a. a case folder written by an earlier version (a key it did not have yet, another checkpoint interval): reused
sed -i -e '/^jkr_solver = /d' -e 's/^checkpoint_interval = .*/checkpoint_interval = 60.0/' "$work/local/cases/0001/case.toml"
"$adem" sweep --plan "$plans/smoke.toml" --out "$work/local" > "$work/older.log" 2>&1
grep -q "4 already finished, 0 to run" "$work/older.log" && ok || ko "an older case folder was not reused: $(head -2 "$work/older.log")"

# 2b. an edited plan on the same folder: refused, the old results untouched
sed 's/"deposition.velocity" = 2.0/"deposition.velocity" = 1.5/' "$plans/smoke.toml" > "$work/edited.toml"
refused "an edited plan on the old case folders" "plan changed" sweep --plan "$work/edited.toml" --out "$work/local"

# 2c. a case folder from before run.sleep_periods existed ran with two quiet periods (scene::legacy_defaults), not
# with this plan's default of one: refused
cp "$work/local/cases/0002/case.toml" "$work/case2.toml"
sed -i '/^sleep_periods = /d' "$work/local/cases/0002/case.toml"
refused "a case run with two quiet periods, for a plan with one" "plan changed" \
  sweep --plan "$plans/smoke.toml" --out "$work/local"
cp "$work/case2.toml" "$work/local/cases/0002/case.toml"

# 2d. --merge --partial: the finished cases so far, under their own name; the full table untouched
mv "$work/local/cases/0002/summary.json" "$work/s2.json"
"$adem" sweep --plan "$plans/smoke.toml" --out "$work/local" --merge --partial > "$work/partial.log" 2>&1
rows=$(($(wc -l < "$work/local/summary-partial.csv") - 1))
[ "$rows" = 3 ] && grep -q "merged 3 of 4 cases .*not finished: 0002" "$work/partial.log" \
  && cmp -s "$work/first.csv" "$work/local/summary.csv" && ok || ko "partial merge: $rows rows, $(cat "$work/partial.log")"
mv "$work/s2.json" "$work/local/cases/0002/summary.json"
refused "--partial without --merge" "--partial requires --merge" sweep --plan "$plans/smoke.toml" --out "$work/local" --partial

# 3. MPI ranks through mpirun (OpenMPI), when installed
if command -v mpirun > /dev/null; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  mpirun -n 2 --oversubscribe "$adem" sweep --plan "$plans/smoke.toml" --out "$work/mpi" --jobs 1 > "$work/mpi.log" 2>&1 \
    || ko "mpirun sweep failed: $(tail -3 "$work/mpi.log")"
  grep -q "^rank 0: .*2 here" "$work/mpi.log" && grep -q "^rank 1: .*2 here" "$work/mpi.log" && ok \
    || ko "the ranks did not split the 4 cases 2 + 2: $(grep 'here' "$work/mpi.log")"
  if [ -f "$work/mpi/summary.csv" ] && [ "$(physics "$work/mpi/summary.csv")" = "$(physics "$work/local/summary.csv")" ]; then ok
  else ko "the MPI merged table differs from the local one"; fi
else
  echo "note: mpirun not installed, the MPI check is skipped"
fi

# 4. kill -9 a sweep after its first case, then resume
cat > "$work/kill.toml" <<'PLAN'
[plan]
seeds = [1, 2, 3, 4]
[base]
"deposition.count" = 250
PLAN
setsid "$adem" sweep --plan "$work/kill.toml" --out "$work/kill" --jobs 1 > "$work/kill1.log" 2>&1 &
pid=$!
for _ in $(seq 1 300); do
  sleep 0.05
  [ -f "$work/kill/cases/0000/summary.json" ] && break
done
kill -9 -- -"$pid" 2> /dev/null
wait "$pid" 2> /dev/null
if [ -f "$work/kill/summary.csv" ]; then
  ko "the sweep finished before the kill; nothing tested"
elif [ ! -f "$work/kill/cases/0000/summary.json" ]; then
  ko "no case finished before the kill"
else
  before=$(stat -c %Y.%s "$work/kill/cases/0000/summary.json" "$work/kill/cases/0000/packing.h5")
  done_before=$(ls "$work"/kill/cases/*/summary.json | wc -l)
  "$adem" sweep --plan "$work/kill.toml" --out "$work/kill" --jobs 1 > "$work/kill2.log" 2>&1 || ko "resume failed"
  after=$(stat -c %Y.%s "$work/kill/cases/0000/summary.json" "$work/kill/cases/0000/packing.h5")
  grep -q "$done_before already finished" "$work/kill2.log" && [ "$before" = "$after" ] && ok \
    || ko "resume redid finished cases: $(head -1 "$work/kill2.log")"
  [ "$(($(wc -l < "$work/kill/summary.csv") - 1))" = 4 ] && ok || ko "resumed sweep did not merge 4 cases"
fi

# 5. one case of a job array
"$adem" sweep --plan "$plans/smoke.toml" --out "$work/array" --case-index 2 > "$work/array.log" 2>&1 || ko "--case-index run failed"
[ -f "$work/array/cases/0002/summary.json" ] && [ ! -e "$work/array/cases/0000" ] && [ ! -e "$work/array/summary.csv" ] && ok \
  || ko "--case-index 2 did not run exactly case 2"

# 6. bad plans: one line naming the key, non-zero exit, no output folder
printf '[base]\n"deposition.cuont" = 3\n' > "$work/bad.toml"
if "$adem" sweep --plan "$work/bad.toml" --out "$work/bad" > "$work/bad.out" 2> "$work/bad.err"; then ko "bad plan accepted"
else
  [ "$(wc -l < "$work/bad.err")" = 1 ] && grep -q "deposition.cuont" "$work/bad.err" && [ ! -e "$work/bad" ] && ok \
    || ko "bad plan error: $(cat "$work/bad.err")"
fi
printf '[grid]\n"material.restitution" = [0.5, 1.5]\n' > "$work/bad2.toml"
if "$adem" sweep --plan "$work/bad2.toml" --out "$work/bad2" > /dev/null 2> "$work/bad2.err"; then ko "e = 1.5 accepted"
else grep -q "material.restitution" "$work/bad2.err" && [ ! -e "$work/bad2" ] && ok || ko "bad grid value error: $(cat "$work/bad2.err")"; fi

# A case stopped at run.max_time (adem deposit's exit code 4): reported as not at rest, the sweep exits 4, the merged
# table marks it converged = false; a rerun does not count it as done-and-fine either.
printf '[plan]\nname = "short"\nseeds = [1]\n[base]\n"deposition.count" = 30\n[[case]]\nlabel = "rest"\n[[case]]\nlabel = "cut"\n"run.max_time" = 1e-4\n' > "$work/short.toml"
"$adem" sweep --plan "$work/short.toml" --out "$work/short" --jobs 1 > "$work/short.log" 2> "$work/short.err"
rc=$?
[ "$rc" = 4 ] && grep -q "NOT at rest" "$work/short.log" && grep -q "1 case(s) not at rest" "$work/short.err" \
  && grep -q ",false," "$work/short/summary.csv" && grep -q ",true," "$work/short/summary.csv" && ok \
  || ko "not-at-rest case: rc=$rc $(cat "$work/short.err")"
"$adem" sweep --plan "$work/short.toml" --out "$work/short" --jobs 1 > /dev/null 2> "$work/short2.err"
[ "$?" = 4 ] && grep -q "not at rest" "$work/short2.err" && ok || ko "rerun of a not-at-rest case: $(cat "$work/short2.err")"

# [plan] stream_below_ad: cases below that Ad release as a stream unless they name their mode; a bad value is one line.
printf '[plan]\nname = "mode"\nstream_below_ad = 1\n[base]\n"deposition.count" = 20\n[[case]]\nlabel = "low"\nadhesion_parameter = 0.1\n[[case]]\nlabel = "high"\nadhesion_parameter = 48\n[[case]]\nlabel = "own"\nadhesion_parameter = 0.1\n"deposition.mode" = "sequential"\n' > "$work/mode.toml"
"$adem" sweep --plan "$work/mode.toml" --list > "$work/mode.list" 2>&1
grep -q "low .*deposition.mode=stream" "$work/mode.list" && grep -q "high .*deposition.mode=sequential" "$work/mode.list" \
  && grep -q "own .*deposition.mode=sequential" "$work/mode.list" && ok || ko "stream_below_ad: $(cat "$work/mode.list")"
printf '[plan]\nstream_below_ad = -1\n' > "$work/mode2.toml"
if "$adem" sweep --plan "$work/mode2.toml" --list > /dev/null 2> "$work/mode2.err"; then ko "stream_below_ad = -1 accepted"
else [ "$(wc -l < "$work/mode2.err")" = 1 ] && grep -q "plan.stream_below_ad" "$work/mode2.err" && ok || ko "stream_below_ad error: $(cat "$work/mode2.err")"; fi
# [[regime]]: its keys in every case below its Ad that does not set them; it may not move Ad; bad input is one line.
printf '[plan]\nname = "regime"\nstream_below_ad = 0.3\n[base]\n"deposition.count" = 20\n[[regime]]\nbelow_ad = 0.2\n"run.max_step_ratio" = 8\n[[case]]\nlabel = "low"\nadhesion_parameter = 0.1\n[[case]]\nlabel = "mid"\nadhesion_parameter = 0.25\n[[case]]\nlabel = "own"\nadhesion_parameter = 0.1\n"run.max_step_ratio" = 2\n[[case]]\nlabel = "high"\nadhesion_parameter = 48\n' > "$work/regime.toml"
"$adem" sweep --plan "$work/regime.toml" --list > "$work/regime.list" 2>&1
grep -q "low .*deposition.mode=stream run.max_step_ratio=8$" "$work/regime.list" \
  && grep -q "mid .*deposition.mode=stream run.max_step_ratio=1$" "$work/regime.list" \
  && grep -q "own .*deposition.mode=stream run.max_step_ratio=2$" "$work/regime.list" \
  && grep -q "high .*deposition.mode=sequential run.max_step_ratio=1$" "$work/regime.list" \
  && ok || ko "[[regime]]: $(cat "$work/regime.list")"
for bad in 'below_ad = 0\n"run.max_step_ratio" = 8' 'below_ad = 1' '"run.max_step_ratio" = 8' \
           'below_ad = 1\n"material.work_of_adhesion" = 0.01' 'below_ad = 1\n"run.max_step_ratio" = 0.5'; do
  printf "[[case]]\nadhesion_parameter = 0.1\n[[regime]]\n$bad\n" > "$work/regime2.toml"
  if "$adem" sweep --plan "$work/regime2.toml" --list > /dev/null 2> "$work/regime2.err"; then ko "regime accepted: $bad"
  else [ "$(wc -l < "$work/regime2.err")" = 1 ] && grep -q "regime\|run.max_step_ratio" "$work/regime2.err" && ok \
    || ko "regime error ($bad): $(cat "$work/regime2.err")"; fi
done

# 7. costs (docs/sweeps.md, "Estimates"): a sweep records its finished cases in OUT/costs.json; a record beside the
#    plan gives the estimate before the run (here 4 cases recorded at 100 s on 2 jobs: 200 s, "3 min"); a bad record is one
#    line before anything is written.
python3 - "$work/local/costs.json" <<'PY' || ko "costs.json of the local sweep: not 4 cases with wall times"
import json, sys
c = json.load(open(sys.argv[1]))["cases"]
assert len(c) == 4 and all(v["wall_time_s"] >= 0 and v["plan"] == "smoke" for v in c.values())
PY
mkdir -p "$work/costplans"
cp "$plans/smoke.toml" "$work/costplans/"
python3 - "$work/local/costs.json" "$work/costplans/costs.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
for v in r["cases"].values(): v["wall_time_s"] = 100.0
json.dump(r, open(sys.argv[2], "w"))
PY
"$adem" sweep --plan "$work/costplans/smoke.toml" --out "$work/costed" --jobs 2 > "$work/costed.log" 2>&1
grep -q "estimate from recorded costs: 3 min on 2 jobs (7 min summed over 4 of 4 cases" "$work/costed.log" && ok \
  || ko "estimate: $(head -3 "$work/costed.log")"
echo '{"format": "other"}' > "$work/costplans/costs.json"
if "$adem" sweep --plan "$work/costplans/smoke.toml" --out "$work/badcost" > /dev/null 2> "$work/badcost.err"; then
  ko "a bad cost record was accepted"
else
  [ "$(wc -l < "$work/badcost.err")" = 1 ] && grep -q "costs.json is not a cost record" "$work/badcost.err" \
    && [ ! -e "$work/badcost" ] && ok || ko "bad cost record: $(cat "$work/badcost.err")"
fi

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
