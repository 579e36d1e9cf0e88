// Tests for the per-substep bookkeeping of plugin/src/aero_plugin.cpp: persistent per-model
// batches rebuilt on addBody / removeBody, the one-test-per-body guards (exact checks only on
// failure, first culprit in registration order), the inertia cache with change detection, the
// skipped (identity) RK4 step, and the batched QS loads above the OpenMP threshold of
// plugin/src/force_model.cpp.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "qs_test_util.h"
#include "windborne/aero_plugin.h"
#include "windborne/errors.h"
#include "windborne/force_model.h"
#include "windborne/qs2_model.h"
#include "windborne/wind_field.h"
#include "world_test_context.h"

namespace wb {
namespace {

using test::WorldTestContext;
using test::WorldTestOptions;
using test::noGround;
using test::plateAt;

bool sameBits(const btVector3& a, const btVector3& b)
{
	for (int i = 0; i < 3; ++i)
		if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return false;
	return true;
}

bool sameBits(const btMatrix3x3& a, const btMatrix3x3& b)
{
	return sameBits(a[0], b[0]) && sameBits(a[1], b[1]) && sameBits(a[2], b[2]);
}

// F_W = (id + 1, 0, 0) N, M_W = 0; records batch sizes, ids and the states it is handed.
class IdLoadModel : public ForceModel {
public:
	std::string name() const override { return "test-id-load"; }
	void computeLoads(const AeroContext&, const AeroBody* bodies, AeroLoad* loads, std::size_t n) override
	{
		batchSizes.push_back(int(n));
		for (std::size_t i = 0; i < n; ++i)
		{
			ids.push_back(bodies[i].id);
			states.push_back(bodies[i].state);
			loads[i] = AeroLoad{btVector3(double(bodies[i].id + 1), 0, 0), btVector3(0, 0, 0)};
		}
	}
	void clear()
	{
		batchSizes.clear();
		ids.clear();
		states.clear();
	}
	std::vector<int> batchSizes, ids;
	std::vector<BodyState> states;
};

// The batches follow addBody / removeBody: after each change, every model gets exactly its bodies
// in registration order, with the state the body has at the start of the substep, and lastLoad
// reports each body's own load.
TEST(AeroPluginBookkeeping, BatchesFollowAddAndRemove)
{
	IdLoadModel m1, m2;
	WorldTestContext ctx(&m1, nullptr, noGround());
	ctx.addPlate(plateAt(btVector3(0, 50, 0)));        // id 0, m1
	ctx.addPlate(plateAt(btVector3(5, 50, 0)), &m2);   // id 1, m2
	Plate& c = ctx.addPlate(plateAt(btVector3(10, 50, 0)));  // id 2, m1
	const double dt = 1.0 / 240;
	ctx.run(dt, 2);
	EXPECT_EQ(m1.batchSizes, std::vector<int>({2, 2}));
	EXPECT_EQ(m1.ids, std::vector<int>({0, 2, 0, 2}));
	EXPECT_EQ(m2.ids, std::vector<int>({1, 1}));
	const AeroLoad& held = ctx.plugin().lastLoad(2);  // a reference kept across add / remove
	EXPECT_EQ(held.F_W, btVector3(3, 0, 0));

	// remove the first body, add two more (one per model): ids 3 (m2) and 4 (m1)
	ctx.plugin().removeBody(ctx.plate(0).body());
	ctx.addPlate(plateAt(btVector3(15, 50, 0)), &m2);
	Plate& e = ctx.addPlate(plateAt(btVector3(20, 50, 0)));
	EXPECT_EQ(ctx.plugin().lastLoad(3).F_W, btVector3(0, 0, 0));  // no substep yet
	m1.clear();
	m2.clear();
	const btVector3 v_c = c.body()->getLinearVelocity(), v_e = e.body()->getLinearVelocity();
	ctx.step(dt);
	EXPECT_EQ(m1.ids, std::vector<int>({2, 4}));
	EXPECT_EQ(m2.ids, std::vector<int>({1, 3}));
	ASSERT_EQ(m1.states.size(), 2u);
	EXPECT_TRUE(sameBits(m1.states[0].v_WP, v_c));
	EXPECT_TRUE(sameBits(m1.states[1].v_WP, v_e));
	// indices shifted down by one: 0 -> id 1, 1 -> id 2, 2 -> id 3, 3 -> id 4
	for (int i = 0; i < 4; ++i) EXPECT_EQ(ctx.plugin().lastLoad(i).F_W, btVector3(i + 2, 0, 0)) << i;
	EXPECT_EQ(&held, &ctx.plugin().lastLoad(1));  // still the same body's (id 2) reference
	EXPECT_EQ(held.F_W, btVector3(3, 0, 0));
	// each body got its own impulse F dt / m on top of gravity (x only)
	EXPECT_NEAR(e.body()->getLinearVelocity().x() - v_e.x(), 5.0 / e.mass() * dt, 1e-15);
}

// Several bad bodies in different models: the message names the first in registration order,
// not the first met while filling the per-model batches.
TEST(AeroPluginBookkeeping, FirstCulpritInRegistrationOrder)
{
	IdLoadModel m1, m2;
	WorldTestContext ctx(&m1, nullptr, noGround());
	ctx.addPlate(plateAt(btVector3(0, 50, 0)));              // index 0, m1
	Plate& b = ctx.addPlate(plateAt(btVector3(5, 50, 0)), &m2);  // index 1, m2
	Plate& c = ctx.addPlate(plateAt(btVector3(10, 50, 0)));      // index 2, m1 (batched first)
	ctx.run(1.0 / 240, 3);
	const double nan = std::numeric_limits<double>::quiet_NaN();
	b.body()->setAngularVelocity(btVector3(0, nan, 0));
	c.body()->setLinearVelocity(btVector3(nan, 0, 0));
	try
	{
		ctx.step(1.0 / 240);
		FAIL() << "expected SimulationError";
	}
	catch (const SimulationError& err)
	{
		const std::string m = err.what();
		EXPECT_NE(m.find("body 1"), std::string::npos) << m;
		EXPECT_NE(m.find("w_WP = (0, nan, 0)"), std::string::npos) << m;
		EXPECT_NE(m.find("t = 0.0125 s"), std::string::npos) << m;
	}
}

// The one-sum finiteness test overflows for huge finite states: that is not an error (the exact
// checks find nothing), while an infinite component still is, named precisely.
TEST(AeroPluginBookkeeping, HugeFiniteStateIsNotAnError)
{
	test::ZeroLoadModel model;
	test::ConstantWind still;
	AeroPluginDef def;
	def.wind = &still;
	def.model = &model;
	Plate p(plateAt(btVector3(0, 0, 0)));
	AeroPlugin plugin(def);                // driven by hand: no world needed for applyAerodynamics
	plugin.addPlate(p);
	btTransform X = p.body()->getCenterOfMassTransform();
	X.setOrigin(btVector3(1e308, 1e308, 0));  // x + y overflows to inf
	p.body()->setCenterOfMassTransform(X);
	p.body()->setLinearVelocity(btVector3(1.5e308, 1e308, 0));
	EXPECT_NO_THROW(plugin.applyAerodynamics(1e-3));
	EXPECT_EQ(p.body()->getLinearVelocity(), btVector3(1.5e308, 1e308, 0));  // no load, no change
	X.setOrigin(btVector3(std::numeric_limits<double>::infinity(), 0, 0));
	p.body()->setCenterOfMassTransform(X);
	try
	{
		plugin.applyAerodynamics(1e-3);
		FAIL() << "expected SimulationError";
	}
	catch (const SimulationError& err)
	{
		EXPECT_NE(std::string(err.what()).find("x_WP = (inf, 0, 0) m is not finite"), std::string::npos) << err.what();
	}
}

// Changed mass properties are picked up at the next substep: a tumbling plate whose inertia is
// changed mid-flight evolves bit for bit like a plate created with the new inertia in the same
// state, and differently from one that keeps the old inertia.
TEST(AeroPluginBookkeeping, MassPropertyChangeIsPickedUp)
{
	PlateDef def = plateAt(btVector3(0, 50, 0));
	def.q_WP = btQuaternion(btVector3(1, 2, 3).normalized(), 0.7);
	def.w_WP = btVector3(0.3, 4.0, 0.5);  // off every principal axis: w changes in the body frame
	const double dt = 1.0 / 240;
	const double m2 = 4.0;
	const btVector3 I2(0.6, 0.35, 0.9);  // [kg m^2], any positive diagonal
	WorldTestContext changed(nullptr, nullptr, noGround()), kept(nullptr, nullptr, noGround()),
	    fresh(nullptr, nullptr, noGround());
	Plate& a = changed.addPlate(def);
	Plate& k = kept.addPlate(def);
	changed.run(dt, 60);
	kept.run(dt, 60);
	a.body()->setMassProps(m2, I2);
	a.body()->updateInertiaTensor();
	// the fresh body: new inertia, exactly the changed body's state
	Plate& f = fresh.addPlate(def);
	f.body()->setCenterOfMassTransform(a.body()->getCenterOfMassTransform());
	f.body()->setLinearVelocity(a.body()->getLinearVelocity());
	f.body()->setAngularVelocity(a.body()->getAngularVelocity());
	f.body()->setMassProps(m2, I2);
	f.body()->updateInertiaTensor();
	changed.run(dt, 120);
	fresh.run(dt, 120);
	kept.run(dt, 120);
	EXPECT_TRUE(sameBits(a.body()->getAngularVelocity(), f.body()->getAngularVelocity()));
	EXPECT_TRUE(sameBits(a.body()->getCenterOfMassTransform().getBasis(), f.body()->getCenterOfMassTransform().getBasis()));
	EXPECT_GT((a.body()->getAngularVelocity() - k.body()->getAngularVelocity()).length(), 0.1);
}

// Torque-free spin about the span axis of a planar plate (a principal axis) is steady: the
// angular velocity stays exactly what it was, bit for bit, over many substeps (the plugin skips
// the RK4 update there because it is the identity; it must not drift either way).
TEST(AeroPluginBookkeeping, PlanarSpinAboutSpanIsExactlySteady)
{
	class PlanarZero : public ForceModel {
	public:
		std::string name() const override { return "test-planar-zero"; }
		bool planar() const override { return true; }
		void computeLoads(const AeroContext&, const AeroBody*, AeroLoad* loads, std::size_t n) override
		{
			for (std::size_t i = 0; i < n; ++i) loads[i] = AeroLoad{};
		}
	} model;
	WorldTestContext ctx(&model, nullptr, noGround());
	PlateDef def = plateAt(btVector3(0, 50, 0));
	def.q_WP = btQuaternion(btVector3(0, 0, 1), 0.4);
	def.w_WP = btVector3(0, 0, -7.25);
	Plate& p = ctx.addPlate(def);
	ctx.run(1.0 / 240, 480);
	const btVector3 w = p.body()->getAngularVelocity();
	EXPECT_TRUE(sameBits(w, btVector3(0, 0, -7.25))) << w.x() << " " << w.y() << " " << w.z();
	// the orientation advanced by w t about +Z only (Bullet's quaternion update, round-off only)
	const btMatrix3x3& R = p.body()->getCenterOfMassTransform().getBasis();
	EXPECT_EQ(R[2][2], 1.0);
	double yaw, pitch, roll;
	R.getEulerZYX(yaw, pitch, roll);
	EXPECT_NEAR(std::remainder(yaw - (0.4 - 7.25 * 2.0), 2 * SIMD_PI), 0.0, 1e-9);
}

// Above the OpenMP threshold (4096 bodies) the batched QS2 loads equal the one-body loads exactly.
TEST(AeroPluginBookkeeping, LargeQsBatchMatchesSingleBodyLoads)
{
	Qs2Model m;
	CallbackWind wind([](const btVector3& x, double t) { return btVector3(10 + 0.01 * x.y() + t, 0.001 * x.x(), 0); });
	const std::size_t n = 5000;
	std::vector<AeroBody> bodies(n);
	for (std::size_t i = 0; i < n; ++i)
	{
		bodies[i].state = test::planarState(0.0123 * i, 0.5, -0.2 * (i % 7), 0.3 * (i % 5) - 0.6);
		bodies[i].state.x_WP.setValue(0.1 * i, 1.0 + 0.05 * (i % 100), 0);
		bodies[i].geometry.length = 0.5 + 0.0001 * i;
		bodies[i].id = int(i);
	}
	AeroContext ctx;
	ctx.t = 0.5;
	ctx.wind = &wind;
	std::vector<AeroLoad> loads(n);
	m.computeLoads(ctx, bodies.data(), loads.data(), n);
	int mismatches = 0;
	for (std::size_t i = 0; i < n; ++i)
	{
		const AeroLoad ref = m.load(bodies[i].geometry, bodies[i].state, wind.velocityAt(ctx.t, bodies[i].state.x_WP), 1.225);
		mismatches += !(loads[i].F_W == ref.F_W && loads[i].M_W == ref.M_W);
	}
	EXPECT_EQ(mismatches, 0);
	EXPECT_GT(loads[1].F_W.length(), 0.0);  // not trivially zero
}

// The plugin does not own its bodies: destroyed after a body (the README's declaration order)
// it leaves the memory alone (the sanitizer build checks that), and a body that outlives it keeps
// the state the plugin gave it; removeBody() is what restores a body.
TEST(AeroPluginBookkeeping, DestructorLeavesBodiesAloneAndRemoveBodyRestores)
{
	test::ZeroLoadModel model;
	test::ConstantWind still;
	AeroPluginDef def;
	def.wind = &still;
	def.model = &model;
	Plate kept(plateAt(btVector3(0, 5, 0))), removed(plateAt(btVector3(2, 5, 0)));
	// a plate comes with Bullet's implicit gyroscopic flag; the plugin (TorqueFreeRk4) clears it
	const int flags = removed.body()->getFlags();
	ASSERT_NE(flags & BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY, 0);
	int pluginFlags = 0;
	{
		AeroPlugin plugin(def);
		plugin.addPlate(kept);
		plugin.addPlate(removed);
		pluginFlags = kept.body()->getFlags();
		EXPECT_NE(pluginFlags, flags);
		{
			Plate gone(plateAt(btVector3(4, 5, 0)));
			plugin.addPlate(gone);
		}  // destroyed while registered: the plugin must not touch it again
		plugin.removeBody(removed.body());
		EXPECT_EQ(removed.body()->getFlags(), flags);
	}
	EXPECT_EQ(kept.body()->getFlags(), pluginFlags);
}

}  // namespace
}  // namespace wb
