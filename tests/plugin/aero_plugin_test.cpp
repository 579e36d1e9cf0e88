// Tests for plugin/src/aero_plugin.cpp: the substep contract (aero_plugin.h), the guards and the
// model batching. Mechanics only: the force models here are small test models
// (tests/support/world_test_context.h); the QS models are exercised in trajectory_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <LinearMath/btIDebugDraw.h>

#include "windborne/aero_plugin.h"
#include "windborne/errors.h"
#include "windborne/force_model.h"
#include "windborne/wind_field.h"
#include "world_test_context.h"

namespace wb {
namespace {

using test::ConstantLoadModel;
using test::ConstantWind;
using test::LinearDragModel;
using test::WorldTestContext;
using test::WorldTestOptions;
using test::noGround;
using test::plateAt;

// Semi-implicit Euler with a constant acceleration a from rest-state (x0, v0) after n steps of dt:
// v_n = v0 + n a dt, x_n = x0 + n dt v0 + a dt^2 n (n + 1) / 2 (third_party_notes/bullet.md).
btVector3 eulerPosition(const btVector3& x0, const btVector3& v0, const btVector3& a, double dt, int n)
{
	return x0 + v0 * (n * dt) + a * (dt * dt * n * (n + 1) / 2.0);
}

// A constant aerodynamic force under 1 and 4 substeps per stepSimulation gives the closed-form
// semi-implicit Euler motion with gravity kept (a naive pre-tick applyCentralForce would give
// k F in substep k, and clearing forces would lose gravity; third_party_notes/bullet.md).
TEST(AeroPlugin, ConstantForceClosedFormWithGravityKept)
{
	for (int substeps : {1, 4})
	{
		const btVector3 F_W(5, 20, -3), M_W(0, 0, 0);
		ConstantLoadModel model(F_W, M_W);
		WorldTestContext ctx(&model, nullptr, noGround());
		const btVector3 x0(0, 10, 0), v0(1, 2, 0.5);
		PlateDef def = plateAt(x0);
		def.v_WP = v0;
		Plate& p = ctx.addPlate(def);
		const double dt = 1.0 / 240;
		const int calls = 120 / substeps;
		for (int i = 0; i < calls; ++i)
			EXPECT_EQ(ctx.stepFixed(substeps * dt, substeps, dt), substeps);
		const int n = calls * substeps;
		const btVector3 a = F_W / p.mass() + btVector3(0, -9.81, 0);
		const btVector3 x = p.body()->getCenterOfMassPosition();
		const btVector3 v = p.body()->getLinearVelocity();
		const btVector3 xe = eulerPosition(x0, v0, a, dt, n);
		const btVector3 ve = v0 + a * (n * dt);
		for (int k = 0; k < 3; ++k)
		{
			EXPECT_NEAR(x[k], xe[k], 1e-12) << "substeps " << substeps << " axis " << k;
			EXPECT_NEAR(v[k], ve[k], 1e-12) << "substeps " << substeps << " axis " << k;
		}
		EXPECT_EQ(model.calls, n);  // once per substep
		EXPECT_NEAR(ctx.time(), n * dt, 1e-13);
		EXPECT_EQ(p.body()->getTotalForce(), btVector3(0, 0, 0));  // accumulator never used for aero
	}
}

// A constant moment about a principal axis gives w_n = n dt M / I and the closed-form angle.
TEST(AeroPlugin, ConstantMomentAboutPrincipalAxis)
{
	const btVector3 M_W(0, 0, 0.2);
	ConstantLoadModel model(btVector3(0, 0, 0), M_W);
	WorldTestOptions o = noGround();
	o.gravity = btVector3(0, 0, 0);
	WorldTestContext ctx(&model, nullptr, o);
	Plate& p = ctx.addPlate(PlateDef{});
	const double dt = 1.0 / 240;
	const int n = 240;
	ctx.run(dt, n);
	const double Izz = p.inertia_P().z();
	const double wz = n * dt * M_W.z() / Izz;
	EXPECT_NEAR(p.body()->getAngularVelocity().z(), wz, 1e-12);
	// angle by the same semi-implicit sum: theta_n = (M/I) dt^2 n (n + 1) / 2
	const double theta = M_W.z() / Izz * dt * dt * n * (n + 1) / 2.0;
	btScalar yaw, pitch, roll;
	p.body()->getCenterOfMassTransform().getBasis().getEulerZYX(yaw, pitch, roll);
	EXPECT_NEAR(yaw, std::remainder(theta, 2 * SIMD_PI), 1e-10);
}

// The zero-load model in still air: pure ballistic motion, and torque-free spin about a
// principal axis stays constant.
TEST(AeroPlugin, NoLoadIsBallistic)
{
	WorldTestContext ctx(nullptr, nullptr, noGround());
	PlateDef def = plateAt(btVector3(0, 100, 0));
	def.v_WP = btVector3(15, 10, 0);
	def.w_WP = btVector3(0, 3, 0);  // about the normal, a principal axis
	Plate& p = ctx.addPlate(def);
	const double dt = 1.0 / 240;
	const int n = 480;
	ctx.run(dt, n);
	const btVector3 a(0, -9.81, 0);
	const btVector3 xe = eulerPosition(def.x_WP, def.v_WP, a, dt, n);
	EXPECT_LT((p.body()->getCenterOfMassPosition() - xe).length(), 1e-11);
	EXPECT_LT((p.body()->getLinearVelocity() - (def.v_WP + a * (n * dt))).length(), 1e-12);
	EXPECT_LT((p.body()->getAngularVelocity() - def.w_WP).length(), 1e-12);
	// and within the first-order error of the exact parabola: |x_n - x(t)| = g dt t / 2
	const double t = n * dt;
	const btVector3 xExact = def.x_WP + def.v_WP * t + 0.5 * a * t * t;
	EXPECT_NEAR((p.body()->getCenterOfMassPosition() - xExact).length(), 9.81 * dt * t / 2, 1e-9);
}

// Substep invariance: stepSimulation(1/60, 4, 1/240) equals 4 x stepSimulation(1/240, 0) to
// round-off with a state-dependent load (drag on the relative wind, rotational drag) and 3D
// tumbling (the RK4 torque-free update runs in every substep).
TEST(AeroPlugin, SubstepInvariance)
{
	ConstantWind wind(btVector3(20, 0, 3));
	LinearDragModel model(2.0, 0.05);
	PlateDef def = plateAt(btVector3(0, 50, 0));
	def.q_WP = btQuaternion(btVector3(1, 2, 3).normalized(), 0.7);
	def.w_WP = btVector3(1.5, -4, 2.5);
	WorldTestContext a(&model, &wind, noGround());
	WorldTestContext b(&model, &wind, noGround());
	Plate& pa = a.addPlate(def);
	Plate& pb = b.addPlate(def);
	for (int i = 0; i < 120; ++i)
	{
		ASSERT_EQ(a.stepFixed(1.0 / 60, 4, 1.0 / 240), 4);
		for (int k = 0; k < 4; ++k) b.step(1.0 / 240);
	}
	const btRigidBody* ba = pa.body();
	const btRigidBody* bb = pb.body();
	EXPECT_LT((ba->getCenterOfMassPosition() - bb->getCenterOfMassPosition()).length(), 1e-12);
	EXPECT_LT((ba->getLinearVelocity() - bb->getLinearVelocity()).length(), 1e-12);
	EXPECT_LT((ba->getAngularVelocity() - bb->getAngularVelocity()).length(), 1e-12);
	EXPECT_LT(ba->getOrientation().angleShortestPath(bb->getOrientation()), 1e-12);
	EXPECT_NEAR(a.time(), 2.0, 1e-12);
	EXPECT_NEAR(b.time(), 2.0, 1e-12);
	// the drag really acted (the test can fail): the plate has picked up most of the wind speed
	EXPECT_GT(ba->getLinearVelocity().x(), 10.0);
}

// A force model computed once per stepSimulation call instead of per substep would not converge
// with substeps (third_party_notes/bullet.md). Linear drag plus gravity from rest has the closed form
// v(t) = v_inf (1 - exp(-c t / m)); the per-substep impulse converges at first order.
TEST(AeroPlugin, LinearDragConvergesWithSubsteps)
{
	const double c = 2.0, tEnd = 2.0;
	std::vector<double> err;
	for (int substeps : {1, 4, 16})
	{
		ConstantWind wind(btVector3(0, 0, 0));
		LinearDragModel model(c);
		WorldTestContext ctx(&model, &wind, noGround());
		Plate& p = ctx.addPlate(plateAt(btVector3(0, 100, 0)));
		const double dt = 1.0 / 60 / substeps;
		for (int i = 0; i < 120; ++i) ctx.stepFixed(1.0 / 60, substeps, dt);
		const double m = p.mass();
		const double vinf = -9.81 * m / c;
		const double ve = vinf * (1 - std::exp(-c * tEnd / m));
		err.push_back(std::fabs(p.body()->getLinearVelocity().y() - ve));
	}
	EXPECT_NEAR(err[0] / err[1], 4.0, 0.2);
	EXPECT_NEAR(err[1] / err[2], 4.0, 0.2);
}

// A model that records how it is called.
class RecordingModel : public ForceModel {
public:
	explicit RecordingModel(bool planar = false) : m_planar(planar) {}
	std::string name() const override { return "test-recording"; }
	bool planar() const override { return m_planar; }
	void computeLoads(const AeroContext& ctx, const AeroBody* bodies, AeroLoad* loads, std::size_t n) override
	{
		batchSizes.push_back(int(n));
		times.push_back(ctx.t);
		for (std::size_t i = 0; i < n; ++i)
		{
			ids.push_back(bodies[i].id);
			states.push_back(bodies[i].state);
			loads[i] = AeroLoad{btVector3(double(bodies[i].id + 1), 0, 0), btVector3(0, 0, 0)};
		}
	}
	bool m_planar;
	std::vector<int> batchSizes, ids;
	std::vector<double> times;
	std::vector<BodyState> states;
};

// Bodies are grouped by model: one computeLoads call per model per substep with the whole batch,
// at the substep's start time, with the state at the start of the substep.
TEST(AeroPlugin, OneBatchedCallPerModelPerSubstep)
{
	RecordingModel m1, m2;
	WorldTestContext ctx(&m1, nullptr, noGround());
	ctx.addPlate(plateAt(btVector3(0, 10, 0)));        // id 0, m1
	ctx.addPlate(plateAt(btVector3(5, 10, 0)), &m2);   // id 1, m2
	Plate& p2 = ctx.addPlate(plateAt(btVector3(10, 10, 0)));  // id 2, m1
	const double dt = 1.0 / 240;
	ctx.stepFixed(1.0 / 60, 4, dt);
	ASSERT_EQ(m1.batchSizes, std::vector<int>({2, 2, 2, 2}));
	ASSERT_EQ(m2.batchSizes, std::vector<int>({1, 1, 1, 1}));
	EXPECT_EQ(m1.ids, std::vector<int>({0, 2, 0, 2, 0, 2, 0, 2}));
	for (int k = 0; k < 4; ++k) EXPECT_NEAR(m1.times[std::size_t(k)], k * dt, 1e-15);
	// the state handed over in substep 2 is the body state after substep 1
	const BodyState& s = m1.states[3];  // id 2, second substep
	EXPECT_NEAR(s.v_WP.y(), -9.81 * dt, 1e-14);
	EXPECT_NEAR(s.v_WP.x(), 3.0 / p2.mass() * dt, 1e-14);  // load of id 2 is (3, 0, 0) N
	EXPECT_NEAR(ctx.plugin().lastLoad(2).F_W.x(), 3.0, 0);
	EXPECT_NEAR(ctx.plugin().lastLoad(1).F_W.x(), 2.0, 0);
}

// A planar model gets the planar factors when the body is added; out-of-plane loads are filtered.
TEST(AeroPlugin, PlanarModelConstrainsToXYPlane)
{
	ConstantLoadModel push(btVector3(1, 2, 3), btVector3(0.4, 0.5, 0.6));
	class PlanarPush : public ForceModel {
	public:
		explicit PlanarPush(ConstantLoadModel* m) : m_m(m) {}
		std::string name() const override { return "test-planar"; }
		bool planar() const override { return true; }
		void computeLoads(const AeroContext& c, const AeroBody* b, AeroLoad* l, std::size_t n) override
		{
			m_m->computeLoads(c, b, l, n);
		}
		ConstantLoadModel* m_m;
	} model(&push);
	WorldTestContext ctx(&model, nullptr, noGround());
	Plate& p = ctx.addPlate(plateAt(btVector3(0, 10, 0)));
	EXPECT_EQ(p.body()->getLinearFactor(), btVector3(1, 1, 0));
	EXPECT_EQ(p.body()->getAngularFactor(), btVector3(0, 0, 1));
	ctx.run(1.0 / 240, 100);
	EXPECT_EQ(p.body()->getCenterOfMassPosition().z(), 0);
	EXPECT_EQ(p.body()->getAngularVelocity().x(), 0);
	EXPECT_EQ(p.body()->getAngularVelocity().y(), 0);
	EXPECT_GT(p.body()->getAngularVelocity().z(), 0);
	// a body not in planar motion is refused
	PlateDef tilted = plateAt(btVector3(0, 10, 0));
	tilted.w_WP = btVector3(1, 0, 0);
	EXPECT_THROW(ctx.addPlate(tilted), InputError);
}

// applyAerodynamics from the user's own pre-tick callback gives the same flight as install().
struct UserCallbackData {
	AeroPlugin* plugin = nullptr;
	int calls = 0;
};
void userPreTick(btDynamicsWorld* world, btScalar dt)
{
	auto* d = static_cast<UserCallbackData*>(world->getWorldUserInfo());
	++d->calls;
	d->plugin->applyAerodynamics(dt);
}

TEST(AeroPlugin, ApplyAerodynamicsFromUserCallback)
{
	ConstantWind wind(btVector3(20, 0, 0));
	LinearDragModel model(1.5, 0.02);
	PlateDef def = plateAt(btVector3(0, 20, 0));
	def.w_WP = btVector3(0.5, 3, -1);
	WorldTestContext a(&model, &wind, noGround());
	WorldTestOptions o = noGround();
	o.install = false;
	WorldTestContext b(&model, &wind, o);
	Plate& pa = a.addPlate(def);
	Plate& pb = b.addPlate(def);
	UserCallbackData data;
	data.plugin = &b.plugin();
	b.world().setInternalTickCallback(&userPreTick, &data, true);
	b.world().addAction(&b.plugin());
	a.run(1.0 / 240, 240);
	b.run(1.0 / 240, 240);
	b.world().removeAction(&b.plugin());
	EXPECT_EQ(data.calls, 240);
	EXPECT_LT((pa.body()->getCenterOfMassPosition() - pb.body()->getCenterOfMassPosition()).length(), 1e-13);
	EXPECT_LT((pa.body()->getAngularVelocity() - pb.body()->getAngularVelocity()).length(), 1e-13);
}

// Rotation guard: |w| dt >= pi/4 throws SimulationError naming body, time, |w|, dt and the limit.
TEST(AeroPlugin, RotationGuardThrows)
{
	WorldTestOptions o = noGround();
	o.gravity = btVector3(0, 0, 0);
	WorldTestContext ctx(nullptr, nullptr, o);
	ctx.addPlate(plateAt(btVector3(0, 10, 0)));
	PlateDef fast = plateAt(btVector3(5, 10, 0));
	fast.w_WP = btVector3(0, 200, 0);  // 200 rad/s * 1/240 s = 0.833 rad > pi/4
	ctx.addPlate(fast);
	try
	{
		ctx.step(1.0 / 240);
		FAIL() << "expected SimulationError";
	}
	catch (const SimulationError& e)
	{
		const std::string m = e.what();
		EXPECT_NE(m.find("body 1"), std::string::npos) << m;
		EXPECT_NE(m.find("t = 0 s"), std::string::npos) << m;
		EXPECT_NE(m.find("|w_WP| = 200 rad/s"), std::string::npos) << m;
		EXPECT_NE(m.find("dt = 0.004166666667 s"), std::string::npos) << m;
		EXPECT_NE(m.find("pi/4"), std::string::npos) << m;
	}
	// just below the limit is allowed: 180 rad/s * 1/240 s = 0.75 rad
	WorldTestContext ok(nullptr, nullptr, o);
	PlateDef slower = fast;
	slower.w_WP = btVector3(0, 180, 0);
	ok.addPlate(slower);
	EXPECT_NO_THROW(ok.run(1.0 / 240, 10));
}

// The guard also catches an aerodynamic moment that spins the body past the limit in one substep.
TEST(AeroPlugin, RotationGuardAfterImpulse)
{
	ConstantLoadModel model(btVector3(0, 0, 0), btVector3(0, 0, 1e5));
	WorldTestContext ctx(&model, nullptr, noGround());
	ctx.addPlate(plateAt(btVector3(0, 10, 0)));
	EXPECT_THROW(ctx.step(1.0 / 240), SimulationError);
}

// A NaN in a load or a state throws SimulationError naming the value.
TEST(AeroPlugin, NanGuardThrows)
{
	const double nan = std::numeric_limits<double>::quiet_NaN();
	{
		ConstantLoadModel model(btVector3(1, nan, 0));
		WorldTestContext ctx(&model, nullptr, noGround());
		ctx.addPlate(plateAt(btVector3(0, 10, 0)));
		ctx.run(1.0 / 240, 0);
		try
		{
			ctx.step(1.0 / 240);
			FAIL() << "expected SimulationError";
		}
		catch (const SimulationError& e)
		{
			const std::string m = e.what();
			EXPECT_NE(m.find("body 0"), std::string::npos) << m;
			EXPECT_NE(m.find("F_W = (1, nan, 0)"), std::string::npos) << m;
			EXPECT_NE(m.find("test-constant"), std::string::npos) << m;
		}
	}
	{
		ConstantLoadModel model(btVector3(0, 0, 0), btVector3(0, 0, std::numeric_limits<double>::infinity()));
		WorldTestContext ctx(&model, nullptr, noGround());
		ctx.addPlate(plateAt(btVector3(0, 10, 0)));
		try
		{
			ctx.step(1.0 / 240);
			FAIL() << "expected SimulationError";
		}
		catch (const SimulationError& e)
		{
			EXPECT_NE(std::string(e.what()).find("M_W = (0, 0, inf)"), std::string::npos) << e.what();
		}
	}
	{
		WorldTestContext ctx(nullptr, nullptr, noGround());
		Plate& p = ctx.addPlate(plateAt(btVector3(0, 10, 0)));
		ctx.run(1.0 / 240, 24);
		p.body()->setLinearVelocity(btVector3(nan, 0, 0));
		try
		{
			ctx.step(1.0 / 240);
			FAIL() << "expected SimulationError";
		}
		catch (const SimulationError& e)
		{
			const std::string m = e.what();
			EXPECT_NE(m.find("v_WP = (nan, 0, 0)"), std::string::npos) << m;
			EXPECT_NE(m.find("t = 0.1 s"), std::string::npos) << m;
		}
	}
}

TEST(AeroPlugin, DefinitionAndIndexValidation)
{
	test::ConstantWind wind;
	AeroPluginDef def;
	EXPECT_THROW(AeroPlugin{def}, InputError);  // no wind
	def.wind = &wind;
	def.air_density = -1;
	try
	{
		AeroPlugin p(def);
		FAIL();
	}
	catch (const InputError& e)
	{
		EXPECT_NE(std::string(e.what()).find("air_density = -1"), std::string::npos) << e.what();
	}
	def.air_density = 1.225;
	AeroPlugin plugin(def);
	EXPECT_THROW(plugin.lastLoad(0), InputError);
	Plate p(PlateDef{});
	EXPECT_THROW(plugin.addPlate(p), InputError);  // no model anywhere
	test::ZeroLoadModel zero;
	EXPECT_EQ(plugin.addPlate(p, &zero), 0);
	EXPECT_THROW(plugin.addPlate(p, &zero), InputError);  // twice
	// removeBody restores the flags the body had
	EXPECT_EQ(p.body()->getFlags() & 14, 0);
	plugin.removeBody(p.body());
	EXPECT_EQ(p.body()->getFlags() & 14, BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
	EXPECT_EQ(plugin.bodyCount(), 0);
}


// debugDraw draws the last aerodynamic force from the centroid, the weight m g as one chord length.
class LineRecorder : public btIDebugDraw {
public:
	void drawLine(const btVector3& from, const btVector3& to, const btVector3&) override
	{
		lines.push_back({from, to});
	}
	void drawContactPoint(const btVector3&, const btVector3&, btScalar, int, const btVector3&) override {}
	void reportErrorWarning(const char*) override {}
	void draw3dText(const btVector3&, const char*) override {}
	void setDebugMode(int m) override { mode = m; }
	int getDebugMode() const override { return mode; }
	std::vector<std::pair<btVector3, btVector3>> lines;
	int mode = DBG_DrawWireframe;
};

TEST(AeroPlugin, DebugDrawShowsForceArrow)
{
	ConstantLoadModel model(btVector3(0, 3 * 9.81, 0));  // the weight of the 3 kg plate, upward
	WorldTestContext ctx(&model, nullptr, noGround());
	Plate& p = ctx.addPlate(plateAt(btVector3(1, 10, 2)));
	ctx.step(1.0 / 240);
	LineRecorder rec;
	ctx.plugin().debugDraw(&rec);
	ASSERT_GE(rec.lines.size(), 1u);
	const btVector3 x = p.body()->getCenterOfMassPosition();
	EXPECT_LT((rec.lines[0].first - x).length(), 1e-12);
	EXPECT_LT((rec.lines[0].second - (x + btVector3(0, 1.0, 0))).length(), 1e-12);  // one chord, 1 m
}


// The registry's "none" model in a 20 m/s wind: pure ballistic motion.
TEST(AeroPlugin, NoneModelIsBallistic)
{
	const std::unique_ptr<ForceModel> none = makeForceModel("none");
	UniformWind wind(btVector3(20, 0, 0));
	WorldTestContext ctx(none.get(), &wind, noGround());
	PlateDef def = plateAt(btVector3(0, 100, 0));
	def.v_WP = btVector3(-3, 12, 1);
	def.q_WP = btQuaternion(btVector3(0, 0, 1), 0.6);
	Plate& p = ctx.addPlate(def);
	const double dt = 1.0 / 240;
	ctx.run(dt, 240);
	const btVector3 xe = eulerPosition(def.x_WP, def.v_WP, btVector3(0, -9.81, 0), dt, 240);
	EXPECT_LT((p.body()->getCenterOfMassPosition() - xe).length(), 1e-11);
	EXPECT_EQ(p.body()->getAngularVelocity(), btVector3(0, 0, 0));
	EXPECT_EQ(ctx.plugin().lastLoad(0).F_W, btVector3(0, 0, 0));
}


// The shared user-info pointer (third_party_notes/bullet.md): a post-tick callback registered later with
// user info 0 wipes it, and the plugin must keep working; a second plugin in the same world is refused.
void noopPostTick(btDynamicsWorld*, btScalar) {}

TEST(AeroPlugin, SurvivesUserInfoWipeAndRefusesSecondPlugin)
{
	ConstantLoadModel model(btVector3(6, 0, 0));
	WorldTestContext ctx(&model, nullptr, noGround());
	Plate& p = ctx.addPlate(plateAt(btVector3(0, 10, 0)));
	ctx.world().setInternalTickCallback(&noopPostTick, nullptr, false);  // wipes the user info
	EXPECT_EQ(ctx.world().getWorldUserInfo(), nullptr);
	ctx.run(1.0 / 240, 240);
	EXPECT_EQ(model.calls, 240);
	EXPECT_NEAR(p.body()->getLinearVelocity().x(), 6.0 / 3.0 * 1.0, 1e-12);
	test::ConstantWind wind;
	AeroPluginDef def;
	def.wind = &wind;
	def.model = &model;
	AeroPlugin second(def);
	EXPECT_THROW(second.install(&ctx.world()), InputError);
	ctx.world().setInternalTickCallback(nullptr, nullptr, false);
}


// A model whose force switches on at t_on: (0, 2 m g, 0) N, lifting the plate off the ground.
class LateLiftModel : public ForceModel {
public:
	LateLiftModel(double F_y, double t_on) : m_F(F_y), m_tOn(t_on) {}
	std::string name() const override { return "test-late-lift"; }
	void computeLoads(const AeroContext& ctx, const AeroBody*, AeroLoad* loads, std::size_t n) override
	{
		for (std::size_t i = 0; i < n; ++i) loads[i].F_W = btVector3(0, ctx.t >= m_tOn ? m_F : 0.0, 0);
	}
	double m_F, m_tOn;
};

// Sleeping (third_party_notes/bullet.md): a plate resting on the ground for 3 s would fall asleep
// after 2 s and then ignore impulses. Registered bodies have deactivation disabled, so a gust at
// t = 3 s lifts the plate with a = F/m - g = g. With the activation state forced back to
// Bullet's default the same plate sleeps and stays on the ground (the guard matters).
TEST(AeroPlugin, RestingPlateDoesNotSleepThroughAGust)
{
	for (bool defaultActivation : {false, true})
	{
		LateLiftModel model(2 * 3.0 * 9.81, 3.0);
		WorldTestContext ctx(&model);
		PlateDef def = plateAt(btVector3(0, 0.0127, 0));  // resting on the ground
		Plate& p = ctx.addPlate(def);
		if (defaultActivation) p.body()->forceActivationState(ACTIVE_TAG);
		const double dt = 1.0 / 240;
		ctx.run(dt, 240 * 3 + 120);  // 3.5 s
		const double vy = p.body()->getLinearVelocity().y();
		if (defaultActivation)
		{
			EXPECT_EQ(p.body()->getActivationState(), ISLAND_SLEEPING);
			EXPECT_EQ(vy, 0.0);
		}
		else
		{
			EXPECT_EQ(p.body()->getActivationState(), DISABLE_DEACTIVATION);
			EXPECT_NEAR(vy, 9.81 * 0.5, 2 * 9.81 * dt);  // lifted for 0.5 s at a = g
		}
	}
}

// A removed body gets no more aerodynamic load.
TEST(AeroPlugin, RemovedBodyGetsNoLoad)
{
	ConstantLoadModel model(btVector3(30, 0, 0));
	WorldTestContext ctx(&model, nullptr, noGround());
	Plate& a = ctx.addPlate(plateAt(btVector3(0, 10, 0)));
	Plate& b = ctx.addPlate(plateAt(btVector3(5, 10, 0)));
	ctx.run(1.0 / 240, 24);
	ctx.plugin().removeBody(a.body());
	EXPECT_EQ(ctx.plugin().bodyCount(), 1);
	EXPECT_EQ(ctx.plugin().body(0), b.body());  // indices shift down
	const double vx = a.body()->getLinearVelocity().x();
	ctx.run(1.0 / 240, 24);
	EXPECT_EQ(a.body()->getLinearVelocity().x(), vx);
	EXPECT_NEAR(b.body()->getLinearVelocity().x(), 30.0 / 3.0 * 0.2, 1e-12);
}

}  // namespace
}  // namespace wb
