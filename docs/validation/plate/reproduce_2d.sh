#!/bin/bash
# Table "2D strip" of docs/validation/plate.md: the strip at L/16 with inflow turbulence and the
# start-up kick, no edge retraction. Cost: about 3 CPU min.
#
#   reproduce_2d.sh OUT [BIN]
#
# OUT: a new folder for the runs (one subfolder each); BIN: the folder of wb_fluid (default
# build/bin). Each run's summary.json holds cd_mean.
set -euo pipefail
OUT=${1:?usage: $(basename "$0") OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
p() { "$BIN/wb_fluid" plate "$@"; }
p --dim 2 --n 16 --t-end 40 --t-avg 15 --retraction 0 --out "$OUT/strip"
