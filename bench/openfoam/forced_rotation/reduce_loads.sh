#!/bin/bash
# Reduces the force/moment history of a forced-rotation case (make_case.sh, run_case.sh) to the
# figures wb_fluid forced-rotation reports: time-weighted means and rms of C_D = F_x / (q A),
# C_L = F_y / (q A), C_M = M_z / (q A L) and C_S = F_z / (q A) over whole rotations after the first
# (the transient), with q = rho U^2 / 2 = 0.5 and A = L = 1 (3D: L x L; 2D: unit depth), plus the
# mean C_M of each measured rotation, and phase means over 12 bins of the angle of attack
# alpha = omega t mod 180 deg (the plate starts edgewise, as in wb_fluid). Writes DIR/loads.csv
# (t, cd, cl, cm, cs), DIR/phase.csv (alpha_deg, cd, cl, cm) and DIR/summary.json, each through a
# temporary file and a rename.
#   reduce_loads.sh DIR
set -euo pipefail
DIR=${1:?usage: reduce_loads.sh DIR}
F="$DIR/postProcessing/loads/0/force.dat"; M="$DIR/postProcessing/loads/0/moment.dat"
[ -s "$F" ] && [ -s "$M" ] || { echo "reduce_loads.sh: no force history in $DIR/postProcessing/loads/0" >&2; exit 1; }
# the temporaries go on any failure: no half-written output is left behind
trap 'rm -f "$DIR/loads.csv.tmp" "$DIR/phase.csv.tmp" "$DIR/summary.json.tmp"' EXIT
val() { awk -v k="$1" '$1 == k { print $2 }' "$DIR/case.txt"; }
W=$(val omega_star); ROT=$(val rotations)
paste <(grep -v '^#' "$F" | tr -d '()') <(grep -v '^#' "$M" | tr -d '()') |
awk -v w="$W" -v rot="$ROT" -v csv="$DIR/loads.csv.tmp" -v js="$DIR/summary.json.tmp" -v ph="$DIR/phase.csv.tmp" -v dim="$(val dim)" -v n="$(val n)" -v re="$(val re)" -v rd="$(val radius)" '
BEGIN { pi = 3.14159265358979; T = 2 * pi / w; tA = T; tB = int(rot + 1e-9) * T; if (tB <= tA) { print "reduce_loads.sh: rotations = " rot " leaves no measured rotation (need >= 2)" > "/dev/stderr"; norot = 1; exit 1 } tprev = 0; print "t,cd,cl,cm,cs" > csv }
{
	for (c = 1; c <= 14; c++) if (c <= 4 || c == 14) if ($c !~ /^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/) bad = 1
	t = $1; cd = $2 / 0.5; cl = $3 / 0.5; cs = $4 / 0.5; cm = $14 / 0.5
	printf "%.10g,%.10g,%.10g,%.10g,%.10g\n", t, cd, cl, cm, cs > csv
	# the step (tprev, t] carries these loads; count its part inside [tA, tB]
	a = (tprev > tA) ? tprev : tA; b = (t < tB) ? t : tB
	if (b > a) {
		h = b - a; sw += h
		scd += cd * h; scl += cl * h; scm += cm * h; scs += cs * h
		qcd += cd * cd * h; qcl += cl * cl * h; qcm += cm * cm * h; qcs += cs * cs * h
		k = int((0.5 * (a + b) - tA) / T); rm[k] += cm * h; rw[k] += h
		# phase bin of the mid-time of the step (steps are far shorter than a bin)
		j = int(((0.5 * (a + b) * w * 180 / pi) % 180) / 15); pw[j] += h; pd[j] += cd * h; pl[j] += cl * h; pm[j] += cm * h
	}
	tprev = t; steps++
}
END {
	if (norot) exit 1
	if (bad) { print "reduce_loads.sh: a non-number in the force history" > "/dev/stderr"; exit 1 }
	if (sw <= 0) { print "reduce_loads.sh: no step inside the window (at least 2 rotations are needed)" > "/dev/stderr"; exit 1 }
	if (tprev < tB - 0.02 * T) { printf "reduce_loads.sh: the run ended at t = %g, before the window end %g\n", tprev, tB > "/dev/stderr"; exit 1 }
	print "alpha_deg,cd,cl,cm" > ph
	for (j = 0; j < 12; j++) printf "%g,%.10g,%.10g,%.10g\n", 15 * j + 7.5, pd[j] / pw[j], pl[j] / pw[j], pm[j] / pw[j] > ph
	per = ""
	for (k = 0; k < int(rot + 1e-9) - 1; k++) per = per (k ? ", " : "") sprintf("%.10g", rm[k] / rw[k])
	printf "{\n  \"case\": \"openfoam-forced-rotation\",\n  \"dim\": %d,\n  \"cells_per_chord\": %d,\n  \"re\": %g,\n  \"radius_chords\": %g,\n  \"omega_star\": %g,\n  \"steps\": %d,\n  \"cycles_averaged\": %.6g,\n", dim, n, re, rd, w, steps, sw / T > js
	printf "  \"cd_mean\": %.10g,\n  \"cl_mean\": %.10g,\n  \"cm_mean\": %.10g,\n  \"cs_mean\": %.10g,\n", scd / sw, scl / sw, scm / sw, scs / sw > js
	printf "  \"cd_rms\": %.10g,\n  \"cl_rms\": %.10g,\n  \"cm_rms\": %.10g,\n  \"cs_rms\": %.10g,\n", sqrt(qcd / sw), sqrt(qcl / sw), sqrt(qcm / sw), sqrt(qcs / sw) > js
	printf "  \"cm_per_rotation\": [%s]\n}\n", per > js
}'
mv "$DIR/loads.csv.tmp" "$DIR/loads.csv"
mv "$DIR/phase.csv.tmp" "$DIR/phase.csv"
mv "$DIR/summary.json.tmp" "$DIR/summary.json"
cat "$DIR/summary.json"
