#!/bin/bash
# Table "3D square plate by grid" of docs/validation/forced-rotation.md: mean C_M of the slip plate
# (default numerics) at L/10-L/24 near the zero, at 0.4 and at 1.2.
#
#   reproduce_3d_grid.sh OUT [BIN]
#
# OUT: a new folder for the runs (one subfolder each); BIN: the folder of the tools (default
# build/bin). Cost: L/12 about 10 CPU min per point, L/20 and L/24
# 0.5-2 CPU h per point; about 30 CPU h in all.
# The recorded results are in data/validation/forced-rotation/ (runs.md lists every run).
set -euo pipefail
OUT=${1:?usage: reproduce_3d_grid.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
fr() { "$BIN/wb_fluid" forced-rotation --dim 3 "$@"; }
for w in 0.4 1.2; do fr --n 10 --omega-star $w --cycles 1 --fft estimate --threads 1 --out "$OUT/n10_$w"; done
for w in 0.4 0.55 0.7 0.75 1.2; do fr --omega-star $w --threads 2 --out "$OUT/n12_$w"; done
for w in 0.4 0.65 0.7 0.75; do fr --n 16 --omega-star $w --cycles 1 --threads 1 --out "$OUT/n16_$w"; done
fr --n 16 --omega-star 1.2 --threads 1 --out "$OUT/n16_1.2"
for w in 0.4 0.55 0.65 0.75; do fr --n 20 --omega-star $w --cycles 1 --threads 1 --out "$OUT/n20_$w"; done
for w in 0.7 1.2; do fr --n 20 --omega-star $w --cycles 2 --threads 1 --out "$OUT/n20_$w"; done
for w in 0.4 0.65 0.7 0.75; do fr --n 24 --omega-star $w --cycles 1 --threads 1 --out "$OUT/n24_$w"; done
fr --n 24 --omega-star 1.2 --cycles 2 --threads 1 --out "$OUT/n24_1.2"
