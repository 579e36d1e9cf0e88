#!/bin/bash
# Table "Free rotation about a fixed span axis" of docs/validation/forced-rotation.md: 2D L/12 at
# I* = 2 from four starts and I* = 0.204 from 1.0, the forced curve in the same box, 3D at L/12, L/16.
#
#   reproduce_free_rotation.sh OUT [BIN]
#
# OUT: a new folder for the runs (one subfolder each); BIN: the folder of the tools (default
# build/bin). Cost: 2D about 10 CPU min per run; 3D L/12 14 CPU min, L/16 39 CPU min.
# The recorded results are in data/validation/forced-rotation/ (runs.md lists every run).
set -euo pipefail
OUT=${1:?usage: reproduce_free_rotation.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
B2="--wall no-slip --advection central --retraction 0 --dim 2 --n 12 --upstream 3 --length 10 --height 6"
B3="--wall no-slip --advection central --retraction 0.3 --dim 3 --upstream 3 --length 9 --height 6 --width 4"
for s in 0.45 0.6 0.75 0.9; do "$BIN/wb_fluid" free-rotation $B2 --inertia 2 --omega-star $s --t-end 160 --t-avg 60 --threads 1 --out "$OUT/free2d_$s"; done
"$BIN/wb_fluid" free-rotation $B2 --omega-star 1.0 --t-end 80 --t-avg 40 --threads 1 --out "$OUT/free2d_i0.204"
"$BIN/wb_fluid" forced-rotation $B2 --sweep 1 --omega-list 0.3,0.45,0.6,0.75,0.9 --threads 1 --out "$OUT/forced2d_box10x6"
"$BIN/wb_fluid" free-rotation $B3 --n 12 --inertia 1 --omega-star 0.7 --t-end 120 --t-avg 40 --threads 1 --out "$OUT/free3d_n12"
"$BIN/wb_fluid" free-rotation $B3 --n 16 --inertia 1 --omega-star 0.6 --t-end 100 --t-avg 40 --threads 2 --out "$OUT/free3d_n16"
