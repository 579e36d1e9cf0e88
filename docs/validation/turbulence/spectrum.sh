#!/bin/bash
# Reproduces the turbulent-wind validation (docs/models/wind-fields.md, "Validation"): a record of
# 1024 L/U sampled 64 times per L/U at y = 10 m (U = 20 m/s, L = 20 m, I_u = 0.15, ratios 1 : 0.55 :
# 0.78, 3072 modes, seed 7); prints the three rms values and the inertial-range band ratios and
# writes spectrum.csv and spectrum.png into OUT. About 5 CPU s.
#
#   spectrum.sh OUT [BIN]      (BIN: the folder of wb_turbulence, default build/bin)
set -euo pipefail
OUT=${1:?usage: spectrum.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
"$BIN/wb_turbulence" --csv "$OUT/spectrum.csv" --plot "$OUT/spectrum.png"
