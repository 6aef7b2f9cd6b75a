#!/usr/bin/env bash
# The main job of `make run`: the quick reproduction of the paper (adem figure all --quick: every figure and
# table from reduced runs), the paper's case a at full size, and the quick validation, into RESULTS (default
# results/). Each step prints where its files are. The full reproduction: adem figure all --out DIR.
set -euo pipefail
adem=${ADEM:-build/apps/adem/adem}
out=${1:-results}
mkdir -p "$out"
echo "== contact laws (adem demo)"
"$adem" demo --out "$out/contact"
echo "== the paper's figures and tables, quick variant (adem figure all --quick)"
"$adem" figure all --quick --out "$out/figures"
echo "== paper case a at full size: r_p = 1 um, U0 = 0.5 m/s, w = 30 mJ/m^2, N = 1000 (adem deposit)"
"$adem" deposit --out "$out/case-a" --force
echo "== analysis of case a (adem analyze)"
"$adem" analyze "$out/case-a/packing.h5" --out "$out/case-a/analysis"
echo "== validation, quick set (adem validate --quick)"
"$adem" validate --quick --out "$out/validation" | tail -1
echo "results in $out/: figures/ (one folder per figure: CSV + PNG; index figures.json), contact/, case-a/,"
echo "validation/ (packing.h5 files open in ParaView through their .xdmf)"
