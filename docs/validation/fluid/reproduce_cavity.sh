#!/bin/bash
# Section 3 of docs/validation/fluid.md: the lid-driven cavity at 128^2, Re 100 and 1000, run to
# steady state and compared with Ghia, Ghia & Shin (1982); then the grid study 64^2-256^2 and the
# steady comparison with icoFoam (when OpenFOAM is installed).
#
#   reproduce_cavity.sh OUT [BIN]
#
# OUT: a new folder (one subfolder per run); BIN: the folder of the tools (default build/bin).
# Cost: about 10 CPU min for the two wb_fluid runs; the icoFoam steady runs 2-11 CPU min.
set -euo pipefail
OUT=${1:?usage: reproduce_cavity.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
for re in 100 1000; do "$BIN/wb_fluid" cavity --n 128 --re $re --threads 1 --tol 1e-5 --out "$OUT/cavity128_re$re"; done
"$BIN/bench_fluid_cavity" --no-timing --steady-n 128 --steady-time 60 --viscous implicit --out "$OUT/steady128"
"$BIN/bench_fluid_cavity" --steady-n 256 --viscous implicit --out "$OUT/steady256"
