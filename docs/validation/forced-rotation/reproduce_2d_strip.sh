#!/bin/bash
# Table "2D strip against the body-fitted strip" of docs/validation/forced-rotation.md (the wb_fluid
# columns) and the 2D L/12 sweep with the slip plate.
#
#   reproduce_2d_strip.sh OUT [BIN]
#
# OUT: a new folder for the runs (one subfolder each); BIN: the folder of the tools (default
# build/bin). Cost: about 1 CPU h (L/48 most of it). The body-fitted columns:
# reproduce_body_fitted.sh.
# The recorded results are in data/validation/forced-rotation/ (runs.md lists every run).
set -euo pipefail
OUT=${1:?usage: reproduce_2d_strip.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
fr() { "$BIN/wb_fluid" forced-rotation --dim 2 "$@"; }
for w in 0.4 0.75 1.2 2.5; do fr --n 12 --omega-star $w --fft estimate --threads 1 --out "$OUT/slip12_$w"; done
for w in 0.4 1.2 2.5; do fr --n 24 --omega-star $w --fft estimate --threads 1 --out "$OUT/slip24_$w"; done
fr --n 48 --omega-star 1.2 --fft estimate --threads 1 --out "$OUT/slip48_1.2"
for w in 0.4 0.75 1.2 2.5; do fr --wall no-slip --n 12 --omega-star $w --threads 1 --out "$OUT/noslip12_$w"; done
fr --sweep 1 --n 12 --omega-list 0.4,0.55,0.75,1.0,1.2,1.5,2.0,2.5,3.5 --fft estimate --threads 1 --out "$OUT/sweep_hi"
fr --sweep 1 --n 12 --omega-list 0.1,0.25 --transient 0.5 --cycles 1 --fft estimate --threads 1 --out "$OUT/sweep_lo"
