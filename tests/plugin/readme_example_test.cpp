// The embedding example of README.md, compiled and run as written, with assertions on what it
// must produce: a plate released 12 m up in a 30 m/s power-law wind flies downwind and lands.
#include <gtest/gtest.h>

#include <memory>

#include <btBulletDynamicsCommon.h>

#include "windborne/aero_plugin.h"
#include "windborne/force_model.h"
#include "windborne/plate.h"
#include "windborne/wind_field.h"

namespace {

TEST(ReadmeExample, PlateReleasedInPowerLawWindFliesDownwindAndLands)
{
	btDefaultCollisionConfiguration config;
	btCollisionDispatcher dispatcher(&config);
	btDbvtBroadphase broadphase;
	btSequentialImpulseConstraintSolver solver;
	btDiscreteDynamicsWorld worldObject(&dispatcher, &broadphase, &solver, &config);
	btDiscreteDynamicsWorld* world = &worldObject;
	btStaticPlaneShape groundShape(btVector3(0, 1, 0), 0);
	btRigidBody ground(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &groundShape));
	world->addRigidBody(&ground);

	// --- README.md, "Using windborne in your own Bullet scene" ---
	world->setGravity(btVector3(0, -9.81, 0));

	wb::PowerLawWind wind({/*u_ref*/ 30.0, /*y_ref*/ 10.0, /*exponent*/ 0.14});
	auto model = wb::makeForceModel("qs3d");
	wb::AeroPluginDef def;
	def.wind = &wind;
	def.model = model.get();
	wb::AeroPlugin aero(def);
	aero.install(world);

	wb::PlateDef plateDef = wb::defaultPlateDef();
	plateDef.x_WP = btVector3(0, 12, 0);
	wb::Plate plate(plateDef);
	world->addRigidBody(plate.body());
	aero.addPlate(plate);

	for (int i = 0; i < 5000; ++i)
		world->stepSimulation(1e-3, 0);
	const wb::ImpactRecord& hit = aero.impact(0);
	// --- end of the example ---

	ASSERT_TRUE(hit.happened);
	EXPECT_EQ(hit.other, &ground);
	// it flew downwind, landed after more than the 1.56 s free fall from 12 m and within 5 s
	EXPECT_GT(hit.x_WP.x(), 1.0);
	EXPECT_GT(hit.t, 1.56);
	EXPECT_LT(hit.t, 5.0);
	// the centroid is within half a diagonal of the ground at first contact
	EXPECT_LT(hit.x_WP.y(), 0.75);
	// energy bookkeeping of the record: E = m v^2 / 2 + rotational part >= m v^2 / 2
	EXPECT_NEAR(hit.momentum, 3.0 * hit.speed, 1e-12);
	EXPECT_GE(hit.kinetic_energy, 0.5 * 3.0 * hit.speed * hit.speed - 1e-9);
	EXPECT_NEAR(aero.time(), 5.0, 1e-9);  // accumulated from 5000 substeps

	world->removeRigidBody(plate.body());
	world->removeRigidBody(&ground);
	aero.uninstall();
}

}  // namespace
