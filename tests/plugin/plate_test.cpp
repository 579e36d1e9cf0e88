// Tests for plugin/src/plate.cpp: inertia, mass, Bullet flags, validation messages.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "windborne/errors.h"
#include "windborne/plate.h"
#include "world_test_context.h"

namespace wb {
namespace {

// The exact solid-cuboid inertia (docs/models/conventions.md), worked by hand for 1.0 x 0.5 x 0.01 m,
// 1 kg (chord L = 1.0 along body x, span W = 0.5 along body z, thickness along body y):
// Ixx = (0.01^2 + 0.5^2)/12, Iyy = (1^2 + 0.5^2)/12, Izz = (1^2 + 0.01^2)/12.
TEST(Plate, InertiaIsTheExactCuboidFormula)
{
	PlateGeometry g;
	g.length = 1.0;
	g.width = 0.5;
	g.thickness = 0.01;
	const btVector3 I = plateInertia(g, 1.0);
	EXPECT_NEAR(I.x(), 0.2501 / 12, 1e-15);
	EXPECT_NEAR(I.y(), 1.25 / 12, 1e-15);
	EXPECT_NEAR(I.z(), 1.0001 / 12, 1e-15);

	// and the body carries exactly this inertia (not an approximation from the shape)
	PlateDef def;
	def.geometry = g;
	def.mass = 1.0;
	Plate p(def);
	const btVector3 invI = p.body()->getInvInertiaDiagLocal();
	EXPECT_NEAR(1.0 / invI.x(), I.x(), 1e-15);
	EXPECT_NEAR(1.0 / invI.y(), I.y(), 1e-15);
	EXPECT_NEAR(1.0 / invI.z(), I.z(), 1e-15);
	// half extents of the box: (L/2, t/2, W/2)
	const btVector3 he = static_cast<const btBoxShape*>(p.body()->getCollisionShape())->getHalfExtentsWithMargin();
	EXPECT_NEAR(he.x(), 0.5, 1e-15);
	EXPECT_NEAR(he.y(), 0.005, 1e-15);
	EXPECT_NEAR(he.z(), 0.25, 1e-15);
}

// The seed's reference plate: D = m L^2 / Izz = 11.99 (docs/models/conventions.md).
TEST(Plate, ReferencePlateInertiaRatio)
{
	const PlateDef def = defaultPlateDef();
	const btVector3 I = plateInertia(def.geometry, plateMass(def));
	EXPECT_NEAR(3.0 * 1.0 / I.z(), 11.99, 0.005);
}

TEST(Plate, MassFromDensity)
{
	PlateDef def;
	def.geometry.length = 2.0;
	def.geometry.width = 0.5;
	def.geometry.thickness = 0.002;
	def.density = 7850;  // steel sheet
	def.mass = 123;      // ignored when density > 0
	EXPECT_NEAR(plateMass(def), 7850 * 2.0 * 0.5 * 0.002, 1e-12);
	Plate p(def);
	EXPECT_NEAR(p.mass(), 15.7, 1e-12);
	EXPECT_NEAR(1.0 / p.body()->getInvMass(), 15.7, 1e-12);
	def.density = 0;
	EXPECT_EQ(plateMass(def), 123);
}

TEST(Plate, BulletFlagsAndInitialState)
{
	PlateDef def;
	def.x_WP = btVector3(1, 2, 3);
	def.q_WP = btQuaternion(btVector3(0, 0, 1), 0.3);
	def.v_WP = btVector3(4, 5, 6);
	def.w_WP = btVector3(0.1, 0.2, 0.3);
	def.friction = 0.3;
	def.restitution = 0.2;
	Plate p(def);
	const btRigidBody* b = p.body();
	EXPECT_EQ(b->getActivationState(), DISABLE_DEACTIVATION);
	EXPECT_EQ(b->getLinearDamping(), 0);
	EXPECT_EQ(b->getAngularDamping(), 0);
	EXPECT_EQ(b->getFriction(), 0.3);
	EXPECT_EQ(b->getRestitution(), 0.2);
	EXPECT_EQ((b->getCenterOfMassPosition() - def.x_WP).length(), 0);
	EXPECT_LT(b->getOrientation().angleShortestPath(def.q_WP), 1e-12);
	EXPECT_EQ((b->getLinearVelocity() - def.v_WP).length(), 0);
	EXPECT_EQ((b->getAngularVelocity() - def.w_WP).length(), 0);
	// CCD on by default: threshold half the thickness, swept sphere inside the plate
	EXPECT_NEAR(b->getCcdMotionThreshold(), 0.5 * def.geometry.thickness, 1e-15);
	EXPECT_GT(b->getCcdSweptSphereRadius(), 0);
	EXPECT_LT(b->getCcdSweptSphereRadius(), 0.5 * def.geometry.thickness);
	// gyroscopic flags: Bullet's default until the plugin takes the body over
	EXPECT_EQ(b->getFlags() & 14, BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);

	def.ccd = false;
	Plate q(def);
	EXPECT_EQ(q.body()->getCcdMotionThreshold(), 0);
}

TEST(Plate, PlanarFactors)
{
	PlateDef def;
	def.planar = true;
	def.q_WP = btQuaternion(btVector3(0, 0, 1), -0.5);
	def.w_WP = btVector3(0, 0, 2);
	Plate p(def);
	EXPECT_EQ(p.body()->getLinearFactor(), btVector3(1, 1, 0));
	EXPECT_EQ(p.body()->getAngularFactor(), btVector3(0, 0, 1));
	// out-of-plane initial states are rejected, not clamped
	def.w_WP = btVector3(0.1, 0, 2);
	EXPECT_THROW(Plate{def}, InputError);
	def.w_WP = btVector3(0, 0, 2);
	def.q_WP = btQuaternion(btVector3(1, 0, 0), 0.2);
	EXPECT_THROW(Plate{def}, InputError);
}

TEST(Plate, GyroscopicBitsClearedOnceAddedToThePlugin)
{
	test::WorldTestContext ctx;
	Plate& p = ctx.addPlate(PlateDef{});
	EXPECT_EQ(p.body()->getFlags() & 14, 0);
	EXPECT_EQ(p.body()->getActivationState(), DISABLE_DEACTIVATION);
}

// Every validation error names the field, the value and the accepted range.
void expectMessage(const PlateDef& def, const std::string& field, const std::string& value, const std::string& range)
{
	try
	{
		validate(def);
		FAIL() << "expected InputError for " << field;
	}
	catch (const InputError& e)
	{
		const std::string m = e.what();
		EXPECT_NE(m.find(field), std::string::npos) << m;
		EXPECT_NE(m.find(value), std::string::npos) << m;
		EXPECT_NE(m.find(range), std::string::npos) << m;
	}
}

TEST(Plate, ValidationNamesFieldValueAndRange)
{
	const double nan = std::numeric_limits<double>::quiet_NaN();
	PlateDef d;
	EXPECT_NO_THROW(validate(d));

	d = PlateDef{};
	d.geometry.length = -1;
	expectMessage(d, "geometry.length", "-1", "> 0");
	d = PlateDef{};
	d.geometry.width = 0;
	expectMessage(d, "geometry.width", "0", "> 0");
	d = PlateDef{};
	d.geometry.thickness = nan;
	expectMessage(d, "geometry.thickness", "nan", "> 0");
	d = PlateDef{};
	d.mass = -3;
	expectMessage(d, "mass", "-3", "> 0");
	d = PlateDef{};
	d.density = -5;
	expectMessage(d, "density", "-5", "[0, inf]");
	d = PlateDef{};
	d.q_WP = btQuaternion(0, 0, 0, 2);  // not unit
	expectMessage(d, "q_WP", "2", "unit quaternion");
	d = PlateDef{};
	d.v_WP = btVector3(0, nan, 0);
	expectMessage(d, "v_WP", "nan", "finite");
	d = PlateDef{};
	d.friction = 1.5;
	expectMessage(d, "friction", "1.5", "[0, 1]");
	d = PlateDef{};
	d.restitution = -0.1;
	expectMessage(d, "restitution", "-0.1", "[0, 1]");
	// the constructor validates too
	d = PlateDef{};
	d.geometry.length = 0;
	EXPECT_THROW(Plate{d}, InputError);
}


// CCD (third_party_notes/bullet.md): a plate falling flat at 60 m/s onto a 5 cm slab moves 1 m per 1/60 s
// step and tunnels through with discrete detection; with the plate's CCD settings it is stopped.
TEST(Plate, CcdStopsTunnellingThroughAThinSlab)
{
	for (bool ccd : {false, true})
	{
		test::WorldTestOptions o;
		o.ground = false;
		test::WorldTestContext ctx(nullptr, nullptr, o);
		ctx.addStaticBox(btVector3(5, 0.025, 5), btVector3(0, 0, 0));  // slab y in [-0.025, 0.025]
		PlateDef def;
		def.x_WP = btVector3(0, 2.5, 0);
		def.v_WP = btVector3(0, -60, 0);
		def.ccd = ccd;
		Plate& p = ctx.addPlate(def);
		ctx.run(1.0 / 60, 30);
		const double y = p.body()->getCenterOfMassPosition().y();
		if (ccd)
		{
			EXPECT_GT(y, 0.0) << "stopped on top of the slab";
			EXPECT_LT(y, 0.2);
			EXPECT_TRUE(ctx.plugin().impact(0).happened);
		}
		else
			EXPECT_LT(y, -1.0) << "tunnelled without CCD";
	}
}

}  // namespace
}  // namespace wb
