#!/bin/bash
# Writes an OpenFOAM v1912 case for a thin square plate (or a 2D plate section) in forced rotation
# about its span axis Z in a uniform stream: the independent RANS reference for wb_fluid
# forced-rotation (docs/validation/forced-rotation.md, "Method").
#
#   make_case.sh DIR --dim 2|3 --n N --omega-star W [--rotations R] [--radius RD] [--re RE]
#
# R (default 3) whole rotations: the first is the transient, the rest are measured.
#
# Units: chord L = 1 m, stream U = 1 m/s along +X, so t is in L/U and omega* = omega [rad/s].
# The whole mesh (a cylinder of radius RD around Z, default 10 L) turns rigidly with the plate
# (solidBody rotatingMotion), so the plate keeps its cells. The outer cylinder is a far field
# (freestreamVelocity/freestreamPressure: in- or outflow by the local flux); in 3D the end caps
# z = +-ZE are slip walls. The plate is a zero-thickness two-sided wall baffle (chord along X at
# t = 0, Y = 0; span |z| <= 0.5 in 3D). Turbulence: k-omega SST with wall functions, inflow
# intensity 1 % and length scale 0.02 L (the seed's inlet values). N = cells per chord on the
# plate (the inner square [-0.5, 0.5]^2 is N x N).
set -euo pipefail
die() { echo "make_case.sh: $*" >&2; exit 2; }
[ $# -ge 1 ] || die "usage: make_case.sh DIR --dim 2|3 --n N --omega-star W [--rotations R] [--radius RD] [--re RE]"
DIR=$1; shift
DIM=3; N=12; W=""; ROT=3; RD=10; RE=100000
while [ $# -gt 0 ]; do
	case "$1" in
	--dim) DIM=$2; shift 2 ;;
	--n) N=$2; shift 2 ;;
	--omega-star) W=$2; shift 2 ;;
	--rotations) ROT=$2; shift 2 ;;
	--radius) RD=$2; shift 2 ;;
	--re) RE=$2; shift 2 ;;
	*) die "unknown option '$1'" ;;
	esac
done
[ "$DIM" = 2 ] || [ "$DIM" = 3 ] || die "--dim = $DIM is out of range: must be 2 or 3"
[[ "$N" =~ ^[0-9]+$ ]] && [ "$N" -ge 4 ] && [ $((N % 2)) -eq 0 ] || die "--n = $N is out of range: must be an even integer >= 4"
awk -v w="$W" 'BEGIN { exit !(w + 0 > 0 && w + 0 <= 10) }' || die "--omega-star = '$W' is out of range: must be in (0, 10]"
[[ "$ROT" =~ ^[0-9]+$ ]] && [ "$ROT" -ge 2 ] || die "--rotations = $ROT is out of range: must be a whole number >= 2 (1 transient, the rest measured)"
awk -v r="$RD" 'BEGIN { exit !(r + 0 >= 3) }' || die "--radius = $RD is out of range: must be >= 3 (chords)"
awk -v r="$RE" 'BEGIN { exit !(r + 0 >= 100) }' || die "--re = $RE is out of range: must be >= 100"
mkdir -p "$DIR"/system "$DIR"/constant "$DIR"/0.orig

# numbers the dictionaries need, from awk (no #calc: it needs a compiler)
read -r NU T_END DT0 M GRAD_R NZ GRAD_Z ZE <<<"$(awk -v n="$N" -v w="$W" -v rot="$ROT" -v rd="$RD" -v re="$RE" '
BEGIN {
	pi = 3.14159265358979; h = 1.0 / n
	nu = 1.0 / re; tend = rot * 2 * pi / w; dt0 = 0.2 * h
	# radial cells: geometric, growing by 8 % a cell from h at the inner square out to RD
	len = rd - 0.6; r = 1.08; m = int(log(1 + len * (r - 1) / h) / log(r)) + 1
	gr = r ^ (m - 1)
	# span: the end caps ZE = 5 L from the centre, cells growing from h at the tips
	ze = 5.0; lz = ze - 0.5; mz = 4
	for (;;) { rz = exp(log(0.5 / h) / (mz - 1)); s = h * (rz ^ mz - 1) / (rz - 1); if (s >= lz || mz > 400) break; mz++ }
	printf "%.10g %.10g %.10g %d %.6g %d %.6g %.6g\n", nu, tend, dt0, m, gr, mz, rz ^ (mz - 1), ze
}')"

hdr() { echo "FoamFile { version 2.0; format ascii; class ${2:-dictionary}; object $1; }"; }

if [ "$DIM" = 3 ]; then
	ZLIST="-$ZE -0.5 0.5 $ZE"
	ZCELLS="$NZ $N $NZ"
	ZGRADE="$(awk -v g="$GRAD_Z" 'BEGIN { printf "%.6g 1 %.6g", 1 / g, g }')"
else
	ZLIST="-0.5 0.5"
	ZCELLS="1"
	ZGRADE="1"
fi
awk -v r="$RD" -v n="$N" -v m="$M" -v gr="$GRAD_R" \
    -v zlist="$ZLIST" -v zcells="$ZCELLS" -v zgrade="$ZGRADE" -v dim="$DIM" -v hdr="$(hdr blockMeshDict)" '
BEGIN {
	nz = split(zlist, Z, " "); split(zcells, ZC, " "); split(zgrade, ZG, " ")
	# in-plane points: 0..5 on the inner square of half-side s (corners and mid-sides), 6..11 on
	# the far-field circle of radius r at the same angles
	s = 0.5; c = r * cos(3.14159265358979 / 4)
	px[0] = -s; py[0] = -s; px[1] = s; py[1] = -s; px[2] = s; py[2] = 0; px[3] = s; py[3] = s; px[4] = -s; py[4] = s; px[5] = -s; py[5] = 0
	px[6] = -c; py[6] = -c; px[7] = c; py[7] = -c; px[8] = r; py[8] = 0; px[9] = c; py[9] = c; px[10] = -c; py[10] = c; px[11] = -r; py[11] = 0
	np = 12
	print hdr
	print "scale 1;"
	print "vertices ("
	for (k = 1; k <= nz; k++) for (i = 0; i < np; i++) printf "  (%.10g %.10g %.10g)\n", px[i], py[i], Z[k]
	print ");"
	# in-plane quads (counter-clockwise seen from +Z), cells (i j), grading along i and j
	nq = 0
	q(0, 1, 2, 5, n, n / 2, 1, 1); q(5, 2, 3, 4, n, n / 2, 1, 1)                 # inner square, below and above the plate
	q(1, 7, 8, 2, m, n / 2, gr, 1); q(2, 8, 9, 3, m, n / 2, gr, 1)               # +x side of the O-grid
	q(3, 9, 10, 4, m, n, gr, 1); q(4, 10, 11, 5, m, n / 2, gr, 1)                # +y, -x (upper)
	q(5, 11, 6, 0, m, n / 2, gr, 1); q(0, 6, 7, 1, m, n, gr, 1)                  # -x (lower), -y
	print "blocks ("
	for (k = 1; k < nz; k++)
		for (b = 0; b < nq; b++) {
			o0 = (k - 1) * np; o1 = k * np
			printf "  hex (%d %d %d %d %d %d %d %d) (%d %d %d) simpleGrading (%s %s %s)\n", QA[b] + o0, QB[b] + o0, QC[b] + o0, QD[b] + o0,
			       QA[b] + o1, QB[b] + o1, QC[b] + o1, QD[b] + o1, QI[b], QJ[b], ZC[k], QGI[b], QGJ[b], ZG[k]
		}
	print ");"
	# outer arcs between consecutive outer points, on every z level
	split("6 7 8 9 10 11", O, " ")
	ang[6] = 225; ang[7] = 315; ang[8] = 360; ang[9] = 405; ang[10] = 495; ang[11] = 540
	print "edges ("
	for (k = 1; k <= nz; k++) {
		o = (k - 1) * np
		for (e = 0; e < 6; e++) {
			a = 6 + e; b2 = (e == 5) ? 6 : 7 + e
			mid = (ang[a] + ((e == 5) ? 585 : ang[b2])) / 2 * 3.14159265358979 / 180
			printf "  arc %d %d (%.10g %.10g %.10g)\n", a + o, b2 + o, r * cos(mid), r * sin(mid), Z[k]
		}
	}
	print ");"
	print "boundary ("
	print "  farfield { type patch; faces ("
	for (k = 1; k < nz; k++) {
		o0 = (k - 1) * np; o1 = k * np
		for (e = 0; e < 6; e++) { a = 6 + e; b2 = (e == 5) ? 6 : 7 + e; printf "    (%d %d %d %d)\n", a + o0, b2 + o0, b2 + o1, a + o1 }
	}
	print "  ); }"
	if (dim == 3) {
		print "  caps { type patch; faces ("
		for (b = 0; b < nq; b++) {
			printf "    (%d %d %d %d)\n", QA[b], QD[b], QC[b], QB[b]
			o = (nz - 1) * np; printf "    (%d %d %d %d)\n", QA[b] + o, QB[b] + o, QC[b] + o, QD[b] + o
		}
		print "  ); }"
	} else {
		print "  frontAndBack { type empty; faces ("
		for (b = 0; b < nq; b++) { printf "    (%d %d %d %d)\n", QA[b], QD[b], QC[b], QB[b]; o = np; printf "    (%d %d %d %d)\n", QA[b] + o, QB[b] + o, QC[b] + o, QD[b] + o }
		print "  ); }"
	}
	print ");"
}
function q(a, b, c, d, ni, nj, gi, gj) { QA[nq] = a; QB[nq] = b; QC[nq] = c; QD[nq] = d; QI[nq] = ni; QJ[nq] = nj; QGI[nq] = gi; QGJ[nq] = gj; nq++ }
' > "$DIR/system/blockMeshDict"

# plate: the inner square's internal faces on y = 0 (|x| < 0.5, and |z| < 0.5 in 3D) become a baffle
cat > "$DIR/system/topoSetDict" <<END
$(hdr topoSetDict)
actions (
  { name plateFaces; type faceSet; action new; source boxToFace; box (-0.501 -0.001 -0.501) (0.501 0.001 0.501); }
  { name plate; type faceZoneSet; action new; source setToFaceZone; faceSet plateFaces; }
);
END
cat > "$DIR/system/createBafflesDict" <<END
$(hdr createBafflesDict)
internalFacesOnly true;
baffles { plate { type faceZone; zoneName plate;
  patches { master { name plate; type wall; } slave { name plate; type wall; } } } }
END
cat > "$DIR/system/decomposeParDict" <<END
$(hdr decomposeParDict)
numberOfSubdomains 2;
method simple;
coeffs { n (2 1 1); }
END
# the window: whole rotations after the first (the transient), in the time-stamped force files
cat > "$DIR/system/controlDict" <<END
$(hdr controlDict)
application pimpleFoam;
libs (fvMotionSolvers);
startFrom latestTime; startTime 0; stopAt endTime; endTime $T_END;
deltaT $DT0; adjustTimeStep yes; maxCo 0.8; maxDeltaT 0.05;
writeControl runTime; writeInterval $T_END; purgeWrite 1;
writeFormat binary; writePrecision 10; timeFormat general; timePrecision 10;
runTimeModifiable false;
functions {
  loads { type forces; libs (forces); writeControl timeStep; writeInterval 1;
    patches (plate); rho rhoInf; rhoInf 1; CofR (0 0 0); }
}
END
cat > "$DIR/system/fvSchemes" <<END
$(hdr fvSchemes)
ddtSchemes { default backward; }
gradSchemes { default Gauss linear; grad(U) cellLimited Gauss linear 1; }
divSchemes { default none; div(phi,U) Gauss linearUpwind grad(U);
  div(phi,k) Gauss limitedLinear 1; div(phi,omega) Gauss limitedLinear 1;
  div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear limited corrected 0.5; }
interpolationSchemes { default linear; }
snGradSchemes { default limited corrected 0.5; }
wallDist { method meshWave; }
END
cat > "$DIR/system/fvSolution" <<END
$(hdr fvSolution)
solvers {
  p { solver GAMG; smoother GaussSeidel; tolerance 1e-7; relTol 0.01; }
  pFinal { \$p; relTol 0; }
  "(U|k|omega)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-7; relTol 0.1; }
  "(U|k|omega)Final" { \$U; relTol 0; }
}
PIMPLE { nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 1; momentumPredictor yes; correctPhi no; }
END
cat > "$DIR/constant/dynamicMeshDict" <<END
$(hdr dynamicMeshDict)
dynamicFvMesh dynamicMotionSolverFvMesh;
motionSolverLibs (fvMotionSolvers);
motionSolver solidBody;
solidBodyMotionFunction rotatingMotion;
origin (0 0 0);
axis (0 0 1);
omega $W;
END
cat > "$DIR/constant/transportProperties" <<END
$(hdr transportProperties)
transportModel Newtonian;
nu [0 2 -1 0 0 0 0] $NU;
END
cat > "$DIR/constant/turbulenceProperties" <<END
$(hdr turbulenceProperties)
simulationType RAS;
RAS { RASModel kOmegaSST; turbulence on; printCoeffs off; }
END
# inflow turbulence: I = 1 % (k = 1.5 (I U)^2), length scale 0.02 L (omega = sqrt(k) / (Cmu^0.25 l))
K0=1.5e-4; OM0=1.118
if [ "$DIM" = 3 ]; then SIDE="caps { type slip; }"; else SIDE="frontAndBack { type empty; }"; fi
cat > "$DIR/0.orig/U" <<END
$(hdr U volVectorField)
dimensions [0 1 -1 0 0 0 0];
internalField uniform (1 0 0);
boundaryField {
  farfield { type freestreamVelocity; freestreamValue uniform (1 0 0); }
  plate { type movingWallVelocity; value uniform (0 0 0); }
  $SIDE
}
END
# a scalar field: name, dimensions, internal value, far-field and plate conditions
scalarField() {
	cat > "$DIR/0.orig/$1" <<END
$(hdr "$1" volScalarField)
dimensions $2;
internalField uniform $3;
boundaryField {
  farfield { $4 }
  plate { $5 }
  $SIDE
}
END
}
scalarField p "[0 2 -2 0 0 0 0]" 0 "type freestreamPressure; freestreamValue uniform 0;" "type zeroGradient;"
scalarField k "[0 2 -2 0 0 0 0]" "$K0" "type inletOutlet; inletValue uniform $K0; value uniform $K0;" \
	"type kqRWallFunction; value uniform $K0;"
scalarField omega "[0 0 -1 0 0 0 0]" "$OM0" "type inletOutlet; inletValue uniform $OM0; value uniform $OM0;" \
	"type omegaWallFunction; value uniform $OM0;"
scalarField nut "[0 2 -1 0 0 0 0]" 0 "type calculated; value uniform 0;" "type nutkWallFunction; value uniform 0;"
# the case's own record, read by reduce_loads.sh
cat > "$DIR/case.txt" <<END
dim $DIM
n $N
omega_star $W
rotations $ROT
radius $RD
re $RE
radial_cells $M
span_cells_outside $NZ
END
echo "$DIR: dim $DIM, L/$N on the plate, omega* $W, $ROT rotations (t_end $T_END L/U), radius $RD L, Re $RE"
