// windborne (private): the static vector-form load of docs/models/static-coefficients.md with the
// intermediate quantities QS3D reuses (one pass, no repeated square roots).
#ifndef WINDBORNE_STATIC_LOAD3D_H
#define WINDBORNE_STATIC_LOAD3D_H

#include <cmath>

#include "windborne/coefficients.h"

namespace wb {
namespace detail {

struct StaticLoad3d {
	btVector3 F_W{0, 0, 0}, M_W{0, 0, 0}, r_cp_W{0, 0, 0};
	btVector3 span_axis{0, 0, 0};  // a = (w x n)/|w x n|, zero when broadside
	double sinA = 0, cosA = 0;
	bool broadside = true;         // in-plane part of Wv <= kBroadsideCos V
};

// Wv = u_air_W - v_WP with V = |Wv| >= kMinRelativeSpeed given; qA = rho V^2 A / 2
inline void staticLoad3d(const btVector3& Wv, double V, const btMatrix3x3& R_WP, const PlateGeometry& g,
                         double qA, double cn90, StaticLoad3d& out)
{
	const btVector3 n(R_WP[0][1], R_WP[1][1], R_WP[2][1]);
	const double Wn = Wv.dot(n);
	const btVector3 inPlane = Wv - Wn * n;
	const double ip = inPlane.length();
	const double invV = 1.0 / V;
	out.sinA = std::fabs(Wn) * invV;
	out.cosA = ip * invV;
	// F_N = q A C_N sgn(Wv.n) n
	const double fN = qA * normalForceCoefficientAbsSin(out.sinA, cn90) * sgn(Wn);
	out.F_W = fN * n;
	out.broadside = !(ip > kBroadsideCos * V);
	if (out.broadside) return;  // no in-plane part: r_cp = 0
	// u_up toward the upwind edge; e with the planform chord along u_up (u_up is a unit in-plane
	// vector, so its body x and z components have unit norm)
	const double invIp = 1.0 / ip;
	const btVector3 u_up = inPlane * (-invIp);
	const double ux = std::fabs(u_up.x() * R_WP[0][0] + u_up.y() * R_WP[1][0] + u_up.z() * R_WP[2][0]);
	const double uz = std::fabs(u_up.x() * R_WP[0][2] + u_up.y() * R_WP[1][2] + u_up.z() * R_WP[2][2]);
	const double chord = (ux * g.width >= uz * g.length) ? g.length / ux : g.width / uz;
	const double e = chord * centreOfPressureRatioAbs(out.sinA, out.cosA);
	out.r_cp_W = e * u_up;
	const btVector3 upXn = u_up.cross(n);  // unit: u_up is perpendicular to n
	out.M_W = (e * fN) * upXn;
	// w x n / |w x n| = Wv x n / ip = -(u_up x n) ip / ip
	out.span_axis = -upXn;
}

}  // namespace detail
}  // namespace wb

#endif
