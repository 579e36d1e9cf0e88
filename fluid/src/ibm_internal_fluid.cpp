// windborne fluid: the internal-fluid term of immersed bodies (InternalFluid::Integrated): volume-
// fraction integrals of the velocity over a body and their bookkeeping between steps (see ibm.h,
// volume_fraction.h and docs/models/ibm.md section 4).
#include "windborne/fluid/ibm.h"

#include "ibm_detail.h"

#include <cmath>
#include <sstream>

namespace wb::fluid {

void ImmersedBoundary::checkInternalFluid(const BodyDef& def) const
{
	if (def.internal != InternalFluid::Integrated)
		return;
	const ShapeDef& s = def.shape;
	if (s.kind == ShapeKind::Plate && s.size.y() < m_spacing)
	{
		// a sheet's markers enclose nothing, and a slab thinner than a cell hides between the
		// corners of the fraction formula
		std::ostringstream os;
		os << "body '" << def.name << "': InternalFluid::Integrated needs a closed body, but plate thickness size.y = "
		   << s.size.y() << " m is below the marker spacing " << m_spacing
		   << " m (a zero-thickness sheet): must be >= " << m_spacing << " m, or use InternalFluid::Rigid";
		detail::inputError(os.str());
	}
}

std::array<ComponentView, 3> ImmersedBoundary::lattices() const
{
	// the node layout of componentViews() for a grid of this box (no data)
	std::array<ComponentView, 3> views;
	for (int c = 0; c < m_dim; ++c)
	{
		ComponentView& v = views[c];
		for (int d = 0; d < 3; ++d)
		{
			if (d >= m_dim)
			{
				v.lo[d] = 0;
				v.hi[d] = 1;
				v.x0[d] = m_lower[d];
				continue;
			}
			const int n = static_cast<int>(std::lround((m_upper[d] - m_lower[d]) / m_h[d]));
			v.periodic[d] = m_periodic[d];
			v.lo[d] = (d == c && !m_periodic[d]) ? 1 : 0;
			v.hi[d] = n;
			v.x0[d] = m_lower[d] + (d == c ? 0.0 : 0.5) * m_h[d];
		}
	}
	return views;
}

void ImmersedBoundary::startInternalFluid(Body& b) const
{
	// the discrete integral of the body's own rigid motion, until a field is sampled
	b.intAwaiting = false;
	b.intFromField = false;
	b.intTime = m_stepTime;
	if (b.def.internal != InternalFluid::Integrated)
		return;
	const BodyIntegrals I = integrateRigidMotion(b.def.shape, m_dim, b.state.p_GB, b.state.R_WB, lattices(), m_h,
	                                             b.state.v_WB, b.state.w_WB, m_params.fractionRefinement);
	b.intP = I.momentum;
	b.intL = I.angularMomentum;
	b.intVolume = I.volume;
}

BodyIntegrals ImmersedBoundary::integrateOverBody(int id, const std::array<ComponentView, 3>& comps,
                                                  const Eigen::Vector3d& V_WG) const
{
	const Body& b = body(id);
	return wb::fluid::integrateOverBody(b.def.shape, m_dim, b.state.p_GB, b.state.R_WB, comps, m_h, V_WG,
	                                    m_params.fractionRefinement);
}

std::vector<VolumeFraction> ImmersedBoundary::volumeFractions(int id, const ComponentView& lattice) const
{
	const Body& b = body(id);
	return wb::fluid::volumeFractions(b.def.shape, m_dim, b.state.p_GB, b.state.R_WB, lattice, m_h,
	                                  m_params.fractionRefinement);
}

void ImmersedBoundary::sampleInternalFluid(const std::array<ComponentView, 3>& comps, const Eigen::Vector3d& V_WG)
{
	if (m_inStep)
		detail::inputError("ImmersedBoundary::sampleInternalFluid called inside a step: call it after the step");
	const double rho = m_params.density;
	for (auto& kv : m_bodies)
	{
		Body& b = kv.second;
		if (b.def.internal != InternalFluid::Integrated)
			continue;
		const BodyIntegrals I = integrateOverBody(kv.first, comps, V_WG);
		if (b.intAwaiting)
		{
			// the step's internal load: rho d/dt of the integrals over [t_start, t_end], and the
			// rate of angular momentum about the moving centroid (v_WB x P, zero for rigid
			// internal fluid)
			BodyLoads& L = b.loads;
			const Eigen::Vector3d Pmean = 0.5 * (b.intP + I.momentum);
			L.F_internal_W = rho * (I.momentum - b.intP) / m_stepDt;
			L.M_internal_W = rho * ((I.angularMomentum - b.intL) / m_stepDt + b.state.v_WB.cross(Pmean));
			if (m_dim == 2)
			{
				L.F_internal_W.z() = 0.0;
				L.M_internal_W.x() = L.M_internal_W.y() = 0.0;
			}
			L.F_W = L.F_forcing_W + L.F_internal_W;
			L.M_W = L.M_forcing_W + L.M_internal_W;
			L.P_internal_W = rho * I.momentum;
			L.L_internal_W = rho * I.angularMomentum;
			b.intAwaiting = false;
		}
		b.intP = I.momentum;
		b.intL = I.angularMomentum;
		b.intVolume = I.volume;
		b.intTime = m_stepTime;
		b.intFromField = true;
	}
}

bool ImmersedBoundary::internalFluidAwaitingSample() const
{
	for (const auto& kv : m_bodies)
		if (kv.second.intAwaiting)
			return true;
	return false;
}

InternalFluidState ImmersedBoundary::internalFluid(int id) const
{
	const Body& b = body(id);
	const double rho = m_params.density;
	InternalFluidState out;
	if (b.def.internal == InternalFluid::Integrated)
	{
		out.time = b.intTime;
		out.P_W = rho * b.intP;
		out.L_W = rho * b.intL;
		out.volume = b.intVolume;
		out.fromField = b.intFromField;
		return out;
	}
	out.time = b.stateTime;
	out.P_W = rho * b.volume * b.state.v_WB;
	out.L_W = rho * b.state.R_WB * b.unitInertia_B * b.state.R_WB.transpose() * b.state.w_WB;
	out.volume.setConstant(b.volume);
	return out;
}

ComponentView cellView(Solver& solver)
{
	const Grid& g = solver.grid();
	const auto& bc = solver.def().bc;
	ComponentView v;
	v.data = &solver.p()(0, 0, 0);
	v.stride = {1, static_cast<long>(g.sy), static_cast<long>(g.sz)};
	const int n[3] = {g.nx, g.ny, g.nz};
	const double h[3] = {g.dx, g.dy, g.dz};
	const double o[3] = {g.origin_F.x(), g.origin_F.y(), g.origin_F.z()};
	for (int d = 0; d < 3; ++d)
	{
		v.lo[d] = 0;
		v.hi[d] = d < g.dim ? n[d] : 1;
		v.periodic[d] = d < g.dim && bc[2 * d].type == BcType::Periodic;
		v.x0[d] = o[d] + 0.5 * h[d];
	}
	return v;
}

void sampleInternalFluid(Solver& solver, ImmersedBoundary& ibm)
{
	const Vec3 V = solver.frameVelocity_W();
	ibm.sampleInternalFluid(componentViews(solver), Eigen::Vector3d(V.x(), V.y(), V.z()));
}

}  // namespace wb::fluid
