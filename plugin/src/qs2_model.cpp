#include "windborne/qs2_model.h"

#include <cmath>

#include "planar_flow.h"

namespace wb {

Qs2Model::Qs2Model(const Qs2Params& p) : m_p(p)
{
	validate(m_p);
}

PlateCoefficients Qs2Model::coefficients(double alpha, double omegaStar) const
{
	const double a = wrapAngle(alpha);
	return coefficientsSinCos(std::sin(a), std::cos(a), omegaStar);
}

PlateCoefficients Qs2Model::coefficientsSinCos(double sinA, double cosA, double omegaStar) const
{
	const RotatingSinusoid r = m_p.rotating.sinusoidAt(omegaStar);
	const double s = sgn(omegaStar);  // Eq 29: k1
	const double sin2a = 2.0 * sinA * cosA;
	const double cos2a = (cosA - sinA) * (cosA + sinA);
	PlateCoefficients c;
	// Eq 26: sin(2a - pi/2) = -cos 2a
	c.cd = r.cd_mean - r.cd_amp * cos2a;
	// Eq 27 with the Magnus-sense mean lift (docs/models/static-coefficients.md)
	c.cl = -s * r.cl_mean + r.cl_amp * sin2a;
	// Eq 28
	c.cm = s * r.cm_mean - r.cm_amp * sin2a;
	return c;
}

AeroLoad Qs2Model::load(const PlateGeometry& g, const BodyState& s, const btVector3& u_air_W,
                        double air_density) const
{
	detail::PlanarFlow f;
	if (!detail::planarFlow(g, s, u_air_W, f)) return AeroLoad();
	return detail::planarLoad(g, f, coefficientsSinCos(f.sinA, f.cosA, f.omegaStar), air_density);
}

}  // namespace wb
