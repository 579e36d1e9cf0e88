// Helpers shared by the quasi-steady model tests (tests/plugin/qs*_test.cpp).
#ifndef WINDBORNE_TESTS_QS_TEST_UTIL_H
#define WINDBORNE_TESTS_QS_TEST_UTIL_H

#include <cmath>

#include <gtest/gtest.h>

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btQuaternion.h>

#include "windborne/force_model.h"

namespace wb {
namespace test {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1.225;  // [kg/m^3]
inline double deg(double d) { return d * kPi / 180.0; }

// Planar state: chord angle theta about +Z [rad], centroid velocity (u, v) [m/s], omega about +Z.
inline BodyState planarState(double theta, double u = 0, double v = 0, double omega = 0)
{
	BodyState s;
	s.R_WP.setRotation(btQuaternion(btVector3(0, 0, 1), theta));
	s.v_WP.setValue(u, v, 0);
	s.w_WP.setValue(0, 0, omega);
	return s;
}

// Angle of attack alpha = wrap(beta - theta) of a plate at rest in wind U along +X is -theta.
inline BodyState stateForAlpha(double alpha, double omega = 0) { return planarState(-alpha, 0, 0, omega); }

// got within the relative tolerance rel of want; what names the quantity in the failure message
inline void expectRel(double got, double want, double rel, const char* what)
{
	EXPECT_NEAR(got, want, rel * std::fabs(want)) << what;
}

// Dimensional invariance: planar load a on plate g1 in wind U1 and load b on g2 in U2 [m/s] have
// the same force and moment coefficients (q = rho U^2 A / 2, moment over q A L) within tol [-].
inline void expectSamePlanarCoefficients(const AeroLoad& a, const PlateGeometry& g1, double U1, const AeroLoad& b,
                                         const PlateGeometry& g2, double U2, double tol)
{
	const double q1 = 0.5 * kRho * U1 * U1 * g1.area(), q2 = 0.5 * kRho * U2 * U2 * g2.area();
	EXPECT_NEAR(a.F_W.x() / q1, b.F_W.x() / q2, tol);
	EXPECT_NEAR(a.F_W.y() / q1, b.F_W.y() / q2, tol);
	EXPECT_NEAR(a.M_W.z() / (q1 * g1.length), b.M_W.z() / (q2 * g2.length), tol);
}

// The ESTIMATE fits of the rotating-plate means, docs/models/static-coefficients.md, written out independently
// of the library; w = |omega*| [-].
inline double cbarD(double w) { return 0.63 + 0.60 * (1 - std::exp(-w / 0.6)); }
inline double cbarL(double w) { return 0.90 * (1 - std::exp(-w / 0.4)); }
inline double cbarM(double w) { return 0.04 * (1 - (w / 0.75) * (w / 0.75)); }

// Mirror image through the XZ plane (alpha -> -alpha, omega* -> -omega*): m has c's drag and the
// opposite lift and moment, each within tol [-].
inline void expectMirrorCoefficients(const PlateCoefficients& c, const PlateCoefficients& m, double tol)
{
	EXPECT_NEAR(m.cd, c.cd, tol);
	EXPECT_NEAR(m.cl, -c.cl, tol);
	EXPECT_NEAR(m.cm, -c.cm, tol);
}

// The same for planar loads: m has a's F_x and the opposite F_y and M_z, each within tol [N, N m].
inline void expectMirrorLoads(const AeroLoad& a, const AeroLoad& m, double tol)
{
	EXPECT_NEAR(m.F_W.x(), a.F_W.x(), tol);
	EXPECT_NEAR(m.F_W.y(), -a.F_W.y(), tol);
	EXPECT_NEAR(m.M_W.z(), -a.M_W.z(), tol);
}

}  // namespace test
}  // namespace wb

#endif
