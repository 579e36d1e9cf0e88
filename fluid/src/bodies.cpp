// windborne fluid: shapes, marker generation and rigid kinematics (see bodies.h, docs/models/ibm.md).
#include "windborne/fluid/bodies.h"

#include "ibm_detail.h"

#include "windborne/fluid/errors.h"

#include <cmath>
#include <sstream>

namespace wb::fluid {

void detail::inputError(const std::string& message)
{
	throw InputError(message);
}

namespace {

const double kPi = 3.14159265358979323846;

int divisions(double length, double spacing)
{
	return std::max(1, static_cast<int>(std::lround(length / spacing)));
}

void requireSize(const char* name, double value, bool allowZero)
{
	if (!std::isfinite(value) || value < 0.0 || (!allowZero && value == 0.0))
	{
		std::ostringstream os;
		os << name << " = " << value << " m is out of range: must be " << (allowZero ? ">= 0" : "> 0")
		   << " m";
		detail::inputError(os.str());
	}
}

void validate(const ShapeDef& s, int dim)
{
	if (dim != 2 && dim != 3)
	{
		std::ostringstream os;
		os << "dim = " << dim << " is out of range: must be 2 or 3";
		detail::inputError(os.str());
	}
	double smallest = 0.0;
	switch (s.kind)
	{
	case ShapeKind::Plate:
		requireSize("plate chord size.x", s.size.x(), false);
		requireSize("plate thickness size.y", s.size.y(), true);
		if (dim == 3)
			requireSize("plate span size.z", s.size.z(), false);
		// in-plane sizes (a sheet retracts its edges; a thick plate checks 2 r_d < t when its
		// markers are made)
		smallest = dim == 3 ? std::min(s.size.x(), s.size.z()) : s.size.x();
		break;
	case ShapeKind::Box:
		requireSize("box size.x", s.size.x(), false);
		requireSize("box size.y", s.size.y(), false);
		if (dim == 3)
			requireSize("box size.z", s.size.z(), false);
		smallest = dim == 3 ? s.size.minCoeff() : std::min(s.size.x(), s.size.y());
		break;
	case ShapeKind::Sphere:
		if (dim != 3)
			detail::inputError("shape Sphere exists only for dim = 3 (use Circle for dim = 2)");
		requireSize("sphere radius", s.radius, false);
		smallest = 2.0 * s.radius;
		break;
	case ShapeKind::Circle:
		if (dim != 2)
			detail::inputError("shape Circle exists only for dim = 2 (use Sphere for dim = 3)");
		requireSize("circle radius", s.radius, false);
		smallest = 2.0 * s.radius;
		break;
	}
	if (!std::isfinite(s.retraction) || s.retraction < 0.0 ||
	    (s.retraction > 0.0 && s.retraction >= 0.5 * smallest))
	{
		std::ostringstream os;
		os << "retraction = " << s.retraction << " m is out of range: must be >= 0 m and < " << 0.5 * smallest
		   << " m (half the smallest body size)";
		detail::inputError(os.str());
	}
}

// markers at the centres of an n1 x n2 subdivision of a rectangle centred at c with edge
// vectors e1, e2 (full lengths), each carrying patch area * h
void rectangleMarkers(std::vector<Marker>& out, const Eigen::Vector3d& c, const Eigen::Vector3d& e1,
                      const Eigen::Vector3d& e2, double spacing, double h)
{
	const int n1 = divisions(e1.norm(), spacing);
	const int n2 = divisions(e2.norm(), spacing);
	const double area = e1.norm() * e2.norm() / (n1 * n2);
	const Eigen::Vector3d n = e1.cross(e2).normalized();
	for (int i = 0; i < n1; ++i)
		for (int j = 0; j < n2; ++j)
		{
			const Eigen::Vector3d r = c + ((i + 0.5) / n1 - 0.5) * e1 + ((j + 0.5) / n2 - 0.5) * e2;
			out.push_back({r, area * h, n});
		}
}

// markers at the centres of n subdivisions of a segment centred at c with full vector e
// (2D: each carries length * h)
void segmentMarkers(std::vector<Marker>& out, const Eigen::Vector3d& c, const Eigen::Vector3d& e,
                    double spacing, double h)
{
	const int n = divisions(e.norm(), spacing);
	const double len = e.norm() / n;
	// the in-plane normal of a 2D segment
	const Eigen::Vector3d normal = Eigen::Vector3d(-e.y(), e.x(), 0.0).normalized();
	for (int i = 0; i < n; ++i)
		out.push_back({c + ((i + 0.5) / n - 0.5) * e, len * h, normal});
}

void boxMarkers(std::vector<Marker>& out, const Eigen::Vector3d& full, int dim, double spacing, double h)
{
	const Eigen::Vector3d half = 0.5 * full;
	if (dim == 2)
	{
		// four edges of the rectangle in the body xy plane
		for (int sgn = -1; sgn <= 1; sgn += 2)
		{
			segmentMarkers(out, Eigen::Vector3d(0.0, sgn * half.y(), 0.0), Eigen::Vector3d(full.x(), 0.0, 0.0),
			               spacing, h);
			segmentMarkers(out, Eigen::Vector3d(sgn * half.x(), 0.0, 0.0), Eigen::Vector3d(0.0, full.y(), 0.0),
			               spacing, h);
		}
		return;
	}
	const Eigen::Vector3d ex(full.x(), 0.0, 0.0), ey(0.0, full.y(), 0.0), ez(0.0, 0.0, full.z());
	for (int sgn = -1; sgn <= 1; sgn += 2)
	{
		rectangleMarkers(out, Eigen::Vector3d(sgn * half.x(), 0.0, 0.0), ey, ez, spacing, h);
		rectangleMarkers(out, Eigen::Vector3d(0.0, sgn * half.y(), 0.0), ex, ez, spacing, h);
		rectangleMarkers(out, Eigen::Vector3d(0.0, 0.0, sgn * half.z()), ex, ey, spacing, h);
	}
}

}  // namespace

std::vector<Marker> generateMarkers(const ShapeDef& shape, int dim, double spacing, double h)
{
	validate(shape, dim);
	if (!std::isfinite(spacing) || spacing <= 0.0)
	{
		std::ostringstream os;
		os << "marker spacing = " << spacing << " m is out of range: must be > 0 m";
		detail::inputError(os.str());
	}
	if (!std::isfinite(h) || h <= 0.0)
	{
		std::ostringstream os;
		os << "marker shell thickness h = " << h << " m is out of range: must be > 0 m";
		detail::inputError(os.str());
	}
	std::vector<Marker> out;
	const double rd = shape.retraction;
	switch (shape.kind)
	{
	case ShapeKind::Plate:
	{
		const double t = shape.size.y();
		if (t < spacing)
		{
			// zero-thickness model: one sheet on the mid-surface; retraction pulls its edges in
			// (none across the sheet), like the closed shapes' surfaces
			const double L = shape.size.x() - 2.0 * rd, W = shape.size.z() - 2.0 * rd;
			if (dim == 2)
				segmentMarkers(out, Eigen::Vector3d::Zero(), Eigen::Vector3d(L, 0.0, 0.0), spacing, h);
			else
				rectangleMarkers(out, Eigen::Vector3d::Zero(), Eigen::Vector3d(L, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, W),
				                 spacing, h);
		}
		else
		{
			// resolved thickness: a closed box with both faces and the rims
			if (2.0 * rd >= t)
			{
				std::ostringstream os;
				os << "retraction = " << rd << " m is out of range: must be < half the plate thickness " << 0.5 * t << " m";
				detail::inputError(os.str());
			}
			boxMarkers(out, shape.size - Eigen::Vector3d::Constant(2.0 * rd), dim, spacing, h);
		}
		break;
	}
	case ShapeKind::Box:
		boxMarkers(out, shape.size - Eigen::Vector3d::Constant(2.0 * rd), dim, spacing, h);
		break;
	case ShapeKind::Circle:
	{
		const double r = shape.radius - rd;
		const int n = std::max(8, static_cast<int>(std::lround(2.0 * kPi * r / spacing)));
		const double len = 2.0 * kPi * r / n;
		for (int i = 0; i < n; ++i)
		{
			const double a = 2.0 * kPi * (i + 0.5) / n;
			const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
			out.push_back({r * radial, len * h, radial});
		}
		break;
	}
	case ShapeKind::Sphere:
	{
		// Fibonacci (golden-angle) lattice: near-uniform spacing, equal areas
		const double r = shape.radius - rd;
		const double area = 4.0 * kPi * r * r;
		const int n = std::max(12, static_cast<int>(std::lround(area / (spacing * spacing))));
		const double golden = kPi * (3.0 - std::sqrt(5.0));
		for (int i = 0; i < n; ++i)
		{
			const double z = 1.0 - (2.0 * i + 1.0) / n;
			const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
			const double a = golden * i;
			const Eigen::Vector3d radial(rho * std::cos(a), rho * std::sin(a), z);
			out.push_back({r * radial, area / n * h, radial});
		}
		break;
	}
	}
	return out;
}

double shapeVolume(const ShapeDef& shape, int dim)
{
	validate(shape, dim);
	switch (shape.kind)
	{
	case ShapeKind::Plate:
	case ShapeKind::Box:
		return dim == 2 ? shape.size.x() * shape.size.y() : shape.size.prod();
	case ShapeKind::Sphere:
		return 4.0 / 3.0 * kPi * std::pow(shape.radius, 3);
	case ShapeKind::Circle:
		return kPi * shape.radius * shape.radius;
	}
	return 0.0;
}

Eigen::Matrix3d shapeUnitInertia(const ShapeDef& shape, int dim)
{
	const double m = shapeVolume(shape, dim);
	Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
	switch (shape.kind)
	{
	case ShapeKind::Plate:
	case ShapeKind::Box:
	{
		const Eigen::Vector3d s2 = shape.size.cwiseProduct(shape.size);
		if (dim == 2)
			I(2, 2) = m * (s2.x() + s2.y()) / 12.0;
		else
			I.diagonal() = Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()) * (m / 12.0);
		break;
	}
	case ShapeKind::Sphere:
		I.diagonal().setConstant(0.4 * m * shape.radius * shape.radius);
		break;
	case ShapeKind::Circle:
		I(2, 2) = 0.5 * m * shape.radius * shape.radius;
		break;
	}
	return I;
}

RigidState advanceRigid(const RigidState& s, const Eigen::Vector3d& V_WG, double dt)
{
	RigidState out = s;
	out.p_GB = s.p_GB + (s.v_WB - V_WG) * dt;
	const double angle = s.w_WB.norm() * dt;
	if (angle > 0.0)
		out.R_WB = Eigen::AngleAxisd(angle, s.w_WB.normalized()).toRotationMatrix() * s.R_WB;
	return out;
}

Eigen::Matrix3d rotationFromQuaternion(double w, double x, double y, double z)
{
	const double n = std::sqrt(w * w + x * x + y * y + z * z);
	if (!std::isfinite(n) || n <= 0.0)
	{
		std::ostringstream os;
		os << "quaternion norm = " << n << " is out of range: must be finite and > 0";
		detail::inputError(os.str());
	}
	return Eigen::Quaterniond(w / n, x / n, y / n, z / n).toRotationMatrix();
}

}  // namespace wb::fluid
