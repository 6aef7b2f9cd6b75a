#!/usr/bin/env bash
# Cost of a deposition against N and L: CPU time (user + system, /usr/bin/time -v: the whole process, robust
# against other jobs on a shared machine), wall time (summary.json, the run alone) and peak RSS (/usr/bin/time -v) of `adem deposit` with the defaults (case-a material and speed, seed 1).
#   vs N: N = 250 ... 16000 at a fixed packing height: L = sqrt(N/1000)·20 r_p (the paper's N = 1000, L = 20 r_p
#         scaled so that N/L² is constant), release height fixed at the paper's 4·20 r_p;
#   vs L: N = 1000, L = 10, 20, 40 r_p (thicker or thinner packings).
# The exponent of CPU time ~ N^p is the log-log least-squares slope over N = 1000 ... 16000 (also for the wall
# time and the integrated particle-steps).
# Usage: bench/scaling.sh [OUT] [path/to/adem] [N list] [L list in r_p]
set -euo pipefail
out=${1:-results/scaling}
here=$(cd "$(dirname "$0")/.." && pwd)
adem=${2:-$here/build/apps/adem/adem}
ns=${3:-"250 500 1000 2000 4000 8000 16000"}
ls_rp=${4:-"10 20 40"}
r=1e-6
mkdir -p "$out"
csv="$out/scaling.csv"
echo "study,N,L_over_rp,wall_s,peak_rss_kb,steps,particle_steps,contact_evaluations,volume_fraction,coordination_number,cpu_s" > "$csv"
run() {  # run STUDY N L_over_rp
  local study=$1 n=$2 lr=$3
  local dir="$out/$study-N$n-L$lr"
  local L
  L=$(awk -v l="$lr" -v r="$r" 'BEGIN { printf "%.17g", l * r }')
  /usr/bin/time -v -o "$dir.time" "$adem" deposit --set deposition.count="$n" --set deposition.box_length="$L" \
    --set deposition.release_height=8e-5 --set run.seed=1 --out "$dir" --quiet --force
  local rss
  rss=$(awk -F: '/Maximum resident set size/ { gsub(/ /, "", $2); print $2 }' "$dir.time")
  local cpu
  cpu=$(awk -F: '/User time|System time/ { t += $2 } END { printf "%.3f", t }' "$dir.time")
  # summary.json is pretty-printed (one key per line): pick the scalars with awk.
  awk -v study="$study" -v n="$n" -v lr="$lr" -v rss="$rss" -v cpu="$cpu" -F': ' '
    /^  "wall_time_s"/ { w = $2 } /^  "steps"/ { s = $2 } /^  "volume_fraction"/ { p = $2 }
    /^  "coordination_number"/ { z = $2 } /"particle_steps_integrated"/ { ps = $2 } /"contact_evaluations"/ { ce = $2 }
    END { gsub(/,/, "", w); gsub(/,/, "", s); gsub(/,/, "", p); gsub(/,/, "", z); gsub(/,/, "", ps); gsub(/,/, "", ce);
          printf "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", study, n, lr, w, rss, s, ps, ce, p, z, cpu }' "$dir/summary.json" >> "$csv"
  tail -1 "$csv"
}
for n in $ns; do
  lr=$(awk -v n="$n" 'BEGIN { printf "%.6g", sqrt(n / 1000) * 20 }')
  run N "$n" "$lr"
done
for lr in $ls_rp; do run L 1000 "$lr"; done
# Least-squares slopes of ln(CPU), ln(wall) and ln(particle-steps) against ln(N) over 1000 <= N <= 16000.
awk -F, '$1 == "N" && $2 >= 1000 && $2 <= 16000 {
    x = log($2); c = log($11); y = log($4); q = log($7); k++; sx += x; sxx += x * x
    sc += c; sy += y; sq += q; sxc += x * c; sxy += x * y; sxq += x * q }
  END { if (k < 2) exit; d = k * sxx - sx * sx;
        printf "exponent (1000 <= N <= 16000, %d points): cpu ~ N^%.3f, wall ~ N^%.3f, integrated particle-steps ~ N^%.3f\n",
               k, (k * sxc - sx * sc) / d, (k * sxy - sx * sy) / d, (k * sxq - sx * sq) / d }' "$csv" | tee "$out/exponent.txt"
