// windborne (private): the in-plane relative wind and angle of attack of the 2D models
// (docs/models/static-coefficients.md), and the load from 2D coefficients.
#ifndef WINDBORNE_PLANAR_FLOW_H
#define WINDBORNE_PLANAR_FLOW_H

#include <algorithm>
#include <cmath>

#include "windborne/coefficients.h"
#include "windborne/force_model.h"

namespace wb {
namespace detail {

struct PlanarFlow {
	double V = 0;            // in-plane relative speed [m/s]
	double wx = 0, wy = 0;   // unit relative-wind direction w
	double sinA = 0, cosA = 0;  // sin and cos of alpha = beta - theta
	double omegaStar = 0;    // omega L / max(V, 1e-6), signed [-]
};

// False when V < kMinRelativeSpeed (the load is then exactly zero). NaN states pass through.
inline bool planarFlow(const PlateGeometry& g, const BodyState& s, const btVector3& u_air_W, PlanarFlow& f)
{
	const double Wx = u_air_W.x() - s.v_WP.x();
	const double Wy = u_air_W.y() - s.v_WP.y();
	f.V = std::sqrt(Wx * Wx + Wy * Wy);
	if (f.V < kMinRelativeSpeed) return false;
	f.wx = Wx / f.V;
	f.wy = Wy / f.V;
	// chord direction (body x in world) projected on XY: theta = atan2(c_y, c_x)
	double cx = s.R_WP[0][0], cy = s.R_WP[1][0];
	const double cl = std::sqrt(cx * cx + cy * cy);
	if (cl > 0)
	{
		cx /= cl;
		cy /= cl;
	}
	else
	{
		cx = 1;
		cy = 0;
	}
	// sin(beta - theta), cos(beta - theta) without trigonometry
	f.sinA = cx * f.wy - cy * f.wx;
	f.cosA = cx * f.wx + cy * f.wy;
	f.omegaStar = s.w_WP.z() * g.length / std::max(f.V, kOmegaStarSpeedFloor);
	return true;
}

// F = q A (C_D w + C_L Z x w), M = q A L C_M Z (docs/models/static-coefficients.md)
inline AeroLoad planarLoad(const PlateGeometry& g, const PlanarFlow& f, const PlateCoefficients& c, double rho)
{
	const double qA = 0.5 * rho * f.V * f.V * g.area();
	AeroLoad out;
	out.F_W.setValue(qA * (c.cd * f.wx - c.cl * f.wy), qA * (c.cd * f.wy + c.cl * f.wx), 0);
	out.M_W.setValue(0, 0, qA * g.length * c.cm);
	return out;
}

}  // namespace detail
}  // namespace wb

#endif
