#!/bin/bash
# Section 2 of docs/validation/fluid.md: the 3D Taylor-Green vortex at Re 1600, 128^3 to t = 10,
# and the 64^3 runs of section 2.1 (no model, Vreman, WALE, QUICK).
#
#   reproduce_tgv3d.sh OUT [BIN]
#
# OUT: a new folder (one subfolder per run); BIN: the folder of the tools (default build/bin).
# Cost: 128^3 about 40 CPU min; each 64^3 run about 3 CPU min.
set -euo pipefail
OUT=${1:?usage: reproduce_tgv3d.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
"$BIN/bench_fluid_tgv" --n 128 --full --out "$OUT/tgv128"
for les in none vreman wale; do "$BIN/bench_fluid_tgv" --n 64 --no-timing --full --full-threads 1 --les $les --advection central --out "$OUT/tgv64_$les"; done
"$BIN/bench_fluid_tgv" --n 64 --no-timing --full --full-threads 1 --les none --advection quick --out "$OUT/tgv64_quick"
