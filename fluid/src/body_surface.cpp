// windborne fluid: surface meshes of rigid bodies (see body_surface.h).
#include "windborne/fluid/body_surface.h"

#include "windborne/fluid/errors.h"
#include "windborne/fluid/solver.h"

#include <cmath>
#include <sstream>
#include <string>

namespace wb::fluid {

namespace {

const double kPi = 3.14159265358979323846;

void requireSize(const char* name, double value, bool allowZero)
{
	if (!std::isfinite(value) || value < 0.0 || (!allowZero && value == 0.0))
	{
		std::ostringstream os;
		os << name << " = " << value << " m is out of range: must be " << (allowZero ? ">= 0" : "> 0") << " m";
		throw InputError(os.str());
	}
}

void requireFinite(const char* name, const Eigen::MatrixXd& m)
{
	if (!m.allFinite())
		throw InputError(std::string("body state ") + name + " is not finite");
}

void validate(const ShapeDef& s, const RigidState& st, const SurfacePlacement& place)
{
	if (place.dim != 2 && place.dim != 3)
		throw InputError("surface placement dim = " + std::to_string(place.dim) + " is out of range: must be 2 or 3");
	if (place.segments < 8 || place.segments > 1024)
		throw InputError("surface placement segments = " + std::to_string(place.segments) +
		                 " is out of range: must be in [8, 1024]");
	requireFinite("framePosition_W", place.framePosition_W);
	if (place.dim == 2 && !(std::isfinite(place.zMin_W) && std::isfinite(place.zMax_W) && place.zMin_W < place.zMax_W))
	{
		std::ostringstream os;
		os << "surface placement z range [zMin_W, zMax_W] = [" << place.zMin_W << ", " << place.zMax_W
		   << "] m is invalid: must be finite with zMin_W < zMax_W";
		throw InputError(os.str());
	}
	const bool three = place.dim == 3;
	switch (s.kind)
	{
	case ShapeKind::Plate:
		requireSize("plate chord size.x", s.size.x(), false);
		requireSize("plate thickness size.y", s.size.y(), true);
		if (three)
			requireSize("plate span size.z", s.size.z(), false);
		break;
	case ShapeKind::Box:
		requireSize("box size.x", s.size.x(), false);
		requireSize("box size.y", s.size.y(), false);
		if (three)
			requireSize("box size.z", s.size.z(), false);
		break;
	case ShapeKind::Sphere:
		if (!three)
			throw InputError("shape kind Sphere exists only in 3D (dim = 2 given): use Circle");
		requireSize("sphere radius", s.radius, false);
		break;
	case ShapeKind::Circle:
		if (three)
			throw InputError("shape kind Circle exists only in 2D (dim = 3 given): use Sphere");
		requireSize("circle radius", s.radius, false);
		break;
	}
	requireFinite("p_GB", st.p_GB);
	requireFinite("R_WB", st.R_WB);
	requireFinite("v_WB", st.v_WB);
	requireFinite("w_WB", st.w_WB);
}

void addPolygon(SurfaceMesh& m, std::initializer_list<std::int64_t> ids, std::int64_t base)
{
	for (std::int64_t q : ids)
		m.connectivity.push_back(base + q);
	m.offsets.push_back(std::int64_t(m.connectivity.size()));
}

// the body-frame points (r_B) and polygons of a 3D shape
SurfaceMesh bodyFrameMesh3d(const ShapeDef& s, int segments)
{
	SurfaceMesh m;
	auto box = [&m](double a, double b, double c)
	{
		// corner q has the signs of bits (x: 1, y: 2, z: 4)
		for (int q = 0; q < 8; ++q)
			m.points_W.emplace_back((q & 1 ? a : -a), (q & 2 ? b : -b), (q & 4 ? c : -c));
		addPolygon(m, {0, 4, 6, 2}, 0);  // -x
		addPolygon(m, {1, 3, 7, 5}, 0);  // +x
		addPolygon(m, {0, 1, 5, 4}, 0);  // -y
		addPolygon(m, {2, 6, 7, 3}, 0);  // +y
		addPolygon(m, {0, 2, 3, 1}, 0);  // -z
		addPolygon(m, {4, 5, 7, 6}, 0);  // +z
		m.closed = true;
	};
	switch (s.kind)
	{
	case ShapeKind::Plate:
		if (s.size.y() > 0.0)
			box(0.5 * s.size.x(), 0.5 * s.size.y(), 0.5 * s.size.z());
		else
		{
			// the sheet in the body xz plane, normal +y
			const double a = 0.5 * s.size.x(), c = 0.5 * s.size.z();
			m.points_W = {{-a, 0.0, -c}, {-a, 0.0, c}, {a, 0.0, c}, {a, 0.0, -c}};
			addPolygon(m, {0, 1, 2, 3}, 0);
		}
		break;
	case ShapeKind::Box:
		box(0.5 * s.size.x(), 0.5 * s.size.y(), 0.5 * s.size.z());
		break;
	default:
	{
		// sphere: pole, nLat - 1 rings of nLon points, pole
		const int nLon = segments, nLat = std::max(4, segments / 2);
		const double R = s.radius;
		m.points_W.emplace_back(0.0, 0.0, R);
		for (int k = 1; k < nLat; ++k)
		{
			const double th = kPi * k / nLat;
			for (int j = 0; j < nLon; ++j)
			{
				const double ph = 2.0 * kPi * j / nLon;
				m.points_W.emplace_back(R * std::sin(th) * std::cos(ph), R * std::sin(th) * std::sin(ph), R * std::cos(th));
			}
		}
		m.points_W.emplace_back(0.0, 0.0, -R);
		const std::int64_t south = std::int64_t(m.points_W.size()) - 1;
		auto ring = [nLon](int k, int j) { return std::int64_t(1 + (k - 1) * nLon + (j % nLon)); };
		for (int j = 0; j < nLon; ++j)
			addPolygon(m, {0, ring(1, j), ring(1, j + 1)}, 0);
		for (int k = 1; k + 1 < nLat; ++k)
			for (int j = 0; j < nLon; ++j)
			{
				addPolygon(m, {ring(k, j), ring(k + 1, j), ring(k + 1, j + 1)}, 0);
				addPolygon(m, {ring(k, j), ring(k + 1, j + 1), ring(k, j + 1)}, 0);
			}
		for (int j = 0; j < nLon; ++j)
			addPolygon(m, {south, ring(nLat - 1, j + 1), ring(nLat - 1, j)}, 0);
		m.closed = true;
		break;
	}
	}
	return m;
}

// the body-frame outline of a 2D shape in the xy plane (counter-clockwise); open = a single line
std::vector<Eigen::Vector2d> outline2d(const ShapeDef& s, int segments, bool& open)
{
	open = false;
	auto rect = [](double a, double b)
	{
		return std::vector<Eigen::Vector2d>{{-a, -b}, {a, -b}, {a, b}, {-a, b}};
	};
	switch (s.kind)
	{
	case ShapeKind::Plate:
		if (s.size.y() > 0.0)
			return rect(0.5 * s.size.x(), 0.5 * s.size.y());
		open = true;
		return {{-0.5 * s.size.x(), 0.0}, {0.5 * s.size.x(), 0.0}};
	case ShapeKind::Box:
		return rect(0.5 * s.size.x(), 0.5 * s.size.y());
	default:
	{
		std::vector<Eigen::Vector2d> c;
		for (int j = 0; j < segments; ++j)
		{
			const double ph = 2.0 * kPi * j / segments;
			c.emplace_back(s.radius * std::cos(ph), s.radius * std::sin(ph));
		}
		return c;
	}
	}
}

}  // namespace

void SurfaceMesh::append(const SurfaceMesh& other)
{
	const std::int64_t base = std::int64_t(points_W.size()), cbase = std::int64_t(connectivity.size());
	const bool wasEmpty = offsets.empty();
	points_W.insert(points_W.end(), other.points_W.begin(), other.points_W.end());
	velocity_W.insert(velocity_W.end(), other.velocity_W.begin(), other.velocity_W.end());
	for (std::int64_t q : other.connectivity)
		connectivity.push_back(base + q);
	for (std::int64_t o : other.offsets)
		offsets.push_back(cbase + o);
	closed = (wasEmpty ? true : closed) && other.closed;
}

SurfacePlacement surfacePlacement(const Solver& solver)
{
	const Grid& g = solver.grid();
	const Vec3 x = solver.framePosition_W();
	SurfacePlacement p;
	p.dim = g.dim;
	p.framePosition_W = Eigen::Vector3d(x.x(), x.y(), x.z());
	p.zMin_W = g.origin_F.z() + x.z();
	p.zMax_W = g.origin_F.z() + g.lz + x.z();
	return p;
}

SurfaceMesh bodySurface(const ShapeDef& shape, const RigidState& state, const SurfacePlacement& place)
{
	validate(shape, state, place);
	const Eigen::Vector3d c_W = place.framePosition_W + state.p_GB;
	SurfaceMesh m;
	if (place.dim == 3)
	{
		m = bodyFrameMesh3d(shape, place.segments);
		for (Eigen::Vector3d& x : m.points_W)
		{
			const Eigen::Vector3d r_W = state.R_WB * x;
			m.velocity_W.push_back(state.v_WB + state.w_WB.cross(r_W));
			x = c_W + r_W;
		}
		return m;
	}
	// 2D: the outline rotated in the plane, extruded over the span
	bool open = false;
	const std::vector<Eigen::Vector2d> ring = outline2d(shape, place.segments, open);
	const std::int64_t n = std::int64_t(ring.size());
	for (int layer = 0; layer < 2; ++layer)
		for (const Eigen::Vector2d& q : ring)
		{
			const Eigen::Vector3d r_W = state.R_WB * Eigen::Vector3d(q.x(), q.y(), 0.0);
			m.points_W.emplace_back(c_W.x() + r_W.x(), c_W.y() + r_W.y(), layer ? place.zMax_W : place.zMin_W);
			m.velocity_W.push_back(state.v_WB + state.w_WB.cross(Eigen::Vector3d(r_W.x(), r_W.y(), 0.0)));
		}
	if (open)
	{
		addPolygon(m, {1, 0, 2, 3}, 0);  // normal +y of the body
		return m;
	}
	for (std::int64_t i = 0; i < n; ++i)
	{
		const std::int64_t j = (i + 1) % n;
		addPolygon(m, {i, j, n + j, n + i}, 0);
	}
	for (std::int64_t i = n - 1; i >= 0; --i)  // bottom cap, normal -z
		m.connectivity.push_back(i);
	m.offsets.push_back(std::int64_t(m.connectivity.size()));
	for (std::int64_t i = 0; i < n; ++i)  // top cap, normal +z
		m.connectivity.push_back(n + i);
	m.offsets.push_back(std::int64_t(m.connectivity.size()));
	m.closed = true;
	return m;
}

}  // namespace wb::fluid
