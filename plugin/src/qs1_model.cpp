#include "windborne/qs1_model.h"

#include <cmath>

#include "planar_flow.h"

namespace wb {

Qs1Model::Qs1Model(const Qs1Params& p) : m_p(p)
{
	validate(m_p);
	m_cbarDs = wb::meanStaticDrag(m_p.cn90);
}

PlateCoefficients Qs1Model::coefficients(double alpha, double omegaStar) const
{
	const double a = wrapAngle(alpha);
	return coefficientsSinCos(std::sin(a), std::cos(a), omegaStar);
}

PlateCoefficients Qs1Model::coefficientsSinCos(double sinA, double cosA, double omegaStar) const
{
	const RotatingValues r = m_p.rotating.meansAt(omegaStar);
	const double s = sgn(omegaStar);  // the seed's k1 (Eq 29)
	PlateCoefficients c = staticCoefficientsSinCos(sinA, cosA, m_p.cn90);
	// Eqs 4-5: C = C_s(a) - Cbar_s + C_R(omega*); the static lift and moment average to zero
	c.cd += r.cd_mean - m_cbarDs;
	c.cl -= s * r.cl_mean;
	c.cm += s * r.cm_mean;
	return c;
}

AeroLoad Qs1Model::load(const PlateGeometry& g, const BodyState& s, const btVector3& u_air_W,
                        double air_density) const
{
	detail::PlanarFlow f;
	if (!detail::planarFlow(g, s, u_air_W, f)) return AeroLoad();
	return detail::planarLoad(g, f, coefficientsSinCos(f.sinA, f.cosA, f.omegaStar), air_density);
}

}  // namespace wb
