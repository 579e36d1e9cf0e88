#!/bin/bash
# Section 4 of docs/validation/fluid.md: the 3D Taylor-Green step against the CaNS anchors and the
# 256^2 cavity against icoFoam (run side by side when OpenFOAM is installed). Run on an idle machine
# for figures of record; on a shared one, OMP_WAIT_POLICY=PASSIVE.
#
#   reproduce_benchmarks.sh OUT [BIN]
#
# OUT: a new folder (one subfolder per run); BIN: the folder of the tools (default build/bin).
# Cost: about a minute.
set -euo pipefail
OUT=${1:?usage: reproduce_benchmarks.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
"$BIN/bench_fluid_tgv" --n 128 --steps 5 --repeats 3 | tee "$OUT/bench_fluid_tgv.txt"
"$BIN/bench_fluid_cavity" --no-steady | tee "$OUT/bench_fluid_cavity.txt"
