#!/usr/bin/env bash
# The seed's reference flight with every model (docs/validation/coupled-flight.md section 5):
# QS1, QS2 (ESTIMATE coefficients), QS2 with our 3D forced-rotation table, QS3D and the coupled
# CFD model at 16 cells per length (its defaults) and at 10; then the table and the plots.
# The L/16 flight costs about 15 CPU minutes, the L/10 one about 3.
#   docs/validation/coupled/reference_flight.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
B="${1:-build}/bin"
OUT="${2:-reference_flight}"
D=docs/validation/coupled/data/reference_flight
TABLE=data/validation/forced-rotation/ibm/forced_rotation_3d_n12_slip_coefficients.csv
mkdir -p "$OUT" "$D"
fly() {
	local name=$1; shift
	mkdir -p "$OUT/$name"
	[ -f "$OUT/$name/summary.json" ] || "$B/wb_flight" --alpha0 30 "$@" --out "$OUT/$name/traj.csv" \
		--summary "$OUT/$name/summary.json" --plot "$OUT/$name/plot.png"
}
fly qs1 --model qs1
fly qs2 --model qs2
fly qs2_table --model qs2 --coefficients "$TABLE"
fly qs3d --model qs3d
fly cfd_n10 --model cfd --cells-per-length 10 --dt 0.005 --threads 1
fly cfd_n16 --model cfd --threads 1
python3 docs/validation/coupled/reference_flight.py "$D" "CFD L/16=$OUT/cfd_n16" "CFD L/10=$OUT/cfd_n10" \
	"QS1=$OUT/qs1" "QS2=$OUT/qs2" "QS2 CFD table=$OUT/qs2_table" "QS3D=$OUT/qs3d"
s=()
for n in "cfd_n16:CFD L/16:thick" "cfd_n10:CFD L/10:line" "qs1:QS1:line" "qs2:QS2:dashed" \
	"qs2_table:QS2 CFD table:line" "qs3d:QS3D:dashed"; do
	IFS=: read -r key label style <<< "$n"
	s+=(--series "$D/$key.csv:X:Y:$label:$style")
done
"$B/wb_plotcsv" --out "$D/reference_flight.png" --title "Reference flight, alpha0 = 30 deg, 10 m, 20 m/s: trajectory" \
	--xlabel "x [m]" --ylabel "y [m]" --ymin 0 --legend tr "${s[@]//:X:Y:/:x:y:}"
"$B/wb_plotcsv" --out "$D/reference_flight_omega.png" --title "The seed's reference flight: rotation rate" \
	--xlabel "t [s]" --ylabel "omega* = |omega| L / |U - v|" --ymin 0 --legend tr "${s[@]//:X:Y:/:t:omega_star:}"
"$B/wb_plotcsv" --out "$D/reference_flight_speed.png" --title "The seed's reference flight: translational speed" \
	--xlabel "t [s]" --ylabel "|v| [m/s]" --ymin 0 --legend tl "${s[@]//:X:Y:/:t:speed:}"
