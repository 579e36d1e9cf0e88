#!/bin/bash
# Table "The slip wall" of docs/validation/plate.md: run E with QUICK, and the slip sheet with QUICK
# in the 6 L and 10 L boxes at L/12 and in the 6 L box at L/16. Cost: about 2.3 h on one thread.
#
#   reproduce_slip.sh OUT [BIN]
#
# OUT: a new folder for the runs (one subfolder each); BIN: the folder of wb_fluid (default
# build/bin). Each run's summary.json holds cd_mean.
set -euo pipefail
OUT=${1:?usage: $(basename "$0") OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
p() { "$BIN/wb_fluid" plate "$@"; }
p --n 12 --length 12 --height 6 --width 6 --t-end 30 --t-avg 12 --advection quick --threads 1 --out "$OUT/E_quick"
p --n 12 --length 12 --height 6 --width 6 --t-end 30 --t-avg 12 --advection quick --wall slip --threads 1 --out "$OUT/E_slip"
p --n 12 --length 12 --height 10 --width 10 --t-end 30 --t-avg 12 --advection quick --wall slip --threads 1 --out "$OUT/slip_box10"
p --n 16 --length 12 --height 6 --width 6 --t-end 30 --t-avg 12 --advection quick --wall slip --threads 1 --out "$OUT/E16_slip"
