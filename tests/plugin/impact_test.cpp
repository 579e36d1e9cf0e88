// Impact records of the aerodynamics plugin: the state at the start of the substep in which a
// plate first touches something (aero_plugin.h, ImpactRecord).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "windborne/aero_plugin.h"
#include "world_test_context.h"

namespace wb {
namespace {

constexpr double g = 9.81;

struct Drop {
	double h;      // initial centroid height [m]
	bool ccd;
	double spin;   // about the plate normal (world Y) [rad/s]
};

void dropFlat(const Drop& d)
{
	SCOPED_TRACE(testing::Message() << "h = " << d.h << " ccd = " << d.ccd << " spin = " << d.spin);
	test::WorldTestContext ctx;  // vacuum, ground at y = 0
	PlateDef def;                // reference plate 1 x 1 x 0.0254 m, 3 kg, lying flat
	def.x_WP = btVector3(0, d.h, 0);
	def.ccd = d.ccd;
	def.w_WP = btVector3(0, d.spin, 0);
	Plate& p = ctx.addPlate(def);
	const double dt = 1.0 / 240;
	const double t = def.geometry.thickness;
	for (int k = 0; k < 600 && !ctx.plugin().impact(0).happened; ++k) ctx.step(dt);
	const ImpactRecord r = ctx.plugin().impact(0);
	ASSERT_TRUE(r.happened);
	EXPECT_EQ(r.other, ctx.ground());

	// free fall of the lower face through h - t/2: speed sqrt(2 g (h - t/2)) at time sqrt(2 (h - t/2) / g);
	// the record is taken at the start of the contact substep, so it may be early by up to one dt
	// (speed low by up to g dt), plus the O(dt) bias of semi-implicit Euler
	const double vImpact = std::sqrt(2 * g * (d.h - t / 2));
	const double tImpact = std::sqrt(2 * (d.h - t / 2) / g);
	EXPECT_NEAR(r.speed, vImpact, 1.5 * g * dt);
	EXPECT_LE(r.speed, vImpact + 1e-9);
	EXPECT_NEAR(r.t, tImpact, dt);
	// the recorded state is internally consistent and is the pre-impulse free-fall state
	EXPECT_NEAR(r.v_WP.y(), -r.speed, 1e-12);
	EXPECT_NEAR(r.speed, g * r.t, 1e-9);  // v_n = g n dt exactly at the start of substep n
	const double m = p.mass();
	const double Iyy = p.inertia_P().y();
	EXPECT_NEAR(r.kinetic_energy, 0.5 * m * r.speed * r.speed + 0.5 * Iyy * d.spin * d.spin, 1e-9);
	EXPECT_NEAR(r.momentum, m * r.speed, 1e-12);
	EXPECT_NEAR(r.w_WP.y(), d.spin, 1e-12);
	// the lower face was within one substep's travel of the ground
	EXPECT_GT(r.x_WP.y() - t / 2, -r.speed * dt);
	EXPECT_LT(r.x_WP.y() - t / 2, r.speed * dt + 1e-3);
	std::printf("[measured] drop h = %.2f m ccd %d: speed %.4f m/s (closed form %.4f), t %.4f s (closed form %.4f)\n",
	            d.h, int(d.ccd), r.speed, vImpact, r.t, tImpact);

	// a second contact does not overwrite the first: rest on the ground, then lift and drop again
	ctx.run(dt, 120);
	p.body()->setCenterOfMassTransform(btTransform(btQuaternion::getIdentity(), btVector3(3, 1.0, 0)));
	p.body()->setLinearVelocity(btVector3(0, 0, 0));
	p.body()->setAngularVelocity(btVector3(0, 0, 0));
	ctx.run(dt, 240);
	const ImpactRecord& r2 = ctx.plugin().impact(0);
	EXPECT_EQ(r2.t, r.t);
	EXPECT_EQ(r2.speed, r.speed);
	EXPECT_EQ(r2.x_WP, r.x_WP);
	EXPECT_LT(p.body()->getCenterOfMassPosition().y(), 0.1);  // it did land again
}

TEST(Impact, FlatDropRecordsFreeFallImpact)
{
	dropFlat({2.0, true, 0.0});
	dropFlat({2.0, false, 0.0});
	dropFlat({0.5, true, 3.0});
	dropFlat({7.3, true, 0.0});
}

// No contact, no record.
TEST(Impact, NoRecordWithoutContact)
{
	test::WorldTestContext ctx;
	PlateDef def;
	def.x_WP = btVector3(0, 50, 0);
	ctx.addPlate(def);
	ctx.run(1.0 / 240, 240);
	EXPECT_FALSE(ctx.plugin().impact(0).happened);
	EXPECT_EQ(ctx.plugin().impact(0).other, nullptr);
}

// Two plates, one hits a box obstacle, the other the ground: each records its own other object.
TEST(Impact, RecordsTheObjectHit)
{
	test::WorldTestContext ctx;
	btRigidBody* box = ctx.addStaticBox(btVector3(1, 0.5, 1), btVector3(5, 0.5, 0));
	PlateDef a;
	a.x_WP = btVector3(5, 2, 0);
	PlateDef b;
	b.x_WP = btVector3(-5, 2, 0);
	ctx.addPlate(a);
	ctx.addPlate(b);
	ctx.run(1.0 / 240, 240);
	ASSERT_TRUE(ctx.plugin().impact(0).happened);
	ASSERT_TRUE(ctx.plugin().impact(1).happened);
	EXPECT_EQ(ctx.plugin().impact(0).other, box);
	EXPECT_EQ(ctx.plugin().impact(1).other, ctx.ground());
	// the box top is at y = 1: the first plate falls 1 m less
	EXPECT_NEAR(ctx.plugin().impact(0).speed, std::sqrt(2 * g * (1 - 0.0127)), 1.5 * g / 240);
	EXPECT_LT(ctx.plugin().impact(0).t, ctx.plugin().impact(1).t);
}

}  // namespace
}  // namespace wb
