// The force-model registry and the batched QuasiSteadyModel::computeLoads.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "qs_test_util.h"
#include "windborne/errors.h"
#include "windborne/force_model.h"
#include "windborne/qs2_model.h"
#include "windborne/aero_plugin.h"
#include "windborne/debris.h"

#include <btBulletDynamicsCommon.h>

namespace wb {
namespace {

TEST(ForceModelRegistry, NamesInStableOrder)
{
	// the built-ins first, in this order (a test below registers one more)
	const std::vector<std::string> names = forceModelNames();
	ASSERT_GE(names.size(), 4u);
	EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 4), (std::vector<std::string>{"none", "qs1", "qs2", "qs3d"}));
	for (const char* n : {"none", "qs1", "qs2", "qs3d"})
	{
		const auto m = makeForceModel(n);
		ASSERT_TRUE(m);
		EXPECT_EQ(m->name(), n);
	}
	EXPECT_TRUE(makeForceModel("qs1")->planar());
	EXPECT_TRUE(makeForceModel("qs2")->planar());
	EXPECT_FALSE(makeForceModel("qs3d")->planar());
	EXPECT_FALSE(makeForceModel("none")->planar());
}

TEST(ForceModelRegistry, UnknownNameError)
{
	try {
		makeForceModel("foo");
		FAIL() << "expected InputError";
	} catch (const InputError& e) {
		EXPECT_EQ(std::string(e.what()).rfind("model = \"foo\" is not known: must be one of none, qs1, qs2, qs3d", 0), 0u) << e.what();
	}
}

TEST(ForceModelRegistry, PassesOptions)
{
	ForceModelOptions o;
	o.cn90 = 0;
	EXPECT_THROW(makeForceModel("qs1", o), InputError);
	o.cn90 = 1.17;
	o.coefficient_file = "/nonexistent/dir/coeffs.csv";
	try {
		makeForceModel("qs2", o);
		FAIL() << "expected InputError";
	} catch (const InputError& e) {
		EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/coeffs.csv"), std::string::npos) << e.what();
	}
}

// the spin-axis option reaches QS3D: a plate spinning about its normal in an oblique wind is
// loaded only with the literal section-5 projection
TEST(ForceModelRegistry, PassesQs3dSpinAxis)
{
	AeroBody b;
	b.state = test::planarState(0.5);
	b.state.w_WP = 6.0 * b.state.R_WP.getColumn(1);
	UniformWind wind(btVector3(20, 0, 0));
	AeroContext ctx;
	ctx.wind = &wind;
	ForceModelOptions o;
	AeroLoad spanwise, literal;
	makeForceModel("qs3d", o)->computeLoads(ctx, &b, &spanwise, 1);
	o.qs3d_spin_axis = Qs3dSpinAxis::WindNormal;
	makeForceModel("qs3d", o)->computeLoads(ctx, &b, &literal, 1);
	EXPECT_GT((literal.M_W - spanwise.M_W).length(), 1.0);
}

// the batched call gives the same loads as load() per body, with the wind sampled at each centroid,
// below and above the OpenMP threshold
TEST(QuasiSteadyModel, BatchedLoadsMatchSingleBodyLoads)
{
	Qs2Model m;
	CallbackWind wind([](const btVector3& x, double t) { return btVector3(10 + x.y() + t, 0.1 * x.x(), 0); });
	for (std::size_t n : {std::size_t(3), std::size_t(200), std::size_t(5000)})
	{
		std::vector<AeroBody> bodies(n);
		for (std::size_t i = 0; i < n; ++i)
		{
			bodies[i].state = test::planarState(0.01 * i, 0.5, -0.2 * (i % 7), 0.3 * (i % 5));
			bodies[i].state.x_WP.setValue(0.1 * i, 1.0 + 0.05 * i, 0);
			bodies[i].geometry.length = 0.5 + 0.001 * i;
			bodies[i].id = int(i);
		}
		AeroContext ctx;
		ctx.t = 0.25;
		ctx.air_density = 1.2;
		ctx.wind = &wind;
		std::vector<AeroLoad> loads(n);
		m.computeLoads(ctx, bodies.data(), loads.data(), n);
		for (std::size_t i = 0; i < n; ++i)
		{
			const btVector3 u = wind.velocityAt(ctx.t, bodies[i].state.x_WP);
			const AeroLoad ref = m.load(bodies[i].geometry, bodies[i].state, u, ctx.air_density);
			EXPECT_EQ(loads[i].F_W, ref.F_W) << i;
			EXPECT_EQ(loads[i].M_W, ref.M_W) << i;
		}
	}
}

// no wind field: still air (the plate's own motion is the relative wind)
TEST(QuasiSteadyModel, NullWindIsStillAir)
{
	Qs2Model m;
	AeroBody b;
	b.state = test::planarState(0.2, -5, 0, 0);
	AeroContext ctx;
	AeroLoad L;
	m.computeLoads(ctx, &b, &L, 1);
	const AeroLoad ref = m.load(b.geometry, b.state, btVector3(0, 0, 0), ctx.air_density);
	EXPECT_EQ(L.F_W, ref.F_W);
	EXPECT_GT(L.F_W.x(), 0.0);  // moving along -X in still air: drag along +X
}

TEST(NoAeroModel, ZeroLoads)
{
	NoAeroModel m;
	AeroBody b[2];
	AeroLoad L[2];
	L[0].F_W.setValue(1, 2, 3);
	L[1].M_W.setValue(4, 5, 6);
	AeroContext ctx;
	m.computeLoads(ctx, b, L, 2);
	for (const AeroLoad& l : L)
	{
		EXPECT_EQ(l.F_W, btVector3(0, 0, 0));
		EXPECT_EQ(l.M_W, btVector3(0, 0, 0));
	}
}

}  // namespace
}  // namespace wb

namespace wb {
namespace {

// a stateful model recording its lifecycle calls
class RecordingModel : public ForceModel {
public:
	std::string name() const override { return "test-recording"; }
	bool memoryless() const override { return false; }
	void addBody(const AeroBodyDef& def) override
	{
		if (def.shape.kind == ShapeKind::Box) throw InputError("model test-recording refuses boxes: " + def.name);
		added.push_back(def);
	}
	void removeBody(int id) override { removed.push_back(id); }
	void computeLoads(const AeroContext& ctx, const AeroBody*, AeroLoad* loads, std::size_t n) override
	{
		gravity = ctx.gravity_W;
		for (std::size_t i = 0; i < n; ++i) loads[i] = AeroLoad();
	}
	std::vector<AeroBodyDef> added;
	std::vector<int> removed;
	btVector3 gravity{0, 0, 0};
};

// The registry is open: a library adds a model by name with its factory, the name then resolves,
// and a second registration of the same name is refused. Model-specific options reach the factory;
// the built-in models refuse options they do not know, naming them.
TEST(ForceModelRegistry, RegistersAModelByNameAndPassesItsOptions)
{
	std::string seen;
	registerForceModel({"test-open", "a test model", [&seen](const ForceModelOptions& o) {
		                    auto it = o.values.find("knob");
		                    seen = it == o.values.end() ? "" : it->second;
		                    return std::make_unique<RecordingModel>();
	                    }});
	EXPECT_TRUE(isForceModelRegistered("test-open"));
	EXPECT_EQ(forceModelNames().back(), "test-open");
	EXPECT_EQ(forceModelEntry("test-open").summary, "a test model");
	ForceModelOptions o;
	o.values["knob"] = "7";
	EXPECT_EQ(makeForceModel("test-open", o)->name(), "test-recording");
	EXPECT_EQ(seen, "7");
	EXPECT_THROW(registerForceModel({"test-open", "again", [](const ForceModelOptions&) { return std::make_unique<RecordingModel>(); }}),
	             InputError);
	try {
		makeForceModel("qs2", o);
		FAIL() << "expected InputError";
	} catch (const InputError& e) {
		EXPECT_NE(std::string(e.what()).find("knob"), std::string::npos) << e.what();
		EXPECT_NE(std::string(e.what()).find("qs2"), std::string::npos) << e.what();
	}
}

// The plugin tells a stateful model each body's shape, mass, inertia, state and allowed motion on
// registration, and its removal; gravity reaches computeLoads from the world.
TEST(ForceModelLifecycle, AddBodyCarriesMassPropertiesAndRemoveBodyIsReported)
{
	btDefaultCollisionConfiguration config;
	btCollisionDispatcher dispatcher(&config);
	btDbvtBroadphase broadphase;
	btSequentialImpulseConstraintSolver solver;
	btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
	world.setGravity(btVector3(0, -3.5, 0));
	UniformWind wind;
	RecordingModel model;
	AeroPluginDef pd;
	pd.wind = &wind;
	pd.model = &model;
	AeroPlugin plugin(pd);
	plugin.install(&world);
	DebrisDef dd;
	dd.shape = BodyShape::sphere(0.25);
	dd.mass = 2.0;
	dd.x_WP = btVector3(1, 5, 0);
	dd.v_WP = btVector3(3, 0, 0);
	Debris ball(dd);
	world.addRigidBody(ball.body());
	plugin.addDebris(ball);
	ASSERT_EQ(model.added.size(), 1u);
	const AeroBodyDef& a = model.added[0];
	EXPECT_EQ(a.shape.kind, ShapeKind::Sphere);
	EXPECT_DOUBLE_EQ(a.mass, 2.0);
	EXPECT_NEAR(a.inertia_P.x(), 0.4 * 2.0 * 0.25 * 0.25, 1e-15);
	EXPECT_EQ(a.state.x_WP, btVector3(1, 5, 0));
	EXPECT_EQ(a.state.v_WP, btVector3(3, 0, 0));
	EXPECT_EQ(a.linear_factor, btVector3(1, 1, 1));
	world.stepSimulation(1e-3, 0);
	EXPECT_EQ(model.gravity, btVector3(0, -3.5, 0));
	plugin.removeBody(ball.body());
	EXPECT_EQ(model.removed, std::vector<int>{a.id});
	world.removeRigidBody(ball.body());
	plugin.uninstall();
}

// A model that refuses a shape leaves the body as it was and the plugin without it; the
// quasi-steady models refuse boxes and spheres, saying they handle plates only.
TEST(ForceModelLifecycle, RefusedShapesLeaveTheBodyUnchangedAndQsModelsArePlateOnly)
{
	UniformWind wind;
	RecordingModel model;
	AeroPluginDef pd;
	pd.wind = &wind;
	pd.model = &model;
	AeroPlugin plugin(pd);
	DebrisDef dd;
	dd.shape = BodyShape::box(btVector3(0.5, 0.2, 0.1));
	Debris brick(dd);
	const int flags = brick.body()->getFlags();
	EXPECT_THROW(plugin.addDebris(brick), InputError);
	EXPECT_EQ(plugin.bodyCount(), 0);
	EXPECT_EQ(brick.body()->getFlags(), flags);
	for (const char* qs : {"qs1", "qs2", "qs3d"})
	{
		const std::unique_ptr<ForceModel> m = makeForceModel(qs);
		DebrisDef sd;
		sd.shape = BodyShape::sphere(0.1);
		Debris ball(sd);
		try {
			plugin.addDebris(ball, m.get());
			FAIL() << "expected InputError";
		} catch (const InputError& e) {
			const std::string w = e.what();
			EXPECT_NE(w.find("plates only"), std::string::npos) << w;
			EXPECT_NE(w.find("sphere"), std::string::npos) << w;
			EXPECT_NE(w.find(qs), std::string::npos) << w;
		}
	}
	EXPECT_EQ(plugin.bodyCount(), 0);
}

}  // namespace
}  // namespace wb
