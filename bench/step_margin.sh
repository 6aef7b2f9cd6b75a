#!/usr/bin/env bash
# The time-step fraction against the stability margin: the stress scenes (tests/stress/test_stress.cpp, the fast
# ones, plus the rebounding bench scene) at several fractions of the shortest contact period, each with the
# energy budget on and a wall-time limit. A run that does not come to rest within the limit, or whose budget
# residual exceeds 1 % of the energy turnover, marks the fraction unsafe for that scene. Prints one line per run
# and writes OUT/step_margin.csv. Usage: bench/step_margin.sh [OUT] ["FRACTIONS"] ["SEEDS"] [LIMIT_S] ["SCENES"]
# [path/to/adem] (SCENES: a subset of case-a omega250 rp0.5um rp50um rebound, default all).
set -euo pipefail
out=${1:-results/step_margin}
fractions=${2:-"0.04 0.06 0.08 0.1 0.12"}
seeds=${3:-"1 2"}
limit=${4:-300}
only=${5:-"case-a omega250 rp0.5um rp50um rebound"}
here=$(cd "$(dirname "$0")/.." && pwd)
adem=${6:-$here/build/apps/adem/adem}
mkdir -p "$out"
declare -A scenes=(
  [case-a]=""
  [omega250]="--set material.work_of_adhesion=0.25 --set deposition.velocity=0.2 --set deposition.count=200"
  [rp0.5um]="--set particle.radius=0.5e-6 --set deposition.count=200"
  [rp50um]="--set particle.radius=50e-6 --set deposition.count=30"
  [rebound]="--set particle.radius=1e-5 --set deposition.velocity=1.118 --set deposition.count=50 --set deposition.box_length=1e-4 --set deposition.release_height=4e-5"
)
[[ -f $out/step_margin.csv ]] || echo "scene,fraction,seed,status,wall_s,steps,volume_fraction,coordination_number,residual_of_turnover" > "$out/step_margin.csv"  # appended to
for name in $only; do
  for f in $fractions; do
    for seed in $seeds; do
      dir="$out/$name-$f-$seed"
      rm -rf "$dir"
      status=ok
      # shellcheck disable=SC2086
      timeout "$limit" "$adem" deposit ${scenes[$name]} --set run.time_step_fraction="$f" --set run.seed="$seed" \
        --set run.energy_budget=true --out "$dir" --quiet --force >/dev/null 2>"$dir.err" || status=failed
      if [[ $status == failed && ! -f $dir/summary.json ]]; then
        grep -q . "$dir.err" && status="error: $(head -1 "$dir.err" | tr ',' ';')" || status="not at rest after ${limit} s"
        echo "$name,$f,$seed,$status,,,,," >> "$out/step_margin.csv"
      else
        python3 - "$name" "$f" "$seed" "$dir" >> "$out/step_margin.csv" <<'PY'
import json, sys
name, f, seed, d = sys.argv[1:5]
s = json.load(open(d + "/summary.json"))
r = s["energy"]["relative_residual_turnover"]
st = "ok" if s["converged"] and abs(r) < 1e-2 else ("not converged" if not s["converged"] else "budget")
print(f"{name},{f},{seed},{st},{s['wall_time_s']:.2f},{s['steps']},{s['volume_fraction']:.4f},"
      f"{s['coordination_number']:.3f},{r:.2e}")
PY
      fi
      tail -1 "$out/step_margin.csv"
    done
  done
done
