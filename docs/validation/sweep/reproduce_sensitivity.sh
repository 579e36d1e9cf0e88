#!/bin/bash
# Table "Time-step and model sensitivity" of docs/validation/sweep.md: the 36-flight study at
# dt = 2e-3, 1e-3 and 5e-4 s with QS2, and with QS1, QS3D and no aerodynamic load.
#
#   reproduce_sensitivity.sh OUT [BIN]
#
# OUT: a new folder (one subfolder per run); BIN: the folder of wb_sweep (default build/bin).
# Cost: under a minute.
set -euo pipefail
OUT=${1:?usage: reproduce_sensitivity.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
for dt in 2e-3 1e-3 5e-4; do "$BIN/wb_sweep" --dt $dt --out "$OUT/qs2_dt$dt"; done
for m in qs1 qs3d none; do "$BIN/wb_sweep" --model $m --out "$OUT/$m"; done
