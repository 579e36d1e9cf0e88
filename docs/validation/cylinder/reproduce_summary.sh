#!/bin/bash
# The summary table of docs/validation/cylinder.md: the unconfined cylinder at D/20 (25 D x 20 D box)
# and D/16 (30 D x 30 D box), and the Schäfer-Turek 2D-2 channel at D/20 and D/40.
#
#   reproduce_summary.sh OUT [BIN]
#
# OUT: a new folder for the runs (one subfolder each); BIN: the folder of wb_fluid (default
# build/bin). Cost: about 15 CPU min in all, one thread. Each run's summary.json holds Cd, Cl and St.
set -euo pipefail
OUT=${1:?usage: reproduce_summary.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
"$BIN/wb_fluid" cylinder --n 20 --threads 1 --out "$OUT/cyl20"
"$BIN/wb_fluid" cylinder --n 16 --length 30 --height 30 --threads 1 --out "$OUT/cyl16"
"$BIN/wb_fluid" cylinder --confined 1 --n 20 --threads 1 --out "$OUT/st20"
"$BIN/wb_fluid" cylinder --confined 1 --n 40 --threads 1 --out "$OUT/st40"
