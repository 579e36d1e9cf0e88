// QS3D, the 6DOF generalisation of QS1 (docs/models/qs3d.md).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "qs_test_util.h"
#include "windborne/qs1_model.h"
#include "windborne/qs3d_model.h"

namespace wb {
namespace {

using namespace test;  // the helpers of qs_test_util.h


btMatrix3x3 randomRotation(std::mt19937& rng)
{
	std::normal_distribution<double> n(0, 1);
	btQuaternion q(n(rng), n(rng), n(rng), n(rng));
	q.normalize();
	btMatrix3x3 R;
	R.setRotation(q);
	return R;
}

btVector3 randomVector(std::mt19937& rng, double scale)
{
	std::uniform_real_distribution<double> u(-scale, scale);
	return btVector3(u(rng), u(rng), u(rng));
}

// a random 3D state: orientation, then v_WP with components in [-vScale, vScale] m/s, then w_WP
// in [-wScale, wScale] rad/s (this draw order)
BodyState randomState(std::mt19937& rng, double vScale, double wScale)
{
	BodyState s;
	s.R_WP = randomRotation(rng);
	s.v_WP = randomVector(rng, vScale);
	s.w_WP = randomVector(rng, wScale);
	return s;
}

TEST(Qs3dModel, RegistryFacts)
{
	Qs3dModel m;
	EXPECT_EQ(m.name(), "qs3d");
	EXPECT_FALSE(m.planar());
}

// in planar motion QS3D equals QS1 to rounding (random planar states, fixed seed)
TEST(Qs3dModel, EqualsQs1InPlanarMotion)
{
	for (Qs3dSpinAxis axis : {Qs3dSpinAxis::Spanwise, Qs3dSpinAxis::WindNormal})
	{
		QsParams p;
		p.qs3d_spin_axis = axis;
		Qs1Model m1(p);
		Qs3dModel m3(p);
		std::mt19937 rng(20121);
		std::uniform_real_distribution<double> ang(-kPi, kPi), vel(-30, 30), spin(-60, 60), size(0.2, 2.0);
		for (int k = 0; k < 2000; ++k)
		{
			PlateGeometry g;
			g.length = size(rng);
			g.width = size(rng);
			const BodyState s = test::planarState(ang(rng), vel(rng), vel(rng), (k % 10 == 0) ? 0.0 : spin(rng));
			const btVector3 u(std::fabs(vel(rng)), 0.2 * vel(rng), 0);
			const AeroLoad a = m1.load(g, s, u, kRho), b = m3.load(g, s, u, kRho);
			const double Wx = u.x() - s.v_WP.x(), Wy = u.y() - s.v_WP.y();
			const double qA = 0.5 * kRho * (Wx * Wx + Wy * Wy) * g.area();
			EXPECT_NEAR(b.F_W.x(), a.F_W.x(), 1e-12 * qA) << k;
			EXPECT_NEAR(b.F_W.y(), a.F_W.y(), 1e-12 * qA) << k;
			EXPECT_NEAR(b.F_W.z(), 0.0, 1e-12 * qA) << k;
			EXPECT_NEAR(b.M_W.z(), a.M_W.z(), 1e-12 * qA * g.length) << k;
			EXPECT_NEAR(b.M_W.x(), 0.0, 1e-12 * qA * g.length) << k;
			EXPECT_NEAR(b.M_W.y(), 0.0, 1e-12 * qA * g.length) << k;
		}
	}
}

// worked case of docs/models/static-coefficients.md at rest: QS1's values, drag offset Cbar_D(0) - Cbar_Ds
TEST(Qs3dModel, WorkedCaseAtRest)
{
	Qs3dModel m;
	PlateGeometry g;
	const double qA = 0.5 * kRho * 400 * g.area();
	const double off = 0.63 - meanStaticDrag(1.17);
	const AeroLoad L = m.load(g, test::planarState(deg(30)), btVector3(20, 0, 0), kRho);
	EXPECT_NEAR(L.F_W.x(), 91.85 + qA * off, 1e-3 * 91.85);
	EXPECT_NEAR(L.F_W.y(), -159.09, 1e-3 * 159.09);
	EXPECT_NEAR(L.M_W.z(), 21.42, 1e-3 * 21.42);
	EXPECT_NEAR(L.F_W.x() / qA - off, 0.3749, 1e-3 * 0.3749);
}

// zero relative wind: exactly zero load in any 3D state
TEST(Qs3dModel, ZeroRelativeWindGivesExactlyZeroLoad)
{
	Qs3dModel m;
	PlateGeometry g;
	std::mt19937 rng(7);
	for (int k = 0; k < 20; ++k)
	{
		const BodyState s = randomState(rng, 10, 20);
		const btVector3 rel = (k % 2) ? btVector3(0, 0, 0) : randomVector(rng, 1e-13);
		const AeroLoad L = m.load(g, s, s.v_WP + rel, kRho);
		EXPECT_EQ(L.F_W, btVector3(0, 0, 0));
		EXPECT_EQ(L.M_W, btVector3(0, 0, 0));
	}
}

// frame invariance: rotating the whole scene rotates the load; reflecting it through the XZ
// plane (alpha -> -alpha, omega -> -omega in 2D) keeps drag and flips lift and moment
TEST(Qs3dModel, RotationAndMirrorInvariance)
{
	for (Qs3dSpinAxis axis : {Qs3dSpinAxis::Spanwise, Qs3dSpinAxis::WindNormal})
	{
		QsParams p;
		p.qs3d_spin_axis = axis;
		Qs3dModel m(p);
		PlateGeometry g;
		g.length = 1.3;
		g.width = 0.7;
		std::mt19937 rng(99);
		const btMatrix3x3 S(1, 0, 0, 0, -1, 0, 0, 0, 1);
		for (int k = 0; k < 500; ++k)
		{
			const BodyState s = randomState(rng, 10, 30);
			const btVector3 u = btVector3(20, 0, 0) + randomVector(rng, 5);
			const AeroLoad L = m.load(g, s, u, kRho);
			const double scale = 0.5 * kRho * (u - s.v_WP).length2() * g.area() * 1e-12 * 4;

			const btMatrix3x3 Q = randomRotation(rng);
			BodyState r;
			r.R_WP = Q * s.R_WP;
			r.v_WP = Q * s.v_WP;
			r.w_WP = Q * s.w_WP;
			const AeroLoad Lr = m.load(g, r, Q * u, kRho);
			EXPECT_NEAR((Lr.F_W - Q * L.F_W).length(), 0.0, scale) << k;
			EXPECT_NEAR((Lr.M_W - Q * L.M_W).length(), 0.0, scale * g.length) << k;

			// mirror: R -> S R S (a proper rotation; the plate is symmetric about its mid-plane),
			// polar vectors -> S v, axial vectors -> -S w
			BodyState mm;
			mm.R_WP = S * s.R_WP * S;
			mm.v_WP = S * s.v_WP;
			mm.w_WP = -(S * s.w_WP);
			const AeroLoad Lm = m.load(g, mm, S * u, kRho);
			EXPECT_NEAR((Lm.F_W - S * L.F_W).length(), 0.0, scale) << k;
			EXPECT_NEAR((Lm.M_W + S * L.M_W).length(), 0.0, scale * g.length) << k;
		}
	}
}

// broadside at rest, in any orientation: F = q A (C_N90 - Cbar_Ds + Cbar_D(0)) w, no moment, no NaN
TEST(Qs3dModel, BroadsideClosedForm)
{
	Qs3dModel m;
	PlateGeometry g;
	std::mt19937 rng(3);
	for (int k = 0; k < 10; ++k)
	{
		BodyState s;
		s.R_WP = randomRotation(rng);
		const btVector3 n = s.R_WP.getColumn(1);
		const double U = 12.0;
		const btVector3 u = (k % 2 ? U : -U) * n;
		const AeroLoad L = m.load(g, s, u, kRho);
		const double qA = 0.5 * kRho * U * U * g.area();
		EXPECT_NEAR((L.F_W - qA * (1.17 - meanStaticDrag(1.17) + 0.63) * (u / U)).length(), 0.0, 1e-10 * qA);
		EXPECT_NEAR(L.M_W.length(), 0.0, 1e-10 * qA);
		// spinning broadside about an in-plane axis: Magnus lift and rotating moment about it
		s.w_WP = 8.0 * s.R_WP.getColumn(0);
		const AeroLoad Ls = m.load(g, s, u, kRho);
		const double os = 8.0 * g.length / U;
		const btVector3 w = u / U, h = s.R_WP.getColumn(0);
		const btVector3 F = qA * ((1.17 - meanStaticDrag(1.17) + cbarD(os)) * w + cbarL(os) * w.cross(h));
		EXPECT_NEAR((Ls.F_W - F).length(), 0.0, 1e-10 * qA);
		EXPECT_NEAR((Ls.M_W - qA * g.length * cbarM(os) * h).length(), 0.0, 1e-10 * qA);
	}
}

// stated limitation: spin about the wind axis and (default) about the plate normal gets no
// rotating-plate load, so the load equals that of the non-spinning plate
TEST(Qs3dModel, NoRotatingLoadForSpinAboutWindOrNormal)
{
	PlateGeometry g;
	std::mt19937 rng(11);
	for (int k = 0; k < 50; ++k)
	{
		BodyState s;
		s.R_WP = randomRotation(rng);
		const btVector3 u(20, 0, 0);
		const btVector3 w(1, 0, 0), n = s.R_WP.getColumn(1);
		for (Qs3dSpinAxis axis : {Qs3dSpinAxis::Spanwise, Qs3dSpinAxis::WindNormal})
		{
			QsParams p;
			p.qs3d_spin_axis = axis;
			Qs3dModel m(p);
			const AeroLoad rest = m.load(g, s, u, kRho);
			BodyState sw = s;
			sw.w_WP = 17.0 * w;
			const AeroLoad Lw = m.load(g, sw, u, kRho);
			EXPECT_NEAR((Lw.F_W - rest.F_W).length(), 0.0, 1e-9);
			EXPECT_NEAR((Lw.M_W - rest.M_W).length(), 0.0, 1e-9);
			if (axis == Qs3dSpinAxis::Spanwise)
			{
				BodyState sn = s;
				sn.w_WP = -9.0 * n;
				const AeroLoad Ln = m.load(g, sn, u, kRho);
				EXPECT_NEAR((Ln.F_W - rest.F_W).length(), 0.0, 1e-9);
				EXPECT_NEAR((Ln.M_W - rest.M_W).length(), 0.0, 1e-9);
			}
		}
	}
	// the literal section-5 projection does load a plate spinning about its normal when the wind
	// is oblique (why Spanwise is the default)
	QsParams p;
	p.qs3d_spin_axis = Qs3dSpinAxis::WindNormal;
	Qs3dModel lit(p);
	BodyState s = test::planarState(deg(30));
	const AeroLoad rest = lit.load(g, s, btVector3(20, 0, 0), kRho);
	s.w_WP = 5.0 * s.R_WP.getColumn(1);
	EXPECT_GT((lit.load(g, s, btVector3(20, 0, 0), kRho).M_W - rest.M_W).length(), 1.0);
}

// same dimensionless state (orientation, relative-wind direction, omega L / V): same
// coefficients when U and L scale
TEST(Qs3dModel, DimensionalInvariance)
{
	Qs3dModel m;
	std::mt19937 rng(5);
	for (int k = 0; k < 20; ++k)
	{
		const BodyState s1 = randomState(rng, 5, 10);
		const btVector3 u1 = btVector3(20, 0, 0) + randomVector(rng, 3);
		PlateGeometry g1, g2;
		g1.length = 0.8;
		g1.width = 1.1;
		const double sL = 3.5, sU = 0.4;
		g2.length = sL * g1.length;
		g2.width = sL * g1.width;
		BodyState s2 = s1;
		s2.v_WP = sU * s1.v_WP;
		s2.w_WP = (sU / sL) * s1.w_WP;
		const AeroLoad a = m.load(g1, s1, u1, kRho), b = m.load(g2, s2, sU * u1, kRho);
		const double q1 = 0.5 * kRho * (u1 - s1.v_WP).length2() * g1.area();
		const double q2 = 0.5 * kRho * (sU * u1 - s2.v_WP).length2() * g2.area();
		EXPECT_NEAR((a.F_W / q1 - b.F_W / q2).length(), 0.0, 1e-13) << k;
		EXPECT_NEAR((a.M_W / (q1 * g1.length) - b.M_W / (q2 * g2.length)).length(), 0.0, 1e-13) << k;
	}
}

// the centre of pressure uses the planform chord along u_up: wind in the plane of the span
TEST(Qs3dModel, ChordAlongUpwindDirection)
{
	Qs3dModel m;
	PlateGeometry g;
	g.length = 1.0;
	g.width = 2.5;
	// plate pitched about world X by 30 deg so the span (body z) tilts; wind along Z sees the span as chord
	BodyState s;
	s.R_WP.setRotation(btQuaternion(btVector3(1, 0, 0), deg(-60)));  // body z -> (0, sin60, cos60)
	const btVector3 u(0, 0, 20);
	const AeroLoad L = m.load(g, s, u, kRho);
	const StaticPlateLoad st = staticPlateLoad(u, s.R_WP, g, kRho);
	const double sinA = st.sinA, cosA = st.cosA;
	EXPECT_NEAR(sinA, std::sin(deg(60)), 1e-12);
	const double e = g.width * 0.75 * cosA / (4 + kPi * sinA);
	EXPECT_NEAR(st.r_cp_W.length(), e, 1e-12);
	const double qA = 0.5 * kRho * 400 * g.area();
	EXPECT_NEAR(L.M_W.length(), qA * normalForceCoefficient(deg(60)) * e, 1e-9);
}

}  // namespace
}  // namespace wb
