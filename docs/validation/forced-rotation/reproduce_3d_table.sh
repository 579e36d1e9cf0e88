#!/bin/bash
# Table "3D coefficient table, L/12" of docs/validation/forced-rotation.md: the slip plate (default
# numerics) at omega* 0.1-2.5; OUT/*/coefficients.csv is the table wb_flight --coefficients reads.
#
#   reproduce_3d_table.sh OUT [BIN]
#
# OUT: a new folder for the runs (one subfolder each); BIN: the folder of the tools (default
# build/bin). Cost: about 1.7 CPU h.
# The recorded results are in data/validation/forced-rotation/ (runs.md lists every run).
set -euo pipefail
OUT=${1:?usage: reproduce_3d_table.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
fr() { "$BIN/wb_fluid" forced-rotation --dim 3 "$@"; }
for w in 0.4 0.55 0.75 1.2 2.5; do fr --omega-star $w --threads 2 --out "$OUT/single_$w"; done
fr --sweep 1 --omega-list 0.7,0.85,1.0,1.5,2.0 --threads 1 --out "$OUT/sweep_mid"
fr --sweep 1 --omega-list 0.1,0.25 --transient 0.5 --cycles 1 --threads 1 --out "$OUT/sweep_lo"
