#!/usr/bin/env python3
"""Writes an OpenFOAM v1912 case of a 2D rectangular plate falling freely in a quiescent fluid
(overPimpleDyMFoam, sixDoFRigidBodyMotion on an overset mesh): the body-fitted reference for the
free-fall validation (docs/validation/falling-plate-openfoam.md).

    make_case.py DIR [--background-n N] [--component-n M] [--end-time T]
                     [--half-width W] [--bottom YB] [--relaxation A] [--outer-correctors K]

Non-dimensional units: chord l = 1, fluid density rho_f = 1, g = 9.81; so lengths are in l,
times in l / (1 m/s) when l = 1 m. Thickness h = l/8, plate density rho_s = 2.7, kinematic
viscosity nu = 1.5e-3, depth 1 (2D: one cell, empty front and back). The plate starts at rest,
centre at the origin, chord tilted by theta0 = 11.5 deg anticlockwise about +Z (the end at +X up).

Meshes: a component square [-R, R]^2 (R = 1.5) around the plate with a rectangular hole l x h
(8 blocks, spacing 1/M in X and about 1/M in Y), tilted by theta0 (the block vertices are rotated,
which rotates every mesh point since the blocks are straight-edged), and a uniform background
[-W, W] x [YB, 3] at spacing 1/N with closed no-slip walls. Both are merged into one mesh with two
zones (zoneID 0 background, 1 component).

Buoyancy: overPimpleDyMFoam solves for the kinematic pressure without a hydrostatic part, so the
fluid pushes no buoyancy on the plate; the sixDoF gravity is g_eff = g (1 - rho_f / rho_s).

Coupling: the plate's added mass (broadside, pi l^2 rho_f / 4) is about 2.3 times its own mass, so
the sixDoF acceleration is under-relaxed (default 0.4) with 3 outer PIMPLE correctors moving the
mesh each time (docs/validation/falling-plate-openfoam.md: 0.7 oscillates and grows).

The case's numbers are also written to DIR/case.txt (one "key value" a line).
"""
import argparse
import math
import os
import sys
import tempfile

# physical parameters (non-dimensional, see the docstring)
CHORD = 1.0
THICKNESS = CHORD / 8.0
RHO_F = 1.0
RHO_S = 2.7
NU = 1.5e-3
G = 9.81
THETA0_DEG = 11.5
DEPTH = 1.0
COMPONENT_HALF = 1.5   # R: half side of the component square
TOP = 3.0              # background top (the plate starts at y = 0)


def fail(msg):
	sys.stderr.write("make_case.py: " + msg + "\n")
	sys.exit(2)


def header(obj, cls="dictionary"):
	return ("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class %s;\n    object %s;\n}\n\n" % (cls, obj))


def vec(v):
	return "(%s)" % " ".join("%.12g" % c for c in v)


def writeFile(path, text):
	# atomic: temp file in the same folder, then rename
	d = os.path.dirname(path)
	os.makedirs(d, exist_ok=True)
	fd, tmp = tempfile.mkstemp(dir=d, prefix=".tmp_")
	with os.fdopen(fd, "w") as f:
		f.write(text)
	os.chmod(tmp, 0o644)
	os.replace(tmp, path)


def hexFaces(v):
	# outward-ordered faces of hex (v0..v7): x-min, x-max, y-min, y-max, z-min, z-max
	return {
		"xmin": (v[0], v[4], v[7], v[3]), "xmax": (v[1], v[2], v[6], v[5]),
		"ymin": (v[0], v[1], v[5], v[4]), "ymax": (v[3], v[7], v[6], v[2]),
		"zmin": (v[0], v[3], v[2], v[1]), "zmax": (v[4], v[5], v[6], v[7]),
	}


def faceList(faces):
	return "\n".join("            (%s)" % " ".join(str(i) for i in f) for f in faces)


def componentMesh(m, theta):
	"""blockMeshDict of the component: 8 blocks around the l x h hole, rotated by theta (rad)."""
	xs = [-COMPONENT_HALF, -CHORD / 2, CHORD / 2, COMPONENT_HALF]
	ys = [-COMPONENT_HALF, -THICKNESS / 2, THICKNESS / 2, COMPONENT_HALF]
	nx = [int(round(m * (xs[i + 1] - xs[i]))) for i in range(3)]
	nOut = int(m * (COMPONENT_HALF - THICKNESS / 2))  # about 1/m spacing beside the plate
	ny = [nOut, int(round(m * THICKNESS)), nOut]
	c, s = math.cos(theta), math.sin(theta)
	zs = [-DEPTH / 2, DEPTH / 2]
	verts = []
	for z in zs:
		for y in ys:
			for x in xs:
				verts.append((c * x - s * y, s * x + c * y, z))

	def vid(i, j, k):
		return k * 16 + j * 4 + i
	blocks, plate, sides, fb = [], [], [], []
	cells = 0
	for j in range(3):
		for i in range(3):
			if i == 1 and j == 1:
				continue
			v = [vid(i, j, 0), vid(i + 1, j, 0), vid(i + 1, j + 1, 0), vid(i, j + 1, 0),
				vid(i, j, 1), vid(i + 1, j, 1), vid(i + 1, j + 1, 1), vid(i, j + 1, 1)]
			blocks.append("    hex (%s) (%d %d 1) simpleGrading (1 1 1)" % (" ".join(map(str, v)), nx[i], ny[j]))
			cells += nx[i] * ny[j]
			f = hexFaces(v)
			fb += [f["zmin"], f["zmax"]]
			if i == 0:
				sides.append(f["xmin"])
			if i == 2:
				sides.append(f["xmax"])
			if j == 0:
				sides.append(f["ymin"])
			if j == 2:
				sides.append(f["ymax"])
			# faces on the hole
			if (i, j) == (1, 0):
				plate.append(f["ymax"])
			if (i, j) == (1, 2):
				plate.append(f["ymin"])
			if (i, j) == (0, 1):
				plate.append(f["xmax"])
			if (i, j) == (2, 1):
				plate.append(f["xmin"])
	text = header("blockMeshDict") + "scale 1;\n\n// component square of half side %g around the plate, tilted by %g deg\nvertices\n(\n" % (
		COMPONENT_HALF, math.degrees(theta))
	text += "\n".join("    " + vec(p) for p in verts) + "\n);\n\nblocks\n(\n" + "\n".join(blocks) + "\n);\n\nedges ();\n\n"
	text += "boundary\n(\n"
	text += "    sides\n    {\n        type overset;\n        faces\n        (\n%s\n        );\n    }\n" % faceList(sides)
	text += "    plate\n    {\n        type wall;\n        faces\n        (\n%s\n        );\n    }\n" % faceList(plate)
	text += "    frontAndBack\n    {\n        type empty;\n        faces\n        (\n%s\n        );\n    }\n" % faceList(fb)
	text += ");\n\nmergePatchPairs ();\n"
	return text, cells, nx, ny


def backgroundMesh(n, w, yb):
	nx, ny = int(round(2 * w * n)), int(round((TOP - yb) * n))
	verts = [(-w, yb, -DEPTH / 2), (w, yb, -DEPTH / 2), (w, TOP, -DEPTH / 2), (-w, TOP, -DEPTH / 2),
		(-w, yb, DEPTH / 2), (w, yb, DEPTH / 2), (w, TOP, DEPTH / 2), (-w, TOP, DEPTH / 2)]
	f = hexFaces(list(range(8)))
	text = header("blockMeshDict") + "scale 1;\n\n// background [-%g, %g] x [%g, %g] at spacing 1/%d\nvertices\n(\n" % (w, w, yb, TOP, n)
	text += "\n".join("    " + vec(p) for p in verts) + "\n);\n\n"
	text += "blocks\n(\n    hex (0 1 2 3 4 5 6 7) (%d %d 1) simpleGrading (1 1 1)\n);\n\nedges ();\n\n" % (nx, ny)
	text += "boundary\n(\n"
	# an empty overset patch first, so that overset interpolation comes before the other conditions
	text += "    oversetPatch\n    {\n        type overset;\n        faces ();\n    }\n"
	text += "    walls\n    {\n        type wall;\n        faces\n        (\n%s\n        );\n    }\n" % faceList(
		[f["xmin"], f["xmax"], f["ymin"], f["ymax"]])
	text += "    frontAndBack\n    {\n        type empty;\n        faces\n        (\n%s\n        );\n    }\n" % faceList(
		[f["zmin"], f["zmax"]])
	text += ");\n\nmergePatchPairs ();\n"
	return text, nx * ny, nx, ny


def field(name, cls, dims, internal, patches):
	text = header(name, cls) + "dimensions %s;\n\ninternalField uniform %s;\n\nboundaryField\n{\n" % (dims, internal)
	text += "    #includeEtc \"caseDicts/setConstraintTypes\"\n"
	for p, bc in patches:
		text += "    %s\n    {\n%s    }\n" % (p, "".join("        %s;\n" % e for e in bc))
	return text + "}\n"


def main():
	ap = argparse.ArgumentParser(description="Writes the OpenFOAM falling-plate case.")
	ap.add_argument("dir")
	ap.add_argument("--background-n", type=int, default=12, help="background cells per chord (spacing 1/N)")
	ap.add_argument("--component-n", type=int, default=None, help="component cells per chord (default 2 N)")
	ap.add_argument("--end-time", type=float, default=20.0, help="end time (l / (m/s))")
	ap.add_argument("--half-width", type=float, default=6.0, help="background half width W (chords)")
	ap.add_argument("--bottom", type=float, default=None, help="background bottom YB (default -(1.4 T + 4), rounded down)")
	ap.add_argument("--relaxation", type=float, default=0.4, help="sixDoF accelerationRelaxation")
	ap.add_argument("--outer-correctors", type=int, default=3, help="PIMPLE nOuterCorrectors")
	a = ap.parse_args()
	n = a.background_n
	m = a.component_n if a.component_n is not None else 2 * n
	if n < 4 or n > 96:
		fail("--background-n = %d is out of range: must be in [4, 96]" % n)
	if m < 8 or m > 192 or m % 8 != 0:
		fail("--component-n = %d is out of range: must be a multiple of 8 in [8, 192] (whole cells across h = l/8)" % m)
	if not (a.end_time > 0 and a.end_time <= 200):
		fail("--end-time = %g is out of range: must be in (0, 200]" % a.end_time)
	if not (a.half_width >= 3 and a.half_width <= 50) or abs(a.half_width * n - round(a.half_width * n)) > 1e-9:
		fail("--half-width = %g is out of range: must be in [3, 50] and a whole number of background cells" % a.half_width)
	yb = a.bottom if a.bottom is not None else -math.ceil(1.4 * a.end_time + 4.0)
	if not (yb <= -3 and yb >= -400) or abs(yb * n - round(yb * n)) > 1e-9:
		fail("--bottom = %g is out of range: must be in [-400, -3] and a whole number of background cells" % yb)
	if not (a.relaxation > 0 and a.relaxation <= 1):
		fail("--relaxation = %g is out of range: must be in (0, 1]" % a.relaxation)
	if a.outer_correctors < 1 or a.outer_correctors > 20:
		fail("--outer-correctors = %d is out of range: must be in [1, 20]" % a.outer_correctors)
	d = a.dir
	theta = math.radians(THETA0_DEG)
	w = a.half_width

	compText, compCells, cnx, cny = componentMesh(m, theta)
	backText, backCells, bnx, bny = backgroundMesh(n, w, yb)
	writeFile(os.path.join(d, "component/system/blockMeshDict"), compText)
	writeFile(os.path.join(d, "system/blockMeshDict"), backText)
	# blockMesh in component/ needs a controlDict of its own
	ctrlMin = header("controlDict") + "application blockMesh;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime 1;\ndeltaT 1;\nwriteControl timeStep;\nwriteInterval 1;\n"
	writeFile(os.path.join(d, "component/system/controlDict"), ctrlMin)
	writeFile(os.path.join(d, "component/system/fvSchemes"), header("fvSchemes"))
	writeFile(os.path.join(d, "component/system/fvSolution"), header("fvSolution"))

	# zones: c0 = the background (a region seeded in its corner), c1 = the rest
	seed = (-w + 0.5 / n, yb + 0.5 / n, 0.0)
	writeFile(os.path.join(d, "system/topoSetDict"), header("topoSetDict") +
		"actions\n(\n"
		"    { name c0; type cellSet; action new; source regionToCell; insidePoints (%s); }\n"
		"    { name c1; type cellSet; action new; source cellToCell; set c0; }\n"
		"    { name c1; type cellSet; action invert; }\n);\n" % vec(seed))
	writeFile(os.path.join(d, "system/setFieldsDict"), header("setFieldsDict") +
		"defaultFieldValues ( volScalarFieldValue zoneID 123 );\n\nregions\n(\n"
		"    cellToCell { set c0; fieldValues ( volScalarFieldValue zoneID 0 ); }\n"
		"    cellToCell { set c1; fieldValues ( volScalarFieldValue zoneID 1 ); }\n);\n")

	# fields (kept in 0.orig; the run script copies them to 0)
	ov = [("oversetPatch", ["type overset"]), ("sides", ["type overset"])]
	writeFile(os.path.join(d, "0.orig/U"), field("U", "volVectorField", "[0 1 -1 0 0 0 0]", "(0 0 0)", ov + [
		("plate", ["type movingWallVelocity", "value uniform (0 0 0)"]), ("walls", ["type noSlip"])]))
	writeFile(os.path.join(d, "0.orig/p"), field("p", "volScalarField", "[0 2 -2 0 0 0 0]", "0", ov + [
		("plate", ["type zeroGradient"]), ("walls", ["type zeroGradient"])]))
	writeFile(os.path.join(d, "0.orig/zoneID"), field("zoneID", "volScalarField", "[0 0 0 0 0 0 0]", "0", ov + [
		("\".*\"", ["type zeroGradient"])]))
	writeFile(os.path.join(d, "0.orig/pointDisplacement"), field("pointDisplacement", "pointVectorField", "[0 1 0 0 0 0 0]", "(0 0 0)", [
		("oversetPatch", ["patchType overset", "type zeroGradient"]), ("sides", ["patchType overset", "type zeroGradient"]),
		("plate", ["type calculated", "value uniform (0 0 0)"]), ("walls", ["type fixedValue", "value uniform (0 0 0)"])]))

	# body: plate mass and inertia about its centre, per unit depth
	mass = RHO_S * CHORD * THICKNESS * DEPTH
	inertia = (mass * (THICKNESS ** 2 + DEPTH ** 2) / 12.0, mass * (CHORD ** 2 + DEPTH ** 2) / 12.0,
		mass * (CHORD ** 2 + THICKNESS ** 2) / 12.0)
	gEff = G * (1.0 - RHO_F / RHO_S)
	c, s = math.cos(theta), math.sin(theta)
	# orientation Q: global = Q & body (row by row); the body's x axis along the chord
	q = (c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
	addedMassRatio = math.pi * CHORD ** 2 / 4.0 * RHO_F / mass
	writeFile(os.path.join(d, "constant/dynamicMeshDict"), header("dynamicMeshDict") +
		"dynamicFvMesh dynamicOversetFvMesh;\nmotionSolverLibs (sixDoFRigidBodyMotion);\nsolver sixDoFRigidBodyMotion;\n\n"
		"sixDoFRigidBodyMotionCoeffs\n{\n"
		"    patches (plate);\n"
		"    // the whole component moves rigidly; the background is another region, so it stays\n"
		"    innerDistance 100;\n    outerDistance 101;\n"
		"    centreOfMass (0 0 0);\n"
		"    // rho_s l h depth, rho_s = %g, l = %g, h = %g, depth = %g\n"
		"    mass %.12g;\n"
		"    momentOfInertia (%.12g %.12g %.12g);\n"
		"    orientation (%s);\n"
		"    // g (1 - rho_f / rho_s): the solver's pressure holds no hydrostatic part\n"
		"    g (0 %.12g 0);\n"
		"    rho rhoInf;\n    rhoInf %g;\n    report on;\n"
		"    // broadside added mass / mass = %.3f: relaxed below 2 / (1 + %.3f) = %.3f\n"
		"    accelerationRelaxation %g;\n"
		"    solver { type Newmark; }\n"
		"    constraints\n    {\n"
		"        inPlane { sixDoFRigidBodyMotionConstraint plane; normal (0 0 1); }\n"
		"        zAxis { sixDoFRigidBodyMotionConstraint axis; axis (0 0 1); }\n"
		"    }\n}\n" % (RHO_S, CHORD, THICKNESS, DEPTH, mass, inertia[0], inertia[1], inertia[2],
			" ".join("%.12g" % x for x in q), -gEff, RHO_F, addedMassRatio, addedMassRatio,
			2.0 / (1.0 + addedMassRatio), a.relaxation))
	writeFile(os.path.join(d, "constant/transportProperties"), header("transportProperties") +
		"transportModel Newtonian;\nnu [0 2 -1 0 0 0 0] %g;\n" % NU)
	writeFile(os.path.join(d, "constant/turbulenceProperties"), header("turbulenceProperties") +
		"simulationType laminar;\n")

	writeFile(os.path.join(d, "system/controlDict"), header("controlDict") +
		"libs (overset fvMotionSolvers);\napplication overPimpleDyMFoam;\n"
		"startFrom latestTime;\nstartTime 0;\nstopAt endTime;\nendTime %g;\n"
		"deltaT 0.001;\nwriteControl adjustable;\nwriteInterval 1;\npurgeWrite 2;\n"
		"writeFormat binary;\nwritePrecision 10;\nwriteCompression off;\ntimeFormat general;\ntimePrecision 8;\n"
		"runTimeModifiable false;\nadjustTimeStep yes;\nmaxCo 0.8;\nmaxDeltaT 0.02;\n" % a.end_time)
	writeFile(os.path.join(d, "system/fvSchemes"), header("fvSchemes") +
		"ddtSchemes { default Euler; }\n"
		"gradSchemes { default Gauss linear; }\n"
		"divSchemes\n{\n    default none;\n    div(phi,U) Gauss limitedLinearV 1;\n"
		"    div((nuEff*dev2(T(grad(U))))) Gauss linear;\n}\n"
		"laplacianSchemes { default Gauss linear corrected; }\n"
		"interpolationSchemes { default linear; }\n"
		"snGradSchemes { default corrected; }\n"
		"oversetInterpolation { method inverseDistance; }\n"
		"fluxRequired { default no; pcorr; p; }\n")
	pref = (w - 0.5, TOP - 0.5, 0.0)
	writeFile(os.path.join(d, "system/fvSolution"), header("fvSolution") +
		"solvers\n{\n"
		"    p { solver PBiCGStab; preconditioner DILU; tolerance 1e-7; relTol 0.01; }\n"
		"    pFinal { $p; relTol 0; }\n"
		"    \"pcorr.*\" { solver PBiCGStab; preconditioner DILU; tolerance 1e-7; relTol 0; }\n"
		"    \"U.*\" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-7; relTol 0; }\n"
		"}\n\n"
		"PIMPLE\n{\n    momentumPredictor true;\n    correctPhi false;\n    oversetAdjustPhi true;\n"
		"    nOuterCorrectors %d;\n    nCorrectors 2;\n    nNonOrthogonalCorrectors 0;\n    ddtCorr true;\n"
		"    moveMeshOuterCorrectors true;\n    pRefPoint %s;\n    pRefValue 0;\n}\n\n"
		"relaxationFactors { equations { \".*\" 1; } }\n" % (a.outer_correctors, vec(pref)))
	writeFile(os.path.join(d, "system/decomposeParDict"), header("decomposeParDict") +
		"numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (1 2 1); }\n")

	info = [
		("chord", CHORD), ("thickness", THICKNESS), ("rho_f", RHO_F), ("rho_s", RHO_S), ("nu", NU), ("g", G),
		("g_eff", gEff), ("theta0_deg", THETA0_DEG), ("mass", mass), ("inertia_z", inertia[2]),
		("added_mass_ratio", addedMassRatio), ("relaxation", a.relaxation), ("outer_correctors", a.outer_correctors),
		("background_n", n), ("component_n", m), ("half_width", w), ("bottom", yb), ("top", TOP),
		("component_half", COMPONENT_HALF), ("end_time", a.end_time),
		("background_cells", backCells), ("background_nx", bnx), ("background_ny", bny),
		("component_cells", compCells), ("component_nx", sum(cnx)), ("component_ny", sum(cny)),
		("cells", backCells + compCells),
	]
	writeFile(os.path.join(d, "case.txt"), "".join("%s %s\n" % (k, ("%.12g" % v) if isinstance(v, float) else v) for k, v in info))


if __name__ == "__main__":
	main()
