#!/bin/bash
# Runs the OpenFOAM forced-rotation reference at several rates and writes the coefficient table in
# the columns of docs/models/static-coefficients.md (the table wb_fluid forced-rotation --sweep 1 writes):
#   sweep.sh OUTDIR --omega-list 0.4,0.75,1.2 [make_case.sh options: --dim, --n, --rotations,
#            --radius, --re] [--np 1|2]
# Each rate gets its own case OUTDIR/w<omega*>; OUTDIR/coefficients.csv has omega_star, CD_mean,
# CL_mean (the Magnus-sense magnitude, -C_L for omega > 0), CM_mean, CD_rms, CL_rms, CM_rms, and
# OUTDIR/sweep_signed.csv the signed means plus cs_mean, cs_rms. A case already reduced
# (w<omega*>/summary.json present) is not run again.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
OUT=${1:?usage: sweep.sh OUTDIR --omega-list W1,W2,... [--dim D] [--n N] [--rotations R] [--radius RD] [--re RE] [--np 1|2]}
shift
LIST=""; NP=2; PASS=()
while [ $# -gt 0 ]; do
	case "$1" in
	--omega-list) LIST=$2; shift 2 ;;
	--np) NP=$2; shift 2 ;;
	--dim|--n|--rotations|--radius|--re) PASS+=("$1" "$2"); shift 2 ;;
	*) echo "sweep.sh: unknown option '$1'" >&2; exit 2 ;;
	esac
done
[ -n "$LIST" ] || { echo "sweep.sh: --omega-list is required (e.g. 0.4,0.75,1.2)" >&2; exit 2; }
mkdir -p "$OUT"
IFS=, read -r -a WS <<<"$LIST"
for w in "${WS[@]}"; do
	d="$OUT/w$w"
	[ -f "$d/summary.json" ] && continue
	"$HERE/make_case.sh" "$d" --omega-star "$w" "${PASS[@]}" > /dev/null
	"$HERE/run_case.sh" "$d" --np "$NP" > /dev/null
done
num() { awk -v k="\"$1\":" '$1 == k { v = $2; sub(/,$/, "", v); print v }' "$2"; }
echo "omega_star,CD_mean,CL_mean,CM_mean,CD_rms,CL_rms,CM_rms" > "$OUT/coefficients.csv.tmp"
echo "omega_star,cd_mean,cl_mean,cm_mean,cd_rms,cl_rms,cm_rms,cs_mean,cs_rms" > "$OUT/sweep_signed.csv.tmp"
for w in "${WS[@]}"; do
	s="$OUT/w$w/summary.json"
	cd=$(num cd_mean "$s"); cl=$(num cl_mean "$s"); cm=$(num cm_mean "$s")
	rms="$(num cd_rms "$s"),$(num cl_rms "$s"),$(num cm_rms "$s")"
	echo "$w,$cd,$(awk -v c="$cl" 'BEGIN { printf "%.10g", -c }'),$cm,$rms" >> "$OUT/coefficients.csv.tmp"
	echo "$w,$cd,$cl,$cm,$rms,$(num cs_mean "$s"),$(num cs_rms "$s")" >> "$OUT/sweep_signed.csv.tmp"
done
mv "$OUT/coefficients.csv.tmp" "$OUT/coefficients.csv"
mv "$OUT/sweep_signed.csv.tmp" "$OUT/sweep_signed.csv"
cat "$OUT/coefficients.csv"
