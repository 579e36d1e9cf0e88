// The force-model registry and the batched QuasiSteadyModel::computeLoads.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "qs_test_util.h"
#include "windborne/errors.h"
#include "windborne/force_model.h"
#include "windborne/qs2_model.h"

namespace wb {
namespace {

TEST(ForceModelRegistry, NamesInStableOrder)
{
	EXPECT_EQ(forceModelNames(), (std::vector<std::string>{"none", "qs1", "qs2", "qs3d"}));
	for (const std::string& n : forceModelNames())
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
		EXPECT_EQ(std::string(e.what()), "model = \"foo\" is not known: must be one of none, qs1, qs2, qs3d");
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
