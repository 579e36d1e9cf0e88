// windborne fluid: the staggered-grid incompressible solver (docs/fluid-design.md).
#include "windborne/fluid/solver.h"

#include "poisson.h"
#include "solver_impl.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace wb::fluid {

namespace {

constexpr double kViscousLimit = 0.4125;  // 1.65 / 4, CaNS's viscous bound for RK3

const char* faceName(int f)
{
	static const char* names[6] = {"XMin", "XMax", "YMin", "YMax", "ZMin", "ZMax"};
	return names[f];
}

}  // namespace

Solver::Solver(const SolverDef& def) : m_def(def), m_grid(def.grid), m_impl(std::make_unique<Impl>())
{
	const Grid& g = m_grid;
	auto bad = [](const std::string& s) { throw InputError(s); };
	auto num = [](double x) { std::ostringstream os; os << x; return os.str(); };
	if (!(std::isfinite(def.nu) && def.nu >= 0.0))
		bad("nu = " + num(def.nu) + " m^2/s is out of range: must be finite and >= 0");
	if (!(std::isfinite(def.rho) && def.rho > 0.0))
		bad("rho = " + num(def.rho) + " kg/m^3 is out of range: must be finite and > 0");
	if (!(std::isfinite(def.cfl_max) && def.cfl_max > 0.0 && def.cfl_max <= std::sqrt(3.0) + 1e-12))
		bad("cfl_max = " + num(def.cfl_max) + " is out of range: must be in (0, sqrt(3) = 1.732]");
	if (def.forcing_passes < 1 || def.forcing_passes > 5)
		bad("forcing_passes = " + std::to_string(def.forcing_passes) + " is out of range: must be in [1, 5]");
	if (!(std::isfinite(def.cfl) && def.cfl > 0.0 && def.cfl <= def.cfl_max))
		bad("cfl = " + num(def.cfl) + " is out of range: must be in (0, cfl_max = " + num(def.cfl_max) + "]");
	if (!(std::isfinite(def.viscous_number) && def.viscous_number > 0.0 && def.viscous_number <= kViscousLimit))
		bad("viscous_number = " + num(def.viscous_number) + " is out of range: must be in (0, 0.4125]");
	for (const Vec3* v : {&def.frame.velocity_W, &def.frame.acceleration_W, &def.frame_position_W})
		if (!v->allFinite())
			bad("frame: velocity_W, acceleration_W and frame_position_W must be finite (m/s, m/s^2, m); got ("
				+ num(v->x()) + ", " + num(v->y()) + ", " + num(v->z()) + ")");
	if (!(def.dt_max > 0.0))
		bad("dt_max = " + num(def.dt_max) + " s is out of range: must be > 0 s");
	if (def.threads < 0)
		bad("threads = " + std::to_string(def.threads) + " is out of range: must be >= 0 (0 = all)");
	if (def.checkpoint_every < 0)
		bad("checkpoint_every = " + std::to_string(def.checkpoint_every) + " is out of range: must be >= 0");
	if (def.checkpoint_every > 0 && def.checkpoint_path.empty())
		bad("checkpoint_path is empty: required when checkpoint_every = " + std::to_string(def.checkpoint_every) + " > 0");
	if (!(def.blowup_velocity >= 0.0))
		bad("blowup_velocity = " + num(def.blowup_velocity) + " m/s is out of range: must be >= 0 (0 = automatic)");

	// boundary conditions
	const int naxes = g.dim;
	double speedScale = 1.0;
	bool hasInflow = false;
	for (int a = 0; a < naxes; ++a)
	{
		const BcType lo = def.bc[2 * a].type, hi = def.bc[2 * a + 1].type;
		if ((lo == BcType::Periodic) != (hi == BcType::Periodic))
			bad(std::string("bc[") + faceName(2 * a) + "/" + faceName(2 * a + 1)
				+ "]: periodic faces come in pairs; both faces of an axis must be Periodic or neither");
		m_impl->periodic[a] = lo == BcType::Periodic;
		for (int s = 0; s < 2; ++s)
		{
			const BoundaryDef& b = def.bc[2 * a + s];
			if (b.type == BcType::Inflow || b.type == BcType::FarField)
				hasInflow = true;
			if (b.type == BcType::Outflow)
			{
				m_impl->hasOutflow = true;
				if (!(std::isfinite(b.convective_velocity) && b.convective_velocity >= 0.0))
					bad(std::string("bc[") + faceName(2 * a + s) + "].convective_velocity = " + num(b.convective_velocity)
						+ " m/s is out of range: must be >= 0 (0 = automatic)");
			}
			for (double x : {b.wall_velocity_W.x(), b.wall_velocity_W.y(), b.wall_velocity_W.z(),
				b.inflow_velocity_W.x(), b.inflow_velocity_W.y(), b.inflow_velocity_W.z()})
			{
				if (!std::isfinite(x))
					bad(std::string("bc[") + faceName(2 * a + s) + "] velocity is not finite: must be finite m/s");
				speedScale = std::max(speedScale, std::fabs(x));
			}
		}
	}
	if (hasInflow && !m_impl->hasOutflow)
		bad("bc: an Inflow face needs an Outflow face, and so does a FarField face (the Neumann pressure problem needs zero net flux)");
	updateBoundaryScale();
	m_blowup = def.blowup_velocity;
	if (m_blowup == 0.0)
		m_blowup = 1000.0 * speedScale;

	m_threads = def.threads > 0 ? def.threads : omp_get_max_threads();
	m_framePos_W = def.frame_position_W;
	m_frameConst = def.frame;
	m_frameT0 = 0.0;

	m_u = Field(g);
	m_v = Field(g);
	m_w = Field(g);
	m_p = Field(g);
	m_nuT = Field(g);
	if (def.body_force)
	{
		m_fx = Field(g);
		m_fy = Field(g);
		m_fz = Field(g);
	}
	Impl& I = *m_impl;
	I.ru = Field(g); I.rv = Field(g); I.rw = Field(g);
	I.qu = Field(g); I.qv = Field(g); I.qw = Field(g);
	I.su = Field(g); I.sv = Field(g); I.sw = Field(g);
	if (g.dim == 2)
	{
		I.rw = Field(); I.qw = Field(); I.sw = Field();
	}

	// face planes
	const int n[3] = {g.nx, g.ny, g.nz};
	for (int f = 0; f < 2 * naxes; ++f)
	{
		const int a = f / 2;
		const int t1 = a == 0 ? 1 : 0, t2 = a == 2 ? 1 : 2;
		I.n1[f] = n[t1];
		I.n2[f] = g.dim == 3 ? n[t2] : 1;
		const std::size_t np = std::size_t(I.n1[f]) * I.n2[f];
		I.bn[f].assign(np, 0.0);
		I.bt1[f].assign(np, 0.0);
		I.bt2[f].assign(np, 0.0);
		I.planeC1[f].resize(I.n1[f]);
		I.planeC2[f].resize(I.n2[f]);
		for (int q = 0; q < I.n1[f]; ++q)
			I.planeC1[f][q] = t1 == 0 ? g.xc(q) : g.yc(q);
		for (int q = 0; q < I.n2[f]; ++q)
			I.planeC2[f][q] = g.dim == 3 ? (t2 == 1 ? g.yc(q) : g.zc(q)) : g.zc(0);
		if (def.bc[f].type == BcType::Inflow || def.bc[f].type == BcType::FarField)
		{
			I.wun[f].assign(np, 0.0);
			I.wut1[f].assign(np, 0.0);
			I.wut2[f].assign(np, 0.0);
		}
	}

	const double h[3] = {g.dx, g.dy, g.dz};
	// small grids run serially: on a shared 2-core machine the barrier waits of many small
	// parallel loops cost more than they save
	I.parallel = m_threads > 1 && g.cells() >= 32768;
	I.poisson = std::make_unique<Poisson>(g.dim, n, h, I.periodic, I.parallel ? m_threads : 1, def.fft_measure, I.parallel);
	makeHelmholtz();
	applyBoundaryConditions(0.0);
}

Solver::~Solver() = default;

void Solver::updateBoundaryScale()
{
	const Grid& g = m_grid;
	double maxBc = 0.0;
	for (int f = 0; f < 2 * g.dim; ++f)
	{
		const BoundaryDef& b = m_def.bc[f];
		const bool inflow = b.type == BcType::Inflow || b.type == BcType::FarField;
		const Vec3 v = b.type == BcType::Wall ? b.wall_velocity_W : (inflow ? b.inflow_velocity_W : Vec3{0.0, 0.0, 0.0});
		maxBc = std::max({maxBc, std::fabs(v.x()), std::fabs(v.y()), std::fabs(v.z())});
	}
	m_impl->bcSigma = maxBc * (1.0 / g.dx + 1.0 / g.dy + (g.dim == 3 ? 1.0 / g.dz : 0.0));
}

void Solver::makeHelmholtz()
{
	const Grid& g = m_grid;
	Impl& I = *m_impl;
	for (auto& h : I.helm)
		h.reset();
	if (!m_def.implicit_viscosity)
		return;
	const int n[3] = {g.nx, g.ny, g.nz};
	const double h[3] = {g.dx, g.dy, g.dz};
	for (int c = 0; c < g.dim; ++c)
	{
		Helmholtz::Kind kinds[3] = {Helmholtz::Kind::Periodic, Helmholtz::Kind::Periodic, Helmholtz::Kind::Periodic};
		for (int a = 0; a < g.dim; ++a)
		{
			if (I.periodic[a])
				continue;
			if (a == c)
			{
				kinds[a] = Helmholtz::Kind::FaceDirichlet;
				continue;
			}
			// tangential components: Dirichlet on walls and inflow faces, Neumann elsewhere
			auto dir = [&](int f) { return m_def.bc[f].type == BcType::Wall || m_def.bc[f].type == BcType::Inflow; };
			const bool lo = dir(2 * a), hi = dir(2 * a + 1);
			kinds[a] = lo ? (hi ? Helmholtz::Kind::CellDD : Helmholtz::Kind::CellDN)
			              : (hi ? Helmholtz::Kind::CellND : Helmholtz::Kind::CellNN);
		}
		I.helm[c] = std::make_unique<Helmholtz>(g.dim, n, h, kinds, I.parallel ? m_threads : 1, m_def.fft_measure, I.parallel);
	}
}

void Solver::setBoundary(Face face, const BoundaryDef& bc)
{
	const int f = int(face);
	const Grid& g = m_grid;
	if (f < 0 || f >= 2 * g.dim)
		throw InputError("setBoundary: face = " + std::to_string(f) + " is out of range: must be one of the " +
			std::to_string(2 * g.dim) + " faces of a " + std::to_string(g.dim) + "D box");
	auto exchangeable = [](BcType t) { return t != BcType::Periodic && t != BcType::Outflow; };
	if (!exchangeable(m_def.bc[f].type) || !exchangeable(bc.type))
		throw InputError(std::string("setBoundary: bc[") + faceName(f) +
			"]: only Wall, FreeSlip, Inflow and FarField faces can be exchanged for one another (Periodic and Outflow "
			"faces fix the pressure problem and the mass balance)");
	for (double x : {bc.wall_velocity_W.x(), bc.wall_velocity_W.y(), bc.wall_velocity_W.z(), bc.inflow_velocity_W.x(),
		bc.inflow_velocity_W.y(), bc.inflow_velocity_W.z()})
		if (!std::isfinite(x))
			throw InputError(std::string("setBoundary: bc[") + faceName(f) + "] velocity is not finite: must be finite m/s");
	auto tangentialDirichlet = [](BcType t) { return t == BcType::Wall || t == BcType::Inflow; };
	const bool replan = m_def.implicit_viscosity && tangentialDirichlet(m_def.bc[f].type) != tangentialDirichlet(bc.type);
	m_def.bc[f] = bc;
	Impl& I = *m_impl;
	const std::size_t np = std::size_t(I.n1[f]) * I.n2[f];
	if (bc.type == BcType::Inflow || bc.type == BcType::FarField)
	{
		I.wun[f].assign(np, 0.0);
		I.wut1[f].assign(np, 0.0);
		I.wut2[f].assign(np, 0.0);
	}
	updateBoundaryScale();
	if (replan)
		makeHelmholtz();
	applyBoundaryConditions(m_time);
}

Field& Solver::fx()
{
	if (!m_def.body_force)
		throw InputError("fx(): body forces are off: set SolverDef::body_force = true");
	return m_fx;
}
Field& Solver::fy()
{
	if (!m_def.body_force)
		throw InputError("fy(): body forces are off: set SolverDef::body_force = true");
	return m_fy;
}
Field& Solver::fz()
{
	if (!m_def.body_force)
		throw InputError("fz(): body forces are off: set SolverDef::body_force = true");
	return m_fz;
}

void Solver::setEddyViscosity(EddyViscosityFn fn) { m_eddyFn = std::move(fn); }
void Solver::setForcing(ForcingFn fn) { m_forcingFn = std::move(fn); }
void Solver::setPostStep(PostStepFn fn) { m_postStepFn = std::move(fn); }
void Solver::addCheckpointHook(CheckpointHook hook)
{
	for (const auto& h : m_ckptHooks)
		if (h.name == hook.name)
			throw InputError("checkpoint hook name '" + hook.name + "' is already registered: names must be unique");
	m_ckptHooks.push_back(std::move(hook));
}

// --- frame ---------------------------------------------------------------------------------------

void Solver::setFrameMotion(const FrameMotion& motion)
{
	for (const Vec3* v : {&motion.velocity_W, &motion.acceleration_W})
		if (!v->allFinite())
			throw InputError("setFrameMotion: velocity_W and acceleration_W must be finite (m/s, m/s^2)");
	m_frameFn = nullptr;
	m_frameConst = motion;
	m_frameT0 = m_time;
}

void Solver::setFrameMotion(FrameMotionFn fn) { m_frameFn = std::move(fn); }

void Solver::setFramePosition(const Vec3& x_W)
{
	if (!x_W.allFinite())
		throw InputError("setFramePosition: x_W must be finite (m)");
	m_framePos_W = x_W;
}

FrameMotion Solver::frameMotion(double t) const
{
	if (m_frameFn)
		return m_frameFn(t);
	FrameMotion m = m_frameConst;
	m.velocity_W = m_frameConst.velocity_W + (t - m_frameT0) * m_frameConst.acceleration_W;
	return m;
}

}  // namespace wb::fluid
