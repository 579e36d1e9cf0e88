#!/bin/bash
# Section 1 of docs/validation/fluid.md: the 2D Taylor-Green vortex at 16^2-128^2 (error_l2 and
# the energy-decay-rate error in each summary.json).
#
#   reproduce_tgv2d.sh OUT [BIN]
#
# OUT: a new folder (one subfolder per run); BIN: the folder of the tools (default build/bin).
# Cost: under a minute.
set -euo pipefail
OUT=${1:?usage: reproduce_tgv2d.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
for n in 16 32 64 128; do "$BIN/wb_fluid" taylor-green --dim 2 --re 100 --t-end 1 --threads 1 --n $n --out "$OUT/tg2d_$n"; done
