#include "windborne/qs3d_model.h"

#include <algorithm>
#include <cmath>

namespace wb {

Qs3dModel::Qs3dModel(const Qs3dParams& p) : m_p(p)
{
	validate(m_p);
	m_cbarDs = wb::meanStaticDrag(m_p.cn90);
}

AeroLoad Qs3dModel::load(const PlateGeometry& g, const BodyState& s, const btVector3& u_air_W,
                         double air_density) const
{
	AeroLoad out;
	const btVector3 Wv = u_air_W - s.v_WP;
	const double V = Wv.length();
	if (V < kMinRelativeSpeed) return out;  // no direction: zero load
	const btVector3 w = Wv / V;

	// static part: F_N at r_cp = e u_up (section 3 vector form)
	const StaticPlateLoad st = staticPlateLoad(Wv, s.R_WP, g, air_density, m_p.cn90);
	out.F_W = st.F_W;
	out.M_W = st.M_W;

	// rotation part (section 5): the spin that tumbles the plate, normal to the wind
	btVector3 omega_r = s.w_WP - s.w_WP.dot(w) * w;
	if (m_p.qs3d_spin_axis == Qs3dSpinAxis::Spanwise)
	{
		// spanwise axis a = w x n / |w x n|; exactly broadside every in-plane axis tumbles
		const btVector3 wn = w.cross(s.R_WP.getColumn(1));
		const double wnl = wn.length();
		if (wnl > 1e-12)
		{
			const btVector3 a = wn / wnl;
			omega_r = s.w_WP.dot(a) * a;
		}
	}
	// a remainder at rounding level of |omega| is no spin (sgn(omega) would jump on noise)
	double wr = omega_r.length();
	if (wr <= 1e-12 * s.w_WP.length()) wr = 0;
	const double omegaStar = wr * g.length / std::max(V, kOmegaStarSpeedFloor);
	const RotatingValues r = m_p.rotating.meansAt(omegaStar);
	const double qA = 0.5 * air_density * V * V * g.area();
	out.F_W += (qA * (r.cd_mean - m_cbarDs)) * w;
	if (wr > 0)
	{
		// Magnus-sense mean lift along w x omega_r_hat, mean moment along omega_r_hat
		const btVector3 h = omega_r / wr;
		out.F_W += (qA * r.cl_mean) * w.cross(h);
		out.M_W += (qA * g.length * r.cm_mean) * h;
	}
	return out;
}

}  // namespace wb
