// windborne: debris bodies as Bullet rigid bodies (see debris.h).
#include "windborne/debris.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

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

void validate(const DebrisDef& def)
{
	validate(def.shape);
	requireFinite("density", def.density, "kg/m^3");
	if (def.density < 0)
		requireClosed("density", def.density, 0, std::numeric_limits<double>::infinity(), "kg/m^3");
	if (def.density > 0)
		requirePositive("density * volume (mass)", debrisMass(def), "kg");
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

	// a planar body moves in the XY plane and turns about Z only: its initial state must agree
	if (def.planar)
	{
		requireClosed("v_WP.z (planar body)", def.v_WP.z(), 0, 0, "m/s");
		requireClosed("w_WP.x (planar body)", def.w_WP.x(), 0, 0, "rad/s");
		requireClosed("w_WP.y (planar body)", def.w_WP.y(), 0, 0, "rad/s");
		const btVector3 span_W = btMatrix3x3(def.q_WP.normalized()).getColumn(2);
		const double tilt = span_W.cross(btVector3(0, 0, 1)).length();
		if (!(tilt <= 1e-9) || span_W.z() < 0)
		{
			std::ostringstream s;
			s.precision(10);
			s << "q_WP (planar body) turns the body z axis to (" << span_W.x() << ", " << span_W.y() << ", "
			  << span_W.z() << ") and is out of range: a planar body must be rotated about +Z only "
			  << "(body z axis within 1e-9 of +Z)";
			throw InputError(s.str());
		}
	}
}

double debrisMass(const DebrisDef& def)
{
	return def.density > 0 ? def.density * def.shape.volume() : def.mass;
}

Debris::Debris(const DebrisDef& def) : m_def(def)
{
	validate(def);
	const BodyShape& sh = def.shape;
	m_mass = debrisMass(def);
	m_inertia_P = sh.inertia(m_mass);

	const btVector3 half = 0.5 * sh.extent_P;
	if (sh.kind == ShapeKind::Sphere)
		m_shape = std::make_unique<btSphereShape>(sh.radius());
	else
		m_shape = std::make_unique<btBoxShape>(half);
	btTransform X_WP(def.q_WP.normalized(), def.x_WP);
	m_motionState = std::make_unique<btDefaultMotionState>(X_WP);

	// the exact inertia is passed explicitly (third_party_notes/bullet.md), never left to the shape
	btRigidBody::btRigidBodyConstructionInfo info(m_mass, m_motionState.get(), m_shape.get(), m_inertia_P);
	info.m_linearDamping = 0;
	info.m_angularDamping = 0;
	info.m_additionalDamping = false;
	info.m_friction = def.friction;
	info.m_restitution = def.restitution;
	m_body = std::make_unique<btRigidBody>(info);
	m_body->setDamping(0, 0);

	// a sleeping body ignores impulses (third_party_notes/bullet.md)
	m_body->forceActivationState(DISABLE_DEACTIVATION);

	if (def.ccd)
	{
		// Bullet sweeps a sphere of this radius along the centroid's translation when the
		// centroid moves more than the threshold in one substep (third_party_notes/bullet.md). The threshold
		// is half the smallest extent (for a plate, half its thickness): below that the discrete
		// test cannot step over the body's own half-size, above it a thin body may tunnel. The
		// radius is kept below the smallest half extent (90 %) so that the sphere lies inside the
		// body and a swept hit is a real hit, never an early stop in front of the obstacle.
		const double halfMin = std::min({half.x(), half.y(), half.z()});
		m_body->setCcdMotionThreshold(halfMin);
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

Debris::~Debris() = default;

}  // namespace wb
