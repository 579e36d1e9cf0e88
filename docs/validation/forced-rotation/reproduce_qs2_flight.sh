#!/bin/bash
# Table "The 3D tables in flight" of docs/validation/forced-rotation.md: the 36-flight QS2 sweep of
# docs/validation/sweep.md with the recorded 3D L/12 coefficient tables instead of the ESTIMATE
# defaults.
#
#   reproduce_qs2_flight.sh OUT [BIN]
#
# OUT: a new folder for the runs (one subfolder each); BIN: the folder of the tools (default
# build/bin). Cost: under a second per sweep.
# The recorded results are in data/validation/forced-rotation/ (runs.md lists every run).
set -euo pipefail
OUT=${1:?usage: reproduce_qs2_flight.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
T=data/validation/forced-rotation/ibm
"$BIN/wb_sweep" --model qs2 --out "$OUT/estimate"
"$BIN/wb_sweep" --model qs2 --coefficients "$T/forced_rotation_3d_n12_slip_coefficients.csv" --out "$OUT/slip_table"
"$BIN/wb_sweep" --model qs2 --coefficients "$T/forced_rotation_3d_n12_r03_coefficients.csv" --out "$OUT/noslip_central_table"
