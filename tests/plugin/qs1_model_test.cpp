// QS1 (Kordi & Kopp 2009a decomposition, seed Eqs 4-5; docs/models/qs1.md).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "qs_test_util.h"
#include "windborne/errors.h"
#include "windborne/qs1_model.h"

namespace wb {
namespace {

using namespace test;  // the helpers of qs_test_util.h

constexpr double kCbarDs = 0.6314162;  // (1/2pi) int C_Ds, C_N90 = 1.17 (midpoint sum, 2e4 points)

TEST(Qs1Model, RegistryFacts)
{
	Qs1Model m;
	EXPECT_EQ(m.name(), "qs1");
	EXPECT_TRUE(m.planar());
	EXPECT_NEAR(m.meanStaticDrag(), kCbarDs, 1e-6);
}

// worked case of docs/models/static-coefficients.md at rest: the static values, with C_D offset by
// Cbar_D(0) - Cbar_Ds (s = 0 at rest, so lift and moment are static)
TEST(Qs1Model, WorkedCaseAtRest)
{
	Qs1Model m;
	PlateGeometry g;
	const double q = 0.5 * kRho * 400, qA = q * g.area();
	const double off = 0.63 - kCbarDs;
	const PlateCoefficients c = m.coefficients(-deg(30), 0.0);
	expectRel(c.cd, 0.3749 + off, 1e-3, "C_D");
	expectRel(c.cl, -0.6494, 1e-3, "C_L");
	expectRel(c.cm, 0.0874, 1e-3, "C_M");
	const AeroLoad L = m.load(g, test::planarState(deg(30)), btVector3(20, 0, 0), kRho);
	expectRel(L.F_W.x(), 91.85 + qA * off, 1e-3, "F_x");
	expectRel(L.F_W.y(), -159.09, 1e-3, "F_y");
	expectRel(L.M_W.z(), 21.42, 1e-3, "M_z");
	EXPECT_EQ(L.F_W.z(), 0.0);
	EXPECT_EQ(L.M_W.x(), 0.0);
	EXPECT_EQ(L.M_W.y(), 0.0);
}

TEST(Qs1Model, ClosedFormWithRotation)
{
	Qs1Model m;
	for (double aDeg : {-120.0, -30.0, 0.0, 45.0, 90.0, 170.0})
		for (double os : {-1.5, -0.2, 0.0, 0.75, 2.0})
		{
			const double a = deg(aDeg), w = std::fabs(os), s = (os > 0) - (os < 0);
			const PlateCoefficients st = staticCoefficients(a);
			const PlateCoefficients c = m.coefficients(a, os);
			EXPECT_NEAR(c.cd, st.cd - m.meanStaticDrag() + cbarD(w), 1e-14);
			EXPECT_NEAR(c.cl, st.cl - s * cbarL(w), 1e-14);
			EXPECT_NEAR(c.cm, st.cm + s * cbarM(w), 1e-14);
		}
}

TEST(Qs1Model, ZeroRelativeWindGivesExactlyZeroLoad)
{
	Qs1Model m;
	PlateGeometry g;
	const BodyState s = test::planarState(-1.1, -4.0, 6.0, -3.0);
	for (const btVector3& rel : {btVector3(0, 0, 0), btVector3(0, 9e-13, 0), btVector3(0, 0, 30)})
	{
		const AeroLoad L = m.load(g, s, s.v_WP + rel, kRho);  // a pure crosswind is out of the plane
		EXPECT_EQ(L.F_W, btVector3(0, 0, 0));
		EXPECT_EQ(L.M_W, btVector3(0, 0, 0));
	}
}

TEST(Qs1Model, MirrorSymmetry)
{
	Qs1Model m;
	PlateGeometry g;
	for (double aDeg = -170; aDeg <= 170; aDeg += 10)
		for (double omega : {0.0, 3.0, 12.0, 50.0})
		{
			const PlateCoefficients c = m.coefficients(deg(aDeg), omega / 20), d = m.coefficients(-deg(aDeg), -omega / 20);
			test::expectMirrorCoefficients(c, d, 1e-14);
			const AeroLoad La = m.load(g, test::planarState(deg(aDeg), -1.0, 3.0, omega), btVector3(15, 0, 0), kRho);
			const AeroLoad Lb = m.load(g, test::planarState(-deg(aDeg), -1.0, -3.0, -omega), btVector3(15, 0, 0), kRho);
			test::expectMirrorLoads(La, Lb, 1e-10);
		}
}

// broadside at rest: C_D = C_N90 - Cbar_Ds + Cbar_D(0), no lift or moment
TEST(Qs1Model, BroadsideClosedForm)
{
	Qs1Model m;
	PlateGeometry g;
	const double qA = 0.5 * kRho * 400 * g.area();
	const AeroLoad L = m.load(g, test::stateForAlpha(deg(90)), btVector3(20, 0, 0), kRho);
	EXPECT_NEAR(L.F_W.x(), qA * (1.17 - m.meanStaticDrag() + 0.63), 1e-10);
	EXPECT_NEAR(L.F_W.y(), 0.0, 1e-10);
	EXPECT_NEAR(L.M_W.z(), 0.0, 1e-10);
}

// over a uniform rotation the coefficients average to the rotating-plate means (Eqs 4-5)
TEST(Qs1Model, CycleMeansAreRotatingMeans)
{
	Qs1Model m;
	for (double os : {0.3, 0.75, 1.8})
	{
		const int N = 20000;
		double sD = 0, sL = 0, sM = 0;
		for (int k = 0; k < N; ++k)
		{
			const PlateCoefficients c = m.coefficients(-kPi + 2 * kPi * (k + 0.5) / N, os);
			sD += c.cd;
			sL += c.cl;
			sM += c.cm;
		}
		EXPECT_NEAR(sD / N, cbarD(os), 1e-8) << os;
		EXPECT_NEAR(sL / N, -cbarL(os), 1e-12) << os;
		EXPECT_NEAR(sM / N, cbarM(os), 1e-12) << os;
	}
}

// Magnus sense: wind along +X, counter-clockwise spin -> downward mean lift
TEST(Qs1Model, MagnusSense)
{
	Qs1Model m;
	PlateGeometry g;
	const double U = 20, omega = 10, qA = 0.5 * kRho * U * U * g.area();
	const AeroLoad spin = m.load(g, test::planarState(0.4, 0, 0, omega), btVector3(U, 0, 0), kRho);
	const AeroLoad rest = m.load(g, test::planarState(0.4), btVector3(U, 0, 0), kRho);
	const double os = omega * g.length / U;
	EXPECT_NEAR(spin.F_W.y() - rest.F_W.y(), -qA * cbarL(os), 1e-10);
	EXPECT_LT(spin.F_W.y() - rest.F_W.y(), 0.0);
	EXPECT_NEAR(spin.F_W.x() - rest.F_W.x(), qA * (cbarD(os) - 0.63), 1e-10);
	EXPECT_NEAR(spin.M_W.z() - rest.M_W.z(), qA * g.length * cbarM(os), 1e-10);
}

// V is floored at 1e-6 m/s in omega*: a spinning plate in nearly still air stays finite
TEST(Qs1Model, OmegaStarFloor)
{
	Qs1Model m;
	PlateGeometry g;
	const double V = 1e-9, omega = 2.0;
	const AeroLoad L = m.load(g, test::planarState(0.0, 0, 0, omega), btVector3(V, 0, 0), kRho);
	const double qA = 0.5 * kRho * V * V * g.area();
	const double os = omega * g.length / 1e-6;
	EXPECT_TRUE(std::isfinite(L.F_W.x()) && std::isfinite(L.F_W.y()) && std::isfinite(L.M_W.z()));
	EXPECT_NEAR(L.M_W.z(), qA * g.length * (staticCoefficients(0).cm + cbarM(os)), 1e-12 * std::fabs(qA * cbarM(os)));
}

TEST(Qs1Model, DimensionalInvariance)
{
	Qs1Model m;
	for (double scale : {0.05, 3.0})
	{
		PlateGeometry g1, g2;
		g2.length = scale;
		g2.width = 0.6 * scale;
		g1.width = 0.6;
		const double U1 = 20, U2 = 9.0 * scale, os = 0.6;
		const AeroLoad a = m.load(g1, test::planarState(-0.8, 2.0, 1.0, os * std::hypot(U1 - 2.0, 1.0) / g1.length), btVector3(U1, 0, 0), kRho);
		const double f = U2 / U1;
		const AeroLoad b = m.load(g2, test::planarState(-0.8, 2.0 * f, 1.0 * f, os * f * std::hypot(U1 - 2.0, 1.0) / g2.length), btVector3(U2, 0, 0), kRho);
		test::expectSamePlanarCoefficients(a, g1, U1, b, g2, U2, 1e-13);
	}
}

TEST(Qs1Model, Cn90ScalesStaticPart)
{
	Qs1Params p;
	p.cn90 = 1.98;
	Qs1Model m(p);
	EXPECT_NEAR(m.coefficients(deg(90), 0).cd, 1.98 - m.meanStaticDrag() + 0.63, 1e-14);
	EXPECT_NEAR(m.meanStaticDrag(), kCbarDs * 1.98 / 1.17, 1e-6);
	p.cn90 = 3.5;
	EXPECT_THROW(Qs1Model{p}, InputError);
}

}  // namespace
}  // namespace wb
