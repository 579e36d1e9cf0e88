#!/bin/bash
# The summary and per-flight tables and Fig 5 of docs/validation/sweep.md: the seed's 36-flight
# study with QS2 and the ESTIMATE coefficients (wb_sweep's defaults: --model qs2 --dt 1e-3
# --duration 10).
#
#   reproduce_summary.sh OUT [BIN]
#
# OUT: a new folder; BIN: the folder of wb_sweep (default build/bin). Writes OUT/qs2/sweep_summary.json
# (Kx* statistics, sigma_u, modes, per-flight rows) and OUT/qs2/fig5.png. Cost: a few seconds.
set -euo pipefail
OUT=${1:?usage: reproduce_summary.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
"$BIN/wb_sweep" --out "$OUT/qs2"
