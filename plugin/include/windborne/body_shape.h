// windborne: the shapes of debris bodies (plates, boxes, spheres) as the force models see them.
#ifndef WINDBORNE_BODY_SHAPE_H
#define WINDBORNE_BODY_SHAPE_H

#include <string>

#include <LinearMath/btVector3.h>

#include "windborne/precision.h"

namespace wb {

// Plate geometry in its body frame P: body x along the chord L, body y along the thickness t
// (the plate normal), body z along the span W (docs/models/conventions.md).
struct PlateGeometry {
	double length = 1.0;       // chord L [m], body x
	double width = 1.0;        // span W [m], body z
	double thickness = 0.0254; // thickness t [m], body y
	double area() const { return length * width; }  // planform area A = L W [m^2]
};

enum class ShapeKind {
	Plate,   // a thin rectangular sheet: chord along body x, thickness along body y, span along body z
	Box,     // a rectangular box (compact and rod-type debris)
	Sphere,  // a sphere (compact debris; the settling-sphere validations)
};

// The geometry of one body in its body frame P (origin at the centroid). Extents are FULL sizes
// along the body axes [m]: a plate's (chord L, thickness t, span W), a box's (a, b, c), a sphere's
// (D, D, D). Coefficients are referred to referenceLength() and referenceArea().
struct BodyShape {
	ShapeKind kind = ShapeKind::Plate;
	btVector3 extent_P{1.0, 0.0254, 1.0};  // full sizes along body x, y, z [m], all > 0

	static BodyShape plate(const PlateGeometry& g);
	static BodyShape box(const btVector3& extent_P);
	static BodyShape sphere(double radius);

	// the plate geometry of a plate (chord = x, thickness = y, span = z); for other shapes the same
	// mapping of the extents
	PlateGeometry plateGeometry() const;
	double radius() const { return 0.5 * extent_P.x(); }  // spheres [m]
	double volume() const;                                // [m^3]
	// reference length [m]: plate chord L, box extent along x, sphere diameter D
	double referenceLength() const;
	// reference area [m^2]: plate planform L W, box x-extent times z-extent (the face that a
	// rotation about z sweeps), sphere frontal area pi R^2
	double referenceArea() const;
	// principal inertia about the centroid for a body of uniform density and this mass [kg m^2]
	btVector3 inertia(double mass) const;
};

// "plate", "box" or "sphere"
std::string shapeName(ShapeKind kind);

// Throws wb::InputError naming the bad field (non-positive or non-finite extents; a sphere whose
// three extents differ).
void validate(const BodyShape& shape);

}  // namespace wb

#endif
