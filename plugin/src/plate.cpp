// windborne: plates as Bullet rigid bodies (see plate.h).
#include "windborne/plate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "windborne/errors.h"

namespace wb {
namespace {

void requireFiniteVector(const char* name, const btVector3& v, const char* unit)
{
	for (int i = 0; i < 3; ++i)
	{
		if (!std::isfinite(v[i]))
		{
			std::ostringstream s;
			s.precision(10);
			s << name << " = (" << v.x() << ", " << v.y() << ", " << v.z() << ") " << unit
			  << " is out of range: every component must be finite";
			throw InputError(s.str());
		}
	}
}

// the quaternion must be unit to this tolerance: Bullet would renormalise silently otherwise
constexpr double kUnitQuaternionTolerance = 1e-6;

}  // namespace

PlateDef defaultPlateDef()
{
	return PlateDef{};
}

void validate(const PlateDef& def)
{
	requirePositive("geometry.length", def.geometry.length, "m");
	requirePositive("geometry.width", def.geometry.width, "m");
	requirePositive("geometry.thickness", def.geometry.thickness, "m");
	requireFinite("density", def.density, "kg/m^3");
	if (def.density < 0)
		requireClosed("density", def.density, 0, std::numeric_limits<double>::infinity(), "kg/m^3");
	if (def.density > 0)
		requirePositive("density * volume (mass)", plateMass(def), "kg");
	else
		requirePositive("mass", def.mass, "kg");

	// orientation: finite and unit
	const btQuaternion& q = def.q_WP;
	const double qn = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w());
	if (!std::isfinite(qn) || std::fabs(qn - 1.0) > kUnitQuaternionTolerance)
	{
		std::ostringstream s;
		s.precision(10);
		s << "q_WP = (" << q.x() << ", " << q.y() << ", " << q.z() << ", " << q.w() << ") has norm " << qn
		  << " and is out of range: must be a unit quaternion (|q| - 1 within " << kUnitQuaternionTolerance << ")";
		throw InputError(s.str());
	}
	requireFiniteVector("x_WP", def.x_WP, "m");
	requireFiniteVector("v_WP", def.v_WP, "m/s");
	requireFiniteVector("w_WP", def.w_WP, "rad/s");
	requireClosed("friction", def.friction, 0, 1);
	requireClosed("restitution", def.restitution, 0, 1);

	// a planar plate moves in the XY plane and turns about Z only: its initial state must agree
	if (def.planar)
	{
		requireClosed("v_WP.z (planar plate)", def.v_WP.z(), 0, 0, "m/s");
		requireClosed("w_WP.x (planar plate)", def.w_WP.x(), 0, 0, "rad/s");
		requireClosed("w_WP.y (planar plate)", def.w_WP.y(), 0, 0, "rad/s");
		const btVector3 span_W = btMatrix3x3(def.q_WP.normalized()).getColumn(2);
		const double tilt = span_W.cross(btVector3(0, 0, 1)).length();
		if (!(tilt <= 1e-9) || span_W.z() < 0)
		{
			std::ostringstream s;
			s.precision(10);
			s << "q_WP (planar plate) turns the span axis to (" << span_W.x() << ", " << span_W.y() << ", "
			  << span_W.z() << ") and is out of range: a planar plate must be rotated about +Z only "
			  << "(span axis within 1e-9 of +Z)";
			throw InputError(s.str());
		}
	}
}

double plateMass(const PlateDef& def)
{
	const PlateGeometry& g = def.geometry;
	return def.density > 0 ? def.density * g.length * g.width * g.thickness : def.mass;
}

btVector3 plateInertia(const PlateGeometry& g, double mass)
{
	// solid cuboid about its centroid, qs-models.md section 1
	const double L = g.length, W = g.width, t = g.thickness;
	return btVector3(mass * (t * t + W * W) / 12.0, mass * (L * L + W * W) / 12.0, mass * (L * L + t * t) / 12.0);
}

Plate::Plate(const PlateDef& def) : m_def(def)
{
	validate(def);
	const PlateGeometry& g = def.geometry;
	m_mass = plateMass(def);
	m_inertia_P = plateInertia(g, m_mass);

	// body x chord, body y thickness, body z span
	m_shape = std::make_unique<btBoxShape>(btVector3(g.length / 2, g.thickness / 2, g.width / 2));
	btTransform X_WP(def.q_WP.normalized(), def.x_WP);
	m_motionState = std::make_unique<btDefaultMotionState>(X_WP);

	// the exact inertia is passed explicitly (bullet-notes 2.4), never left to the shape
	btRigidBody::btRigidBodyConstructionInfo info(m_mass, m_motionState.get(), m_shape.get(), m_inertia_P);
	info.m_linearDamping = 0;
	info.m_angularDamping = 0;
	info.m_additionalDamping = false;
	info.m_friction = def.friction;
	info.m_restitution = def.restitution;
	m_body = std::make_unique<btRigidBody>(info);
	m_body->setDamping(0, 0);

	// a sleeping plate ignores impulses (bullet-notes 2.6)
	m_body->forceActivationState(DISABLE_DEACTIVATION);

	if (def.ccd)
	{
		// Bullet sweeps a sphere of this radius along the centroid's translation when the
		// centroid moves more than the threshold in one substep (bullet-notes 2.7). The threshold
		// is half the thickness: below that the discrete test cannot step over the plate's own
		// half-thickness, above it a thin plate may tunnel. The radius is kept below the smallest
		// half extent (90 % of t/2) so that the sphere lies inside the plate and a swept hit is a
		// real hit, never an early stop in front of the obstacle.
		const double halfMin = 0.5 * std::min({g.length, g.width, g.thickness});
		m_body->setCcdMotionThreshold(0.5 * g.thickness);
		m_body->setCcdSweptSphereRadius(0.9 * halfMin);
	}
	if (def.planar)
	{
		m_body->setLinearFactor(btVector3(1, 1, 0));
		m_body->setAngularFactor(btVector3(0, 0, 1));
	}
	m_body->setLinearVelocity(def.v_WP);
	m_body->setAngularVelocity(def.w_WP);
}

Plate::~Plate() = default;

}  // namespace wb
