#!/bin/bash
# Reproduces the building-wake numbers of docs/models/wind-fields.md ("The flow around a
# building"): the 2D strip (6 cells per H, box 10 H high) and the 3D cube (6 m, 6 and 8 cells per H,
# box 5 H high, 3 H beside each side wall), log law over category II, 20 m/s at 10 m. Prints the
# blockage, X_R/H and the largest mean reverse speed over U(H) of each. About 5 CPU s for the
# strip, 1 and 3 CPU minutes for the cubes (one thread each).
#
#   reproduce.sh [BIN]      (BIN: the folder of wb_wake, default build/bin)
set -euo pipefail
BIN=${1:-build/bin}
echo "strip, 6 cells per H"
"$BIN/wb_wake" --dim 2 --cells-per-height 6 --upstream 3 --downstream 12 --top 10 --spin-up 40 --average 80
for n in 6 8; do
	echo "cube, $n cells per H"
	"$BIN/wb_wake" --dim 3 --cells-per-height "$n" --length 6 --width 6 --upstream 3 --downstream 8 --fringe 2 \
		--top 5 --side 3 --spin-up 20 --average 60
done
