#!/bin/bash
# Table "3D: slip and no-slip wall against the body-fitted plate" of docs/validation/forced-rotation.md
# (the wb_fluid columns), and the blockage check in the 9 L x 8 L x 6 L box.
#
#   reproduce_3d_walls.sh OUT [BIN]
#
# OUT: a new folder for the runs (one subfolder each); BIN: the folder of the tools (default
# build/bin). Cost: about 4 CPU h. The body-fitted column: reproduce_body_fitted.sh.
# The recorded results are in data/validation/forced-rotation/ (runs.md lists every run).
set -euo pipefail
OUT=${1:?usage: reproduce_3d_walls.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
fr() { "$BIN/wb_fluid" forced-rotation --dim 3 "$@"; }
for w in 0.4 0.55 0.75 1.2 2.5; do fr --omega-star $w --threads 2 --out "$OUT/slip_$w"; done
fr --wall no-slip --sweep 1 --omega-list 0.4,0.55,0.7,0.85,1.0,1.2,1.5,2.0,2.5 --threads 1 --out "$OUT/noslip_hi"
fr --wall no-slip --sweep 1 --omega-list 0.1,0.25 --transient 0.5 --cycles 1 --threads 1 --out "$OUT/noslip_lo"
for w in 0.4 0.75 1.2; do fr --omega-star $w --height 8 --width 6 --threads 1 --out "$OUT/box86_$w"; done
fr --omega-star 0.4 --z-shift 0.5 --threads 2 --out "$OUT/slip_0.4_zshift0.5"
