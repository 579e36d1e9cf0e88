#include "windborne/qs3d_model.h"

#include <algorithm>
#include <cmath>

#include "static_load3d.h"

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
	const btVector3 w = Wv * (1.0 / V);
	const double qA = 0.5 * air_density * V * V * g.area();

	// static part: F_N at r_cp = e u_up (the vector form of docs/models/static-coefficients.md)
	detail::StaticLoad3d st;
	detail::staticLoad3d(Wv, V, s.R_WP, g, qA, m_p.cn90, st);
	out.F_W = st.F_W;
	out.M_W = st.M_W;

	// rotation part (docs/models/qs3d.md): the spin that tumbles the plate, omega_r with |omega_r| = wr and
	// direction h; a remainder at rounding level of |omega| is no spin (sgn would jump on noise)
	const double w2 = s.w_WP.length2();
	double wr = 0;
	btVector3 h(0, 0, 0);
	if (m_p.qs3d_spin_axis == Qs3dSpinAxis::Spanwise && !st.broadside)
	{
		// spanwise axis a = w x n / |w x n|
		const double wa = s.w_WP.dot(st.span_axis);
		if (wa * wa > 1e-24 * w2)
		{
			wr = std::fabs(wa);
			h = (wa > 0) ? st.span_axis : -st.span_axis;
		}
	}
	else
	{
		// spin not about the wind axis (also Spanwise exactly broadside: every in-plane axis tumbles)
		const btVector3 omega_r = s.w_WP - s.w_WP.dot(w) * w;
		const double r2 = omega_r.length2();
		if (r2 > 1e-24 * w2)
		{
			wr = std::sqrt(r2);
			h = omega_r * (1.0 / wr);
		}
	}
	const double omegaStar = wr * g.length / std::max(V, kOmegaStarSpeedFloor);
	const RotatingValues r = m_p.rotating.meansAt(omegaStar);
	out.F_W += (qA * (r.cd_mean - m_cbarDs)) * w;
	if (wr > 0)
	{
		// Magnus-sense mean lift along w x omega_r_hat, mean moment along omega_r_hat
		out.F_W += (qA * r.cl_mean) * w.cross(h);
		out.M_W += (qA * g.length * r.cm_mean) * h;
	}
	return out;
}

}  // namespace wb
