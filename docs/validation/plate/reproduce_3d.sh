#!/bin/bash
# Table "Results (3D)" of docs/validation/plate.md: runs A-G of the square plate normal to the
# flow (no-slip wall, central advection). Cost: G 4,635 s and F 2,877 s CPU, the rest 5-10 min each.
#
#   reproduce_3d.sh OUT [BIN]
#
# OUT: a new folder for the runs (one subfolder each); BIN: the folder of wb_fluid (default
# build/bin). Each run's summary.json holds cd_mean.
set -euo pipefail
OUT=${1:?usage: $(basename "$0") OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
p() { "$BIN/wb_fluid" plate "$@"; }
p --n 10 --length 12 --height 6 --width 6 --t-end 30 --t-avg 12 --ti 0 --kick 0 --retraction 0 --out "$OUT/A"
p --n 10 --length 12 --height 6 --width 6 --t-end 30 --t-avg 12 --retraction 0 --out "$OUT/B"
p --n 8 --length 12 --height 10 --width 10 --t-end 30 --t-avg 12 --retraction 0 --out "$OUT/C"
p --n 8 --length 12 --height 10 --width 10 --t-end 30 --t-avg 12 --retraction 0.3 --out "$OUT/D"
p --n 12 --length 12 --height 6 --width 6 --t-end 30 --t-avg 12 --out "$OUT/E"
p --n 16 --length 12 --height 8 --width 8 --t-end 34 --t-avg 10 --retraction 0.3 --threads 1 --out "$OUT/F"
p --n 16 --length 12 --height 10 --width 10 --t-end 34 --t-avg 10 --retraction 0.3 --threads 2 --out "$OUT/G"
