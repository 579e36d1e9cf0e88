// QS2 (seed Eqs 26-29, docs/models/qs2.md): closed forms, symmetry, cycle statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

#include "qs_test_util.h"
#include "windborne/errors.h"
#include "windborne/qs2_model.h"

namespace wb {
namespace {

using namespace test;  // the helpers of qs_test_util.h

const double kAD = std::sqrt(2.0) * 0.41, kAL = std::sqrt(2.0) * 0.49, kAM = std::sqrt(2.0) * 0.0625;

TEST(Qs2Model, RegistryFacts)
{
	Qs2Model m;
	EXPECT_EQ(m.name(), "qs2");
	EXPECT_TRUE(m.planar());
	EXPECT_TRUE(m.params().rotating.isEstimate());
}

// Eqs 26-28 against the closed form at several alpha and omega*
TEST(Qs2Model, CoefficientsMatchEqs26To28)
{
	Qs2Model m;
	for (double aDeg : {-150.0, -90.0, -30.0, 0.0, 10.0, 45.0, 90.0, 135.0, 180.0})
		for (double os : {-2.0, -0.5, 0.0, 0.3, 0.75, 1.7})
		{
			const double a = deg(aDeg), w = std::fabs(os);
			const double s = (os > 0) - (os < 0);
			const PlateCoefficients c = m.coefficients(a, os);
			EXPECT_NEAR(c.cd, cbarD(w) - kAD * std::cos(2 * a), 1e-12) << aDeg << " " << os;
			EXPECT_NEAR(c.cl, -s * cbarL(w) + kAL * std::sin(2 * a), 1e-12) << aDeg << " " << os;
			EXPECT_NEAR(c.cm, s * cbarM(w) - kAM * std::sin(2 * a), 1e-12) << aDeg << " " << os;
		}
}

// zero relative wind: exactly zero load, no NaN (plate moving with the air, spinning)
TEST(Qs2Model, ZeroRelativeWindGivesExactlyZeroLoad)
{
	Qs2Model m;
	PlateGeometry g;
	BodyState s = test::planarState(0.7, 3.0, -2.0, 5.0);
	for (const btVector3& rel : {btVector3(0, 0, 0), btVector3(1e-13, 0, 0), btVector3(0, -5e-13, 0)})
	{
		const AeroLoad L = m.load(g, s, s.v_WP + rel, kRho);
		EXPECT_EQ(L.F_W, btVector3(0, 0, 0));
		EXPECT_EQ(L.M_W, btVector3(0, 0, 0));
	}
}

// alpha -> -alpha with omega -> -omega keeps drag and flips lift and moment
TEST(Qs2Model, MirrorSymmetry)
{
	Qs2Model m;
	PlateGeometry g;
	const btVector3 u(20, 0, 0);
	for (double aDeg = -175; aDeg <= 175; aDeg += 12.5)
		for (double omega : {0.0, 4.0, 15.0, 40.0})
		{
			const PlateCoefficients c = m.coefficients(deg(aDeg), omega / 20);
			const PlateCoefficients d = m.coefficients(deg(-aDeg), -omega / 20);
			test::expectMirrorCoefficients(c, d, 1e-14);
			// the same through load(): mirror the state through the XZ plane
			const AeroLoad La = m.load(g, test::planarState(deg(30 - aDeg), 1.0, 2.0, omega), u, kRho);
			const AeroLoad Lb = m.load(g, test::planarState(-deg(30 - aDeg), 1.0, -2.0, -omega), u, kRho);
			test::expectMirrorLoads(La, Lb, 1e-10);
		}
}

// broadside plate at rest (alpha = 90 deg, omega = 0): F_x = q A (Cbar_D(0) + A_D), no lift, no moment
TEST(Qs2Model, BroadsideClosedForm)
{
	Qs2Model m;
	PlateGeometry g;
	const double q = 0.5 * kRho * 400.0;
	const AeroLoad L = m.load(g, test::stateForAlpha(deg(90)), btVector3(20, 0, 0), kRho);
	EXPECT_NEAR(L.F_W.x(), q * g.area() * (0.63 + kAD), 1e-9);
	EXPECT_NEAR(L.F_W.y(), 0.0, 1e-9);
	EXPECT_NEAR(L.M_W.z(), 0.0, 1e-9);
	EXPECT_NEAR(L.F_W.x() / (q * g.area()), 1.2098275, 1e-6);
	EXPECT_EQ(L.F_W.z(), 0.0);
	EXPECT_EQ(L.M_W.x(), 0.0);
	EXPECT_EQ(L.M_W.y(), 0.0);
}

// a uniformly rotating plate: cycle mean of C_M = Cbar_M(omega*), rms = Crms_M
TEST(Qs2Model, CycleMeanAndRmsOverUniformRotation)
{
	Qs2Model m;
	PlateGeometry g;
	const double U = 20, qA = 0.5 * kRho * U * U * g.area();
	for (double os : {0.2, 0.75, 1.5})
	{
		const int N = 3600;
		double sumD = 0, sumL = 0, sumM = 0, sqD = 0, sqL = 0, sqM = 0;
		for (int k = 0; k < N; ++k)
		{
			const double theta = 2 * kPi * k / N;
			const AeroLoad L = m.load(g, test::planarState(theta, 0, 0, os * U / g.length), btVector3(U, 0, 0), kRho);
			const double cd = L.F_W.x() / qA, cl = L.F_W.y() / qA, cm = L.M_W.z() / (qA * g.length);
			sumD += cd; sumL += cl; sumM += cm;
			sqD += cd * cd; sqL += cl * cl; sqM += cm * cm;
		}
		const RotatingValues r = m.params().rotating.at(os);
		EXPECT_NEAR(sumM / N, r.cm_mean, 1e-12) << os;
		EXPECT_NEAR(sumM / N, cbarM(os), 1e-12) << os;
		EXPECT_NEAR(std::sqrt(sqM / N), r.cm_rms, 1e-12) << os;
		EXPECT_NEAR(sumD / N, cbarD(os), 1e-12) << os;
		EXPECT_NEAR(std::sqrt(sqD / N), r.cd_rms, 1e-12) << os;
		EXPECT_NEAR(sumL / N, -cbarL(os), 1e-12) << os;  // counter-clockwise spin: downward Magnus lift
		EXPECT_NEAR(std::sqrt(sqL / N), r.cl_rms, 1e-12) << os;
	}
	// the mean moment vanishes at the autorotation rate omega* = 0.75 (Iversen 1979)
	EXPECT_NEAR(m.coefficients(0.3, 0.75).cm + m.coefficients(0.3 + kPi / 2, 0.75).cm, 0.0, 1e-15);
}

// same alpha and omega*: same coefficients when U and L scale (dimensional invariance)
TEST(Qs2Model, DimensionalInvariance)
{
	Qs2Model m;
	for (double scale : {0.1, 2.5, 7.0})
	{
		PlateGeometry g1, g2;
		g2.length = scale;
		g2.width = 1.3 * scale;
		g1.width = 1.3;
		const double U1 = 20, U2 = 20 * std::sqrt(scale) * 1.7;
		const double os = 0.4;
		const AeroLoad a = m.load(g1, test::planarState(0.5, 0, 0, os * U1 / g1.length), btVector3(U1, 0, 0), kRho);
		const AeroLoad b = m.load(g2, test::planarState(0.5, 0, 0, os * U2 / g2.length), btVector3(U2, 0, 0), kRho);
		test::expectSamePlanarCoefficients(a, g1, U1, b, g2, U2, 1e-13);
	}
}

// the 2D model reads only the in-plane relative wind
TEST(Qs2Model, IgnoresCrosswindComponent)
{
	Qs2Model m;
	PlateGeometry g;
	const BodyState s = test::planarState(0.3, 1, 2, 3);
	const AeroLoad a = m.load(g, s, btVector3(20, 1, 0), kRho);
	const AeroLoad b = m.load(g, s, btVector3(20, 1, 7), kRho);
	EXPECT_EQ(a.F_W, b.F_W);
	EXPECT_EQ(a.M_W, b.M_W);
}

// a coefficient table replaces the ESTIMATE defaults
TEST(Qs2Model, UsesCoefficientTable)
{
	RotatingRow r0, r1;
	r0.omega_star = 0;
	r0.v = {0.5, 0.1, 0.02, 0.6, 0.3, 0.05};
	r1.omega_star = 1;
	r1.v = {0.9, 0.7, -0.02, 1.0, 0.8, 0.1};
	Qs2Params p;
	p.rotating = RotatingCoefficients::fromRows({r0, r1}, "test rows");
	Qs2Model m(p);
	const double a = deg(20), os = 0.5;
	const double cdm = 0.7, cdr = 0.8, cmm = 0.0, cmr = 0.075;
	const PlateCoefficients c = m.coefficients(a, os);
	EXPECT_NEAR(c.cd, cdm - std::sqrt(2 * (cdr * cdr - cdm * cdm)) * std::cos(2 * a), 1e-12);
	EXPECT_NEAR(c.cm, cmm - std::sqrt(2 * (cmr * cmr - cmm * cmm)) * std::sin(2 * a), 1e-12);
	EXPECT_FALSE(m.params().rotating.isEstimate());
}

TEST(Qs2Model, RejectsBadCn90)
{
	Qs2Params p;
	p.cn90 = -1;
	EXPECT_THROW(Qs2Model{p}, InputError);
	p.cn90 = std::numeric_limits<double>::quiet_NaN();
	EXPECT_THROW(Qs2Model{p}, InputError);
}

}  // namespace
}  // namespace wb
