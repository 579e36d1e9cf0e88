// windborne: debris shapes (see body_shape.h).
#include "windborne/body_shape.h"

#include <cmath>
#include <sstream>

#include "windborne/errors.h"

namespace wb {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

BodyShape BodyShape::plate(const PlateGeometry& g)
{
	return {ShapeKind::Plate, btVector3(g.length, g.thickness, g.width)};
}

BodyShape BodyShape::box(const btVector3& extent_P)
{
	return {ShapeKind::Box, extent_P};
}

BodyShape BodyShape::sphere(double radius)
{
	return {ShapeKind::Sphere, btVector3(2 * radius, 2 * radius, 2 * radius)};
}

PlateGeometry BodyShape::plateGeometry() const
{
	PlateGeometry g;
	g.length = extent_P.x();
	g.thickness = extent_P.y();
	g.width = extent_P.z();
	return g;
}

double BodyShape::volume() const
{
	if (kind == ShapeKind::Sphere)
	{
		const double R = radius();
		return 4.0 / 3.0 * kPi * R * R * R;
	}
	return extent_P.x() * extent_P.y() * extent_P.z();
}

double BodyShape::referenceLength() const
{
	return extent_P.x();
}

double BodyShape::referenceArea() const
{
	if (kind == ShapeKind::Sphere)
	{
		const double R = radius();
		return kPi * R * R;
	}
	return extent_P.x() * extent_P.z();
}

btVector3 BodyShape::inertia(double mass) const
{
	if (kind == ShapeKind::Sphere)
	{
		const double R = radius(), I = 0.4 * mass * R * R;
		return btVector3(I, I, I);
	}
	// solid cuboid about its centroid (docs/models/conventions.md for the plate)
	const double a = extent_P.x(), b = extent_P.y(), c = extent_P.z();
	return btVector3(mass * (b * b + c * c) / 12.0, mass * (a * a + c * c) / 12.0, mass * (a * a + b * b) / 12.0);
}

std::string shapeName(ShapeKind kind)
{
	switch (kind)
	{
	case ShapeKind::Plate: return "plate";
	case ShapeKind::Box: return "box";
	case ShapeKind::Sphere: return "sphere";
	}
	return "unknown";
}

void validate(const BodyShape& shape)
{
	if (shape.kind != ShapeKind::Plate && shape.kind != ShapeKind::Box && shape.kind != ShapeKind::Sphere)
		throw InputError("shape kind = " + std::to_string(int(shape.kind)) + " is out of range: must be plate, box or sphere");
	const char* names[3] = {"extent_P.x", "extent_P.y", "extent_P.z"};
	for (int i = 0; i < 3; ++i)
		requirePositive(names[i], shape.extent_P[i], "m");
	if (shape.kind == ShapeKind::Sphere &&
	    !(shape.extent_P.x() == shape.extent_P.y() && shape.extent_P.y() == shape.extent_P.z()))
	{
		std::ostringstream s;
		s.precision(10);
		s << "sphere extent_P = (" << shape.extent_P.x() << ", " << shape.extent_P.y() << ", " << shape.extent_P.z()
		  << ") m is out of range: a sphere's three extents must all equal its diameter";
		throw InputError(s.str());
	}
}

}  // namespace wb
