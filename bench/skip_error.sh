#!/usr/bin/env bash
# Error of the skips (analytic flight, sleeping) against full reference runs that integrate every released
# particle every step, on a scene small enough to run fully. Prints one line per run and writes
# OUT/skip_error.csv (phi and Z as in summary.json, the analysis's definitions). Usage: bench/skip_error.sh [OUT] [N] [SEEDS] [path/to/adem]
set -euo pipefail
out=${1:-results/skip_error}
N=${2:-200}
seeds=${3:-"1 2 3"}
here=$(cd "$(dirname "$0")/.." && pwd)
adem=${4:-$here/build/apps/adem/adem}
mkdir -p "$out"
# A low release height keeps the integrated flight of the full runs affordable (the physics of the skips is the
# same at any height; the flight skip alone is also measured at the paper's H below).
common="--set deposition.count=$N --set deposition.release_height=4e-6"
echo "mode,seed,wall_s,particle_steps,volume_fraction,coordination_number" > "$out/skip_error.csv"
run() {  # run NAME SEED extra-args...
  local name=$1 seed=$2; shift 2
  local dir="$out/$name-$seed"
  "$adem" deposit $common --set run.seed="$seed" "$@" --out "$dir" --quiet --force
  python3 - "$name" "$seed" "$dir" >> "$out/skip_error.csv" <<'PY'
import json, sys
name, seed, d = sys.argv[1:4]
s = json.load(open(d + "/summary.json"))
print(f"{name},{seed},{s['wall_time_s']:.3f},{s['work']['particle_steps_integrated']},"
      f"{s['volume_fraction']:.4f},{s['coordination_number']:.4f}")
PY
  tail -1 "$out/skip_error.csv"
}
for seed in $seeds; do
  run skips "$seed"
  run full "$seed" --set run.sleep=false --set run.analytic_flight=false
done
