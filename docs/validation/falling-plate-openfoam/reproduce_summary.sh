#!/bin/bash
# The summary and the recorded runs of docs/validation/falling-plate-openfoam.md: the 2D falling
# plate with OpenFOAM v1912 (overPimpleDyMFoam, sixDoF, overset) on grid (a) (background 1/12,
# component 24 per l) and grid (b) (1/24, 48 per l) to t = 22, one process each at nice 19; then
# the trajectories, the summary JSON (reduce.py) and the figures (plot.sh, wb_plotcsv).
#
#   reproduce_summary.sh OUT [BIN]
#
# Run from the repository's top folder. OUT: a scratch folder for the cases and the reduced data;
# BIN: the folder of wb_plotcsv (default build/bin). RESUME=1 continues runs stopped part-way from
# their latest written time. OpenFOAM: `apt-get install -y --no-install-recommends openfoam`.
# Cost: grid (a) about 2.4 CPU hours, grid (b) about 41 CPU hours (Limits).
set -euo pipefail
OUT=${1:?usage: reproduce_summary.sh OUT [BIN]}
BIN=${2:-build/bin}
S=$(pwd)/bench/openfoam/falling_plate
mkdir -p "$OUT/data"
D=$OUT/data
for g in "a12 12 24" "b24 24 48"; do
	set -- $g
	if [ "${RESUME:-0}" = 1 ]; then
		nice -n 19 "$S/run_case.sh" "$OUT/$1" --resume
	else
		"$S/make_case.py" "$OUT/$1" --background-n $2 --component-n $3 --end-time 22
		nice -n 19 "$S/run_case.sh" "$OUT/$1"
	fi
	[ -f "$OUT/$1/trajectory.csv" ] || "$S/parse_log.py" "$OUT/$1" "$OUT/$1/trajectory.csv"
	cp "$OUT/$1/trajectory.csv" "$D/trajectory_n$2_m$3.csv"
	cat "$OUT/$1/case.txt" "$OUT/$1/run_stats.txt" > "$D/run_n$2_m$3.txt"
done
"$S/reduce.py" "$D/openfoam_summary.json" n12_m24="$D/trajectory_n12_m24.csv,$D/run_n12_m24.txt" \
	n24_m48="$D/trajectory_n24_m48.csv,$D/run_n24_m48.txt"
"$S/plot.sh" "$BIN/wb_plotcsv" "$D/falling_plate" \
	"1/12, 24 per l"="$D/trajectory_n12_m24.csv@thick" "1/24, 48 per l"="$D/trajectory_n24_m48.csv" \
	"independent run, 1/12"=docs/validation/data/falling_plate/notes_b4_first_swing.csv@points
