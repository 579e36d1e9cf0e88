// windborne fluid: direct-forcing immersed boundaries (see ibm.h and docs/models/ibm.md).
#include "windborne/fluid/ibm.h"

#include "ibm_detail.h"

#include "windborne/fluid/io.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace wb::fluid {

namespace {

// 1D kernel weights of the nodes around s (s = position in node units): first index and weights
struct Weights1d
{
	int first = 0;
	int count = 1;
	double w[5] = {1.0, 0.0, 0.0, 0.0, 0.0};
};

Weights1d weights1d(DeltaKernel kernel, double s, double support)
{
	Weights1d out;
	out.first = static_cast<int>(std::ceil(s - support));
	const int last = static_cast<int>(std::floor(s + support));
	out.count = std::min(5, last - out.first + 1);
	for (int i = 0; i < out.count; ++i)
		out.w[i] = deltaKernel1d(kernel, s - (out.first + i));
	return out;
}

// Walks the kernel stencil of the unknowns of v around x (m): visit(weight, flat index) for every
// node, weight = scale w_x w_y w_z (the product in that order; scale 1 is exact).
template <class Visit>
void visitStencil(DeltaKernel kernel, int dim, const Eigen::Vector3d& h, const ComponentView& v,
	const Eigen::Vector3d& x, double scale, Visit visit)
{
	const double support = kernelSupport(kernel);
	Weights1d w[3];
	for (int d = 0; d < 3; ++d)
		if (d < dim)
			w[d] = weights1d(kernel, (x[d] - v.x0[d]) / h[d], support);
	for (int a = 0; a < w[0].count; ++a)
	{
		int i = w[0].first + a;
		if (!detail::mapIndex(i, v.lo[0], v.hi[0], v.periodic[0]))
			continue;
		for (int b = 0; b < w[1].count; ++b)
		{
			int j = w[1].first + b;
			if (!detail::mapIndex(j, v.lo[1], v.hi[1], v.periodic[1]))
				continue;
			const double wab = scale * w[0].w[a] * w[1].w[b];
			for (int e = 0; e < w[2].count; ++e)
			{
				int k = dim == 3 ? w[2].first + e : v.lo[2];
				if (dim == 3 && !detail::mapIndex(k, v.lo[2], v.hi[2], v.periodic[2]))
					continue;
				visit(wab * w[2].w[e], i * v.stride[0] + j * v.stride[1] + k * v.stride[2]);
			}
		}
	}
}

}  // namespace

double deltaKernel1d(DeltaKernel kernel, double r)
{
	const double a = std::fabs(r);
	switch (kernel)
	{
	case DeltaKernel::Roma3:
		// Roma, Peskin & Berger (1999) Eq. 3.8
		if (a <= 0.5)
			return (1.0 + std::sqrt(1.0 - 3.0 * a * a)) / 3.0;
		if (a <= 1.5)
			return (5.0 - 3.0 * a - std::sqrt(std::max(0.0, 1.0 - 3.0 * (1.0 - a) * (1.0 - a)))) / 6.0;
		return 0.0;
	case DeltaKernel::Peskin4:
		// Peskin (2002) Eq. 6.27
		if (a < 1.0)
			return (3.0 - 2.0 * a + std::sqrt(1.0 + 4.0 * a - 4.0 * a * a)) / 8.0;
		if (a < 2.0)
			return (5.0 - 2.0 * a - std::sqrt(std::max(0.0, -7.0 + 12.0 * a - 4.0 * a * a))) / 8.0;
		return 0.0;
	case DeltaKernel::Hat2:
		// linear interpolation weights (Peskin 2002 Sect. 6, the 2-point kernel)
		return a < 1.0 ? 1.0 - a : 0.0;
	}
	return 0.0;
}

double kernelSupport(DeltaKernel kernel)
{
	switch (kernel)
	{
	case DeltaKernel::Roma3: return 1.5;
	case DeltaKernel::Peskin4: return 2.0;
	case DeltaKernel::Hat2: return 1.0;
	}
	return 2.0;
}

ImmersedBoundary::ImmersedBoundary(int dim, const Eigen::Vector3d& h, const Eigen::Vector3d& lower,
                                   const Eigen::Vector3d& upper, const std::array<bool, 3>& periodic,
                                   const IbmParams& params)
    : m_dim(dim), m_h(h), m_lower(lower), m_upper(upper), m_periodic(periodic), m_params(params)
{
	std::ostringstream os;
	if (dim != 2 && dim != 3)
	{
		os << "dim = " << dim << " is out of range: must be 2 or 3";
		detail::inputError(os.str());
	}
	for (int d = 0; d < dim; ++d)
	{
		if (!std::isfinite(h[d]) || h[d] <= 0.0)
		{
			os << "cell size h[" << d << "] = " << h[d] << " m is out of range: must be > 0 m";
			detail::inputError(os.str());
		}
		if (!(upper[d] > lower[d]))
		{
			os << "domain extent upper[" << d << "] - lower[" << d << "] = " << upper[d] - lower[d]
			   << " m is out of range: must be > 0 m";
			detail::inputError(os.str());
		}
	}
	if (params.iterations < 1 || params.iterations > 20)
	{
		os << "IBM iterations = " << params.iterations << " is out of range: must be 1..20";
		detail::inputError(os.str());
	}
	if (!std::isfinite(params.density) || params.density <= 0.0)
	{
		os << "fluid density = " << params.density << " kg/m^3 is out of range: must be > 0 kg/m^3";
		detail::inputError(os.str());
	}
	if (!(params.spacingFactor >= 0.5 && params.spacingFactor <= 2.0))
	{
		os << "IBM marker spacingFactor = " << params.spacingFactor << " is out of range: must be 0.5..2";
		detail::inputError(os.str());
	}
	// the shell thickness h of Delta V_l = A_l h is the (geometric) mean cell size
	m_shell = dim == 2 ? std::sqrt(h.x() * h.y()) : std::cbrt(h.x() * h.y() * h.z());
	m_spacing = params.spacingFactor * m_shell;
}

ImmersedBoundary::Body& ImmersedBoundary::body(int id)
{
	auto it = m_bodies.find(id);
	if (it == m_bodies.end())
	{
		std::ostringstream os;
		os << "body id = " << id << " is not a body of this immersed boundary";
		detail::inputError(os.str());
	}
	return it->second;
}

const ImmersedBoundary::Body& ImmersedBoundary::body(int id) const
{
	return const_cast<ImmersedBoundary*>(this)->body(id);
}

void ImmersedBoundary::checkInside(const Body& b, const RigidState& s) const
{
	const char* axis = "xyz";
	for (int d = 0; d < 3; ++d)
	{
		const double vals[] = {s.p_GB[d], s.v_WB[d], s.w_WB[d]};
		for (double v : vals)
			if (!std::isfinite(v))
			{
				std::ostringstream os;
				os << "body '" << b.def.name << "' state has a non-finite component along " << axis[d]
				   << ": must be finite";
				detail::inputError(os.str());
			}
	}
	if (!s.R_WB.allFinite() || (s.R_WB.transpose() * s.R_WB - Eigen::Matrix3d::Identity()).norm() > 1e-9 ||
	    s.R_WB.determinant() < 0.0)
		detail::inputError("body '" + b.def.name + "' R_WB is not a rotation matrix: must be orthonormal with det +1");
	if (m_dim == 2)
	{
		if (std::fabs(s.R_WB(2, 2) - 1.0) > 1e-12 || s.w_WB.x() != 0.0 || s.w_WB.y() != 0.0 || s.v_WB.z() != 0.0)
			detail::inputError("body '" + b.def.name +
			                   "' moves out of the XY plane: in 2D R_WB must be a rotation about +Z, "
			                   "w_WB = (0, 0, w) and v_WB.z = 0");
	}
	for (const Marker& m : b.markers)
	{
		const Eigen::Vector3d x = s.p_GB + s.R_WB * m.r_B;
		for (int d = 0; d < m_dim; ++d)
		{
			if (m_periodic[d])
				continue;
			if (x[d] < m_lower[d] || x[d] > m_upper[d])
			{
				std::ostringstream os;
				os << "body '" << b.def.name << "' has a marker at " << axis[d] << " = " << x[d]
				   << " m outside the domain: must lie in [" << m_lower[d] << ", " << m_upper[d] << "] m";
				detail::inputError(os.str());
			}
		}
	}
}

int ImmersedBoundary::addBody(const BodyDef& def)
{
	Body b;
	b.def = def;
	b.markers = generateMarkers(def.shape, m_dim, m_spacing, m_shell);
	b.volume = shapeVolume(def.shape, m_dim);
	b.unitInertia_B = shapeUnitInertia(def.shape, m_dim);
	checkInside(b, def.state);
	checkInternalFluid(def);
	b.state = def.state;
	b.stateTime = m_stepTime;
	b.lastUpdateTime = m_stepTime;
	startInternalFluid(b);
	const int id = m_nextId++;
	m_bodies.emplace(id, std::move(b));
	return id;
}

void ImmersedBoundary::updateBody(int id, const RigidState& state)
{
	Body& b = body(id);
	if (b.intAwaiting)
		detail::inputError("updateBody: body '" + b.def.name +
		                   "' (InternalFluid::Integrated) still awaits the internal-fluid sample of the last step: "
		                   "call sampleInternalFluid before updateBody");
	checkInside(b, state);
	// the velocity jump since the last update, for the internal-fluid term of the next step
	auto unitL = [&b](const RigidState& s)
	{ return Eigen::Vector3d(s.R_WB * b.unitInertia_B * s.R_WB.transpose() * s.w_WB); };
	b.pendingDv += state.v_WB - b.state.v_WB;
	b.pendingDl += unitL(state) - unitL(b.state);
	b.pendingSpan = m_stepTime - b.lastUpdateTime;
	b.lastUpdateTime = m_stepTime;
	b.state = state;
	b.stateTime = m_stepTime;
}

void ImmersedBoundary::removeBody(int id)
{
	body(id);
	m_bodies.erase(id);
}

bool ImmersedBoundary::hasBody(int id) const
{
	return m_bodies.count(id) != 0;
}

std::vector<int> ImmersedBoundary::bodyIds() const
{
	std::vector<int> ids;
	for (const auto& kv : m_bodies)
		ids.push_back(kv.first);
	return ids;
}

const RigidState& ImmersedBoundary::state(int id) const { return body(id).state; }
const ShapeDef& ImmersedBoundary::shape(int id) const { return body(id).def.shape; }
const std::string& ImmersedBoundary::name(int id) const { return body(id).def.name; }
const std::vector<Marker>& ImmersedBoundary::markers(int id) const { return body(id).markers; }
const BodyLoads& ImmersedBoundary::loads(int id) const
{
	const Body& b = body(id);
	if (b.intAwaiting)
		detail::inputError("loads: body '" + b.def.name +
		                   "' (InternalFluid::Integrated) has no internal-fluid load yet for the last step: "
		                   "call sampleInternalFluid with the field at the end of the step first");
	return b.loads;
}

std::vector<Eigen::Vector3d> ImmersedBoundary::markerPositions(int id) const
{
	const Body& b = body(id);
	std::vector<Eigen::Vector3d> out;
	out.reserve(b.markers.size());
	for (const Marker& m : b.markers)
		out.push_back(b.state.p_GB + b.state.R_WB * m.r_B);
	return out;
}

double ImmersedBoundary::interpolateComponent(const ComponentView& v, int c, const Eigen::Vector3d& x) const
{
	double sum = 0.0;
	visitStencil(m_params.kernel, m_dim, m_h, v, x, 1.0, [&](double w, long q) { sum += w * v.data[q]; });
	return sum;
}

void ImmersedBoundary::spreadComponent(const ComponentView& v, int c, const Eigen::Vector3d& x, double value) const
{
	visitStencil(m_params.kernel, m_dim, m_h, v, x, value, [&](double w, long q) { v.data[q] += w; });
}

Eigen::Vector3d ImmersedBoundary::interpolate(const std::array<ComponentView, 3>& comps,
                                              const Eigen::Vector3d& x_G) const
{
	Eigen::Vector3d u = Eigen::Vector3d::Zero();
	for (int c = 0; c < m_dim; ++c)
		u[c] = interpolateComponent(comps[c], c, x_G);
	return u;
}

namespace {
// the part of a marker's velocity defect d its wall imposes: all of it (no-slip), or its
// component along the marker's world-frame normal n_W (slip)
Eigen::Vector3d imposedDefect(WallCondition wall, const Eigen::Vector3d& n_W, const Eigen::Vector3d& d)
{
	return wall == WallCondition::Slip ? Eigen::Vector3d(n_W * n_W.dot(d)) : d;
}
}  // namespace

void ImmersedBoundary::beginStep(double t, double dt)
{
	if (!std::isfinite(dt) || dt <= 0.0)
	{
		std::ostringstream os;
		os << "IBM step dt = " << dt << " s is out of range: must be > 0 s";
		detail::inputError(os.str());
	}
	for (const auto& kv : m_bodies)
		if (kv.second.intAwaiting)
			detail::inputError("beginStep: body '" + kv.second.def.name +
			                   "' (InternalFluid::Integrated) was not given the internal-fluid sample of the previous "
			                   "step: call sampleInternalFluid after every step (attachToSolver's post-step hook does)");
	m_stepTime = t;
	m_stepDt = dt;
	m_inStep = true;
	for (auto& kv : m_bodies)
	{
		kv.second.impulse_W.setZero();
		kv.second.angImpulse_W.setZero();
	}
}

void ImmersedBoundary::force(const std::array<ComponentView, 3>& comps, double tStage, const Eigen::Vector3d& V_WG,
                             const Eigen::Vector3d& V_mean_WG)
{
	if (!m_inStep)
		detail::inputError("ImmersedBoundary::force called outside beginStep()/endStep()");
	// 1/(h_x h_y h_z): the delta's normalisation in the spreading
	const double invCell = m_dim == 2 ? 1.0 / (m_h.x() * m_h.y()) : 1.0 / m_h.prod();
	for (auto& kv : m_bodies)
	{
		Body& b = kv.second;
		// the body at the stage time (constant velocities within the step)
		const RigidState s = advanceRigid(b.state, V_mean_WG, tStage - m_stepTime);
		const std::size_t n = b.markers.size();
		std::vector<Eigen::Vector3d> x(n), ub(n), du(n), nrm(n);
		const Eigen::Vector3d vRel = s.v_WB - V_WG;
		const WallCondition wall = b.def.shape.wall;
		for (std::size_t l = 0; l < n; ++l)
		{
			const Eigen::Vector3d r = s.R_WB * b.markers[l].r_B;
			x[l] = s.p_GB + r;
			ub[l] = vRel + s.w_WB.cross(r);
			if (m_dim == 2)
				ub[l].z() = 0.0;
			nrm[l] = s.R_WB * b.markers[l].n_B;
		}
		double slipFirst = 0.0;
		for (int it = 0; it < m_params.iterations; ++it)
		{
			// interpolate the defect at every marker, then spread it (multidirect forcing)
			double slipMax = 0.0;
#pragma omp parallel for reduction(max : slipMax) schedule(static)
			for (long l = 0; l < static_cast<long>(n); ++l)
			{
				du[l] = imposedDefect(wall, nrm[l], ub[l] - interpolate(comps, x[l]));
				slipMax = std::max(slipMax, du[l].norm());
			}
			if (it == 0)
				slipFirst = slipMax;
#pragma omp parallel for schedule(static, 1)
			for (int c = 0; c < m_dim; ++c)
				for (std::size_t l = 0; l < n; ++l)
					spreadComponent(comps[c], c, x[l], du[l][c] * b.markers[l].volume * invCell);
			for (std::size_t l = 0; l < n; ++l)
			{
				const Eigen::Vector3d j = du[l] * b.markers[l].volume;
				b.impulse_W += j;
				b.angImpulse_W += (x[l] - s.p_GB).cross(j);
			}
		}
		double slipLast = 0.0;
		for (std::size_t l = 0; l < n; ++l)
			slipLast = std::max(slipLast, imposedDefect(wall, nrm[l], ub[l] - interpolate(comps, x[l])).norm());
		b.loads.slipBefore = slipFirst;
		b.loads.slipAfter = slipLast;
	}
}

void ImmersedBoundary::endStep(const Eigen::Vector3d& V_mean_WG)
{
	if (!m_inStep)
		detail::inputError("ImmersedBoundary::endStep called without beginStep()");
	const double rho = m_params.density;
	for (auto& kv : m_bodies)
	{
		Body& b = kv.second;
		BodyLoads& L = b.loads;
		// Uhlmann (2005) Eq. 32/33: the force on the body is minus the momentum the forcing put in
		L.F_forcing_W = -rho * b.impulse_W / m_stepDt;
		L.M_forcing_W = -rho * b.angImpulse_W / m_stepDt;
		if (m_dim == 2)
		{
			L.F_forcing_W.z() = 0.0;
			L.M_forcing_W.x() = L.M_forcing_W.y() = 0.0;
		}
		// internal (rigidly moving) fluid: rho V dv/dt and rho d(I w)/dt, from the last update;
		// an Integrated body's internal part waits for the end-of-step field (sampleInternalFluid)
		L.F_internal_W.setZero();
		L.M_internal_W.setZero();
		if (b.def.internal == InternalFluid::Rigid &&
		    (b.pendingDv.squaredNorm() > 0.0 || b.pendingDl.squaredNorm() > 0.0))
		{
			// backward difference over the time since the previous update (the step itself when
			// two updates came at the same time)
			const double span = b.pendingSpan > 0.0 ? b.pendingSpan : m_stepDt;
			L.F_internal_W = rho * b.volume * b.pendingDv / span;
			L.M_internal_W = rho * b.pendingDl / span;
			if (m_dim == 2)
			{
				L.F_internal_W.z() = 0.0;
				L.M_internal_W.x() = L.M_internal_W.y() = 0.0;
			}
		}
		L.F_W = L.F_forcing_W + L.F_internal_W;
		L.M_W = L.M_forcing_W + L.M_internal_W;
		// the acceleration is counted once: later steps without an update see none
		b.pendingDv.setZero();
		b.pendingDl.setZero();
		b.pendingSpan = 0.0;
		b.state = advanceRigid(b.state, V_mean_WG, m_stepDt);
		b.stateTime = m_stepTime + m_stepDt;
		if (b.def.internal == InternalFluid::Integrated)
			b.intAwaiting = true;
		else
		{
			L.P_internal_W = rho * b.volume * b.state.v_WB;
			L.L_internal_W = rho * b.state.R_WB * b.unitInertia_B * b.state.R_WB.transpose() * b.state.w_WB;
		}
	}
	m_stepTime += m_stepDt;
	m_inStep = false;
}

double ImmersedBoundary::slip(int id, const std::array<ComponentView, 3>& comps, const Eigen::Vector3d& V_WG) const
{
	const Body& b = body(id);
	double worst = 0.0;
	for (const Marker& m : b.markers)
	{
		const Eigen::Vector3d r = b.state.R_WB * m.r_B;
		Eigen::Vector3d ub = b.state.v_WB - V_WG + b.state.w_WB.cross(r);
		if (m_dim == 2)
			ub.z() = 0.0;
		const Eigen::Vector3d d = ub - interpolate(comps, b.state.p_GB + r);
		worst = std::max(worst, imposedDefect(b.def.shape.wall, b.state.R_WB * m.n_B, d).norm());
	}
	return worst;
}

namespace {
void putState(std::vector<double>& out, const RigidState& s)
{
	for (int i = 0; i < 3; ++i)
		out.push_back(s.p_GB[i]);
	for (int i = 0; i < 9; ++i)
		out.push_back(s.R_WB.data()[i]);
	for (int i = 0; i < 3; ++i)
		out.push_back(s.v_WB[i]);
	for (int i = 0; i < 3; ++i)
		out.push_back(s.w_WB[i]);
}
RigidState getState(const std::vector<double>& in, std::size_t& k)
{
	RigidState s;
	for (int i = 0; i < 3; ++i)
		s.p_GB[i] = in.at(k++);
	for (int i = 0; i < 9; ++i)
		s.R_WB.data()[i] = in.at(k++);
	for (int i = 0; i < 3; ++i)
		s.v_WB[i] = in.at(k++);
	for (int i = 0; i < 3; ++i)
		s.w_WB[i] = in.at(k++);
	return s;
}
void putVec(std::vector<double>& out, const Eigen::Vector3d& v)
{
	out.insert(out.end(), v.data(), v.data() + 3);
}
Eigen::Vector3d getVec(const std::vector<double>& in, std::size_t& k)
{
	Eigen::Vector3d v;
	for (int i = 0; i < 3; ++i)
		v[i] = in.at(k++);
	return v;
}
const double kInternalSectionVersion = 1.0;
bool sameShape(const ShapeDef& a, const ShapeDef& b)
{
	return a.kind == b.kind && a.size == b.size && a.radius == b.radius && a.retraction == b.retraction &&
	       a.wall == b.wall;
}
}  // namespace

std::vector<double> ImmersedBoundary::saveState() const
{
	std::vector<double> out;
	out.push_back(m_stepTime);
	out.push_back(static_cast<double>(m_nextId));
	out.push_back(static_cast<double>(m_bodies.size()));
	for (const auto& kv : m_bodies)
	{
		const Body& b = kv.second;
		out.push_back(kv.first);
		out.push_back(static_cast<double>(b.def.shape.kind));
		putVec(out, b.def.shape.size);
		out.push_back(b.def.shape.radius);
		out.push_back(b.def.shape.retraction);
		out.push_back(b.def.shape.wall == WallCondition::Slip ? 1.0 : 0.0);
		putState(out, b.state);
		out.push_back(b.stateTime);
		putVec(out, b.pendingDv);
		putVec(out, b.pendingDl);
		out.push_back(b.pendingSpan);
		out.push_back(b.lastUpdateTime);
		putVec(out, b.loads.F_W);
		putVec(out, b.loads.M_W);
		putVec(out, b.loads.F_forcing_W);
		putVec(out, b.loads.M_forcing_W);
		putVec(out, b.loads.F_internal_W);
		putVec(out, b.loads.M_internal_W);
		out.push_back(b.loads.slipBefore);
		out.push_back(b.loads.slipAfter);
	}
	// internal-fluid section (version 1), after the bodies so that blobs without it still load
	out.push_back(kInternalSectionVersion);
	out.push_back(m_stepDt);
	for (const auto& kv : m_bodies)
	{
		const Body& b = kv.second;
		out.push_back(b.def.internal == InternalFluid::Integrated ? 1.0 : 0.0);
		putVec(out, b.intP);
		putVec(out, b.intL);
		putVec(out, b.intVolume);
		out.push_back(b.intTime);
		out.push_back(b.intFromField ? 1.0 : 0.0);
		out.push_back(b.intAwaiting ? 1.0 : 0.0);
		putVec(out, b.loads.P_internal_W);
		putVec(out, b.loads.L_internal_W);
	}
	return out;
}

void ImmersedBoundary::loadState(const std::vector<double>& in)
{
	std::size_t k = 0;
	std::map<int, Body> bodies;
	m_stepTime = in.at(k++);
	const int nextId = static_cast<int>(in.at(k++));
	const std::size_t n = static_cast<std::size_t>(in.at(k++));
	for (std::size_t q = 0; q < n; ++q)
	{
		const int id = static_cast<int>(in.at(k++));
		Body b;
		auto old = m_bodies.find(id);
		b.def.name = old != m_bodies.end() ? old->second.def.name : "body" + std::to_string(id);
		b.def.shape.kind = static_cast<ShapeKind>(static_cast<int>(in.at(k++)));
		b.def.shape.size = getVec(in, k);
		b.def.shape.radius = in.at(k++);
		b.def.shape.retraction = in.at(k++);
		b.def.shape.wall = in.at(k++) != 0.0 ? WallCondition::Slip : WallCondition::NoSlip;
		b.state = getState(in, k);
		b.def.state = b.state;
		b.stateTime = in.at(k++);
		b.pendingDv = getVec(in, k);
		b.pendingDl = getVec(in, k);
		b.pendingSpan = in.at(k++);
		b.lastUpdateTime = in.at(k++);
		b.loads.F_W = getVec(in, k);
		b.loads.M_W = getVec(in, k);
		b.loads.F_forcing_W = getVec(in, k);
		b.loads.M_forcing_W = getVec(in, k);
		b.loads.F_internal_W = getVec(in, k);
		b.loads.M_internal_W = getVec(in, k);
		b.loads.slipBefore = in.at(k++);
		b.loads.slipAfter = in.at(k++);
		if (old != m_bodies.end() && sameShape(old->second.def.shape, b.def.shape))
		{
			// the same body: its markers depend only on the shape and the grid
			b.markers = old->second.markers;
			b.volume = old->second.volume;
			b.unitInertia_B = old->second.unitInertia_B;
		}
		else
		{
			b.markers = generateMarkers(b.def.shape, m_dim, m_spacing, m_shell);
			b.volume = shapeVolume(b.def.shape, m_dim);
			b.unitInertia_B = shapeUnitInertia(b.def.shape, m_dim);
		}
		bodies.emplace(id, std::move(b));
	}
	double stepDt = m_stepDt;
	if (k < in.size())
	{
		if (in.at(k++) != kInternalSectionVersion)
			detail::inputError("IBM checkpoint data has an internal-fluid section of version " +
			                   std::to_string(in.at(k - 1)) + ": expected 1");
		stepDt = in.at(k++);
		for (auto& kv : bodies)
		{
			Body& b = kv.second;
			b.def.internal = in.at(k++) != 0.0 ? InternalFluid::Integrated : InternalFluid::Rigid;
			b.intP = getVec(in, k);
			b.intL = getVec(in, k);
			b.intVolume = getVec(in, k);
			b.intTime = in.at(k++);
			b.intFromField = in.at(k++) != 0.0;
			b.intAwaiting = in.at(k++) != 0.0;
			b.loads.P_internal_W = getVec(in, k);
			b.loads.L_internal_W = getVec(in, k);
			checkInternalFluid(b.def);
		}
	}
	if (k != in.size())
		detail::inputError("IBM checkpoint data has " + std::to_string(in.size()) + " values: expected " +
		                   std::to_string(k));
	m_bodies = std::move(bodies);
	m_nextId = nextId;
	m_stepDt = stepDt;
	m_inStep = false;
}

void ImmersedBoundary::writeVtk(const std::string& path, const Eigen::Vector3d& offset_W) const
{
	std::ostringstream os;
	os.precision(12);
	std::size_t n = 0;
	for (const auto& kv : m_bodies)
		n += kv.second.markers.size();
	os << "# vtk DataFile Version 3.0\nwindborne immersed-body markers\nASCII\nDATASET POLYDATA\n";
	os << "POINTS " << n << " double\n";
	for (const auto& kv : m_bodies)
		for (const Marker& m : kv.second.markers)
		{
			const Eigen::Vector3d x = kv.second.state.p_GB + kv.second.state.R_WB * m.r_B + offset_W;
			os << x.x() << " " << x.y() << " " << x.z() << "\n";
		}
	os << "VERTICES " << n << " " << 2 * n << "\n";
	for (std::size_t l = 0; l < n; ++l)
		os << "1 " << l << "\n";
	os << "POINT_DATA " << n << "\nSCALARS body int 1\nLOOKUP_TABLE default\n";
	for (const auto& kv : m_bodies)
		for (std::size_t l = 0; l < kv.second.markers.size(); ++l)
			os << kv.first << "\n";
	os << "VECTORS velocity double\n";
	for (const auto& kv : m_bodies)
		for (const Marker& m : kv.second.markers)
		{
			const RigidState& st = kv.second.state;
			const Eigen::Vector3d v = st.v_WB + st.w_WB.cross(st.R_WB * m.r_B);
			os << v.x() << " " << v.y() << " " << v.z() << "\n";
		}
	writeFileAtomically(path, os.str());
}

std::array<ComponentView, 3> componentViews(Solver& solver)
{
	const Grid& g = solver.grid();
	Field* fields[3] = {&solver.u(), &solver.v(), &solver.w()};
	const int n[3] = {g.nx, g.ny, g.nz};
	const double h[3] = {g.dx, g.dy, g.dz};
	const double o[3] = {g.origin_F.x(), g.origin_F.y(), g.origin_F.z()};
	const auto& bc = solver.def().bc;
	std::array<ComponentView, 3> views;
	for (int c = 0; c < g.dim; ++c)
	{
		ComponentView& v = views[c];
		v.data = &(*fields[c])(0, 0, 0);
		v.stride = {1, static_cast<long>(g.sy), static_cast<long>(g.sz)};
		for (int d = 0; d < 3; ++d)
		{
			if (d >= g.dim)
			{
				v.lo[d] = 0;
				v.hi[d] = 1;
				v.periodic[d] = false;
				v.x0[d] = o[d] + 0.5 * h[d];
				continue;
			}
			v.periodic[d] = bc[2 * d].type == BcType::Periodic;
			// boundary-normal faces of a non-periodic axis hold boundary values
			v.lo[d] = (d == c && !v.periodic[d]) ? 1 : 0;
			v.hi[d] = n[d];
			v.x0[d] = o[d] + (d == c ? 0.0 : 0.5) * h[d];
		}
	}
	return views;
}

ImmersedBoundary makeImmersedBoundary(const Solver& solver, IbmParams params)
{
	const Grid& g = solver.grid();
	params.density = solver.def().rho;
	const auto& bc = solver.def().bc;
	std::array<bool, 3> periodic = {bc[0].type == BcType::Periodic, bc[2].type == BcType::Periodic,
	                                g.dim == 3 && bc[4].type == BcType::Periodic};
	const Eigen::Vector3d lower(g.origin_F.x(), g.origin_F.y(), g.origin_F.z());
	const Eigen::Vector3d size(g.lx, g.ly, g.lz);
	return ImmersedBoundary(g.dim, Eigen::Vector3d(g.dx, g.dy, g.dz), lower, lower + size, periodic, params);
}

ForcingFn attachToSolver(Solver& solver, ImmersedBoundary& ibm)
{
	ForcingFn fn = [&ibm](Solver& s, const StageInfo& st)
	{
		if (st.stage == 0 && st.pass == 0)
			ibm.beginStep(st.t0, st.dt);
		const Eigen::Vector3d V0 = s.frameMotion(st.t0).velocity_W;
		const Eigen::Vector3d V1 = s.frameMotion(st.t_end).velocity_W;
		// trapezoid mean of V over [t0, t_end]: exact for constant frame acceleration
		ibm.force(componentViews(s), st.t_end, V1, 0.5 * (V0 + V1));
		if (st.stage == 2 && st.pass == st.passes - 1)
			ibm.endStep(0.5 * (V0 + V1));
	};
	solver.setForcing(fn);
	// the internal fluid of Integrated bodies, from the final field of every step
	solver.setPostStep([&ibm](Solver& s) { sampleInternalFluid(s, ibm); });
	CheckpointHook hook;
	hook.name = "ibm";
	hook.save = [&ibm, &solver]()
	{
		// automatic checkpoints come before the post-step hook: take the step's sample now (the
		// same value the hook would take, which then has nothing left to do)
		if (ibm.internalFluidAwaitingSample())
			sampleInternalFluid(solver, ibm);
		const std::vector<double> d = ibm.saveState();
		return std::string(reinterpret_cast<const char*>(d.data()), d.size() * sizeof(double));
	};
	hook.load = [&ibm](const std::string& bytes)
	{
		if (bytes.size() % sizeof(double) != 0)
			throw InputError("IBM checkpoint blob has " + std::to_string(bytes.size()) +
			                 " bytes: must be a multiple of 8");
		std::vector<double> d(bytes.size() / sizeof(double));
		std::memcpy(d.data(), bytes.data(), bytes.size());
		ibm.loadState(d);
	};
	solver.addCheckpointHook(hook);
	// start values of the bodies already added: the current field
	sampleInternalFluid(solver, ibm);
	return fn;
}

double projectedSlip(Solver& solver, const ImmersedBoundary& ibm, int id)
{
	return ibm.slip(id, componentViews(solver), solver.frameVelocity_W());
}

}  // namespace wb::fluid
