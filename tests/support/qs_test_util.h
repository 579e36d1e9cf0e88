// Helpers shared by the quasi-steady model tests (tests/plugin/qs*_test.cpp).
#ifndef WINDBORNE_TESTS_QS_TEST_UTIL_H
#define WINDBORNE_TESTS_QS_TEST_UTIL_H

#include <cmath>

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

}  // namespace test
}  // namespace wb

#endif
