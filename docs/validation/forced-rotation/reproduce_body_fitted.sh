#!/bin/bash
# The body-fitted columns of docs/validation/forced-rotation.md: OpenFOAM v1912 (Debian package
# openfoam, on PATH) on a mesh that turns with the plate, k-omega SST, 2D at L/12, L/24, L/48 and
# 3D at L/12 (and L/16 at 0.75), through bench/openfoam/forced_rotation/.
#
#   reproduce_body_fitted.sh OUT [BIN]
#
# OUT: a new folder for the runs (one subfolder each); BIN: the folder of the tools (default
# build/bin). Cost: 2D 1-2 min per point; 3D L/12 8-21 min per point on 2 processes, L/16 37 min.
# BIN is not used (OpenFOAM only). Laminar runs: set simulationType laminar in
# DIR/constant/turbulenceProperties before run_case.sh.
# The recorded results are in data/validation/forced-rotation/ (runs.md lists every run).
set -euo pipefail
OUT=${1:?usage: reproduce_body_fitted.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
S=bench/openfoam/forced_rotation
for n in 12 24; do "$S/sweep.sh" "$OUT/of2d_n$n" --dim 2 --n $n --omega-list 0.4,0.75,1.2 --np 2; done
"$S/sweep.sh" "$OUT/of2d_n24_hi" --dim 2 --n 24 --omega-list 2.0,2.5,3.5,5.0 --np 2
"$S/make_case.sh" "$OUT/of2d_n48_1.2" --dim 2 --n 48 --omega-star 1.2 && "$S/run_case.sh" "$OUT/of2d_n48_1.2" --np 2
"$S/sweep.sh" "$OUT/of3d_n12" --dim 3 --n 12 --omega-list 0.4,0.75,1.2 --np 2
"$S/make_case.sh" "$OUT/of3d_n16_0.75" --dim 3 --n 16 --omega-star 0.75 && "$S/run_case.sh" "$OUT/of3d_n16_0.75" --np 2
