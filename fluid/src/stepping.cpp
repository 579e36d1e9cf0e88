// windborne fluid: RK3 stages, predictor kernels, projection, dt control and guards
// (docs/fluid-design.md sections 3 and 4).
#include "windborne/fluid/solver.h"

#include "predictor.h"
#include "row_kernel.h"
#include "solver_impl.h"

#include <omp.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <sstream>

namespace wb::fluid {

namespace {

constexpr double kGamma[3] = {8.0 / 15.0, 5.0 / 12.0, 3.0 / 4.0};
constexpr double kRho[3] = {0.0, -17.0 / 60.0, -5.0 / 12.0};
constexpr double kC[4] = {0.0, 8.0 / 15.0, 2.0 / 3.0, 1.0};
constexpr double kViscousLimit = 0.4125;

std::string fmt(double x)
{
	std::ostringstream os;
	os.precision(6);
	os << x;
	return os.str();
}

}  // namespace

// --- projection --------------------------------------------------------------------------------

// Solves lap(phi) = div(u)/alpha_dt, u -= alpha_dt grad(phi), p += phi (updatePressure).
void Solver::project(double alphaDt, bool updatePressure)
{
	const Grid& g = m_grid;
	Impl& I = *m_impl;
	const int nx = g.nx, ny = g.ny, nz = g.nz;
	const std::ptrdiff_t sy = g.sy, sz = g.sz, o = g.idx(0, 0, 0);
	const double idx = 1.0 / g.dx, idy = 1.0 / g.dy, idz = 1.0 / g.dz;
	const bool threeD = g.dim == 3;
	double* B = I.poisson->buffer();
	const double* U = m_u.data() + o;
	const double* V = m_v.data() + o;
	const double* W = m_w.data() + o;
	const double ia = 1.0 / alphaDt;
	const bool par = I.parallel;
#pragma omp parallel for collapse(2) schedule(static) if (par)
	for (int k = 0; k < nz; ++k)
		for (int j = 0; j < ny; ++j)
		{
			const std::ptrdiff_t r = j * sy + k * sz;
			double* b = B + (std::size_t(k) * ny + j) * nx;
			for (int i = 0; i < nx; ++i)
			{
				const std::ptrdiff_t c = r + i;
				double d = (U[c + 1] - U[c]) * idx + (V[c + sy] - V[c]) * idy;
				if (threeD)
					d += (W[c + sz] - W[c]) * idz;
				b[i] = d * ia;
			}
		}
	I.poisson->solve();
	double* Uw = m_u.data() + o;
	double* Vw = m_v.data() + o;
	double* Ww = m_w.data() + o;
	double* Pw = m_p.data() + o;
	const int iu0 = I.periodic[0] ? 0 : 1, jv0 = I.periodic[1] ? 0 : 1, kw0 = I.periodic[2] ? 0 : 1;
#pragma omp parallel for collapse(2) schedule(static) if (par)
	for (int k = 0; k < nz; ++k)
		for (int j = 0; j < ny; ++j)
		{
			const std::ptrdiff_t r = j * sy + k * sz;
			const double* ph = B + (std::size_t(k) * ny + j) * nx;
			if (updatePressure)
				for (int i = 0; i < nx; ++i)
					Pw[r + i] += ph[i];
			for (int i = iu0; i < nx; ++i)
			{
				const int im = i == 0 ? nx - 1 : i - 1;
				Uw[r + i] -= alphaDt * (ph[i] - ph[im]) * idx;
			}
			if (j >= jv0)
			{
				const int jm = j == 0 ? ny - 1 : j - 1;
				const double* phS = B + (std::size_t(k) * ny + jm) * nx;
				for (int i = 0; i < nx; ++i)
					Vw[r + i] -= alphaDt * (ph[i] - phS[i]) * idy;
			}
			if (threeD && k >= kw0)
			{
				const int km = k == 0 ? nz - 1 : k - 1;
				const double* phB = B + (std::size_t(km) * ny + j) * nx;
				for (int i = 0; i < nx; ++i)
					Ww[r + i] -= alphaDt * (ph[i] - phB[i]) * idz;
			}
		}
}

// (1 - cn L) u = u* for each component with its BCs: Dirichlet boundary values (already in the
// boundary faces and ghosts at t) are moved to the right-hand side.
void Solver::implicitViscous(double cn, double t)
{
	const Grid& g = m_grid;
	Impl& I = *m_impl;
	Field* comps[3] = {&m_u, &m_v, &m_w};
	const double h[3] = {g.dx, g.dy, g.dz};
	const int n[3] = {g.nx, g.ny, g.nz};
	const std::ptrdiff_t st[3] = {1, g.sy, g.sz};
	for (int c = 0; c < g.dim; ++c)
	{
		Helmholtz& H = *I.helm[c];
		double* B = H.buffer();
		double* F = comps[c]->data() + g.idx(0, 0, 0);
		int o[3] = {0, 0, 0};  // first unknown along each axis
		if (!I.periodic[c])
			o[c] = 1;
		const int mx = H.m(0), my = H.m(1), mz = H.m(2);
		auto fidx = [&](int i, int j, int k) { return (i + o[0]) + (j + o[1]) * g.sy + (k + o[2]) * g.sz; };
#pragma omp parallel for collapse(2) schedule(static) if (I.parallel)
		for (int k = 0; k < mz; ++k)
			for (int j = 0; j < my; ++j)
			{
				double* b = B + (std::size_t(k) * my + j) * mx;
				const double* f = F + fidx(0, j, k);
				for (int i = 0; i < mx; ++i)
					b[i] = f[i];
			}
		// boundary sources
		for (int a = 0; a < g.dim; ++a)
		{
			if (I.periodic[a])
				continue;
			const int m[3] = {mx, my, mz};
			const int b1 = a == 0 ? 1 : 0, b2 = a == 2 ? 1 : 2;
			const double w = cn / (h[a] * h[a]);
			for (int side = 0; side < 2; ++side)
			{
				const BcType type = m_def.bc[2 * a + side].type;
				const bool dir = c == a || type == BcType::Wall || type == BcType::Inflow;
				if (!dir)
					continue;
				const int q = side == 0 ? 0 : m[a] - 1;  // packed index of the boundary-adjacent unknown
				for (int r2 = 0; r2 < m[b2]; ++r2)
					for (int r1 = 0; r1 < m[b1]; ++r1)
					{
						int ijk[3];
						ijk[a] = q;
						ijk[b1] = r1;
						ijk[b2] = r2;
						const std::size_t pb = std::size_t(ijk[0]) + std::size_t(mx) * (std::size_t(ijk[1]) + std::size_t(my) * ijk[2]);
						const double* f = F + fidx(ijk[0], ijk[1], ijk[2]);
						const std::ptrdiff_t s = side == 0 ? -st[a] : st[a];
						// normal component: the boundary face value; tangential: 2 u_b = ghost + first cell
						B[pb] += c == a ? w * f[s] : w * (f[s] + f[0]);
					}
			}
		}
		H.solve(cn);
#pragma omp parallel for collapse(2) schedule(static) if (I.parallel)
		for (int k = 0; k < mz; ++k)
			for (int j = 0; j < my; ++j)
			{
				const double* b = B + (std::size_t(k) * my + j) * mx;
				double* f = F + fidx(0, j, k);
				for (int i = 0; i < mx; ++i)
					f[i] = b[i];
			}
	}
	(void)n;
	(void)t;
}

void Solver::projectInitial()
{
	applyBoundaryConditions(m_time);
	project(1.0, false);
	applyBoundaryConditions(m_time);
}

// --- one stage -----------------------------------------------------------------------------------

void Solver::runStage(int k, double t0, double dt)
{
	Impl& I = *m_impl;
	const Grid& g = m_grid;
	StageInfo si;
	si.step = m_step;
	si.stage = k;
	si.t0 = t0;
	si.dt = dt;
	si.t_stage = t0 + kC[k] * dt;
	si.t_end = t0 + kC[k + 1] * dt;
	si.alpha_dt = (kGamma[k] + kRho[k]) * dt;
	const bool varNu = bool(m_eddyFn);
	if (varNu)
	{
		m_eddyFn(*this, si, m_nuT);
		fillScalarGhosts(m_nuT);
	}
	const Vec3 dV = frameMotion(si.t_end).velocity_W - frameMotion(si.t_stage).velocity_W;
	if (I.hasOutflow)
		advanceOutflow(si.alpha_dt, dV);
	evaluateInflow(si.t_end);

	PredictorArgs A;
	const std::ptrdiff_t o = g.idx(0, 0, 0);
	A.origin = o;
	A.U = m_u.data(); A.V = m_v.data(); A.W = m_w.data(); A.P = m_p.data(); A.N = m_nuT.data();
	A.Qu = I.qu.data(); A.Qv = I.qv.data(); A.Qw = g.dim == 3 ? I.qw.data() : nullptr;
	A.Ru = I.ru.data(); A.Rv = I.rv.data(); A.Rw = g.dim == 3 ? I.rw.data() : nullptr;
	A.Su = I.su.data(); A.Sv = I.sv.data(); A.Sw = g.dim == 3 ? I.sw.data() : nullptr;
	const bool force = m_def.body_force;
	A.Fx = force ? m_fx.data() : nullptr;
	A.Fy = force ? m_fy.data() : nullptr;
	A.Fz = force ? m_fz.data() : nullptr;
	A.sy = g.sy; A.sz = g.sz;
	A.nx = g.nx; A.ny = g.ny; A.nz = g.nz; A.dim = g.dim;
	A.iu0 = I.periodic[0] ? 0 : 1; A.jv0 = I.periodic[1] ? 0 : 1; A.kw0 = I.periodic[2] ? 0 : 1;
	const bool implicit = m_def.implicit_viscosity;
	A.idx = 1.0 / g.dx; A.idy = 1.0 / g.dy; A.idz = 1.0 / g.dz; A.nu = implicit ? 0.0 : m_def.nu;
	A.cn = implicit ? 0.5 * si.alpha_dt * m_def.nu : 0.0;
	A.dt = dt; A.gamma = kGamma[k]; A.rho = kRho[k]; A.adt = si.alpha_dt;
	A.par = I.parallel;
	A.quick = m_def.advection == Advection::Quick;
	A.dVx = dV.x(); A.dVy = dV.y(); A.dVz = g.dim == 3 ? dV.z() : 0.0;
	A.first = k == 0;
	A.varNu = varNu;
	A.force = force;
	A.scratch = &I.predictorScratch;
	runPredictor(A);
	// u* becomes the velocity; this stage's R becomes the previous R of the next stage
	m_u.raw().swap(I.su.raw());
	m_v.raw().swap(I.sv.raw());
	I.ru.raw().swap(I.qu.raw());
	I.rv.raw().swap(I.qv.raw());
	if (g.dim == 3)
	{
		m_w.raw().swap(I.sw.raw());
		I.rw.raw().swap(I.qw.raw());
	}
	// the ghost cells of u, v, w are filled right before each step that reads them (the outflow
	// flux correction reads only the boundary data, so one fill serves it and the projection)
	if (implicit && m_def.nu > 0.0)
	{
		fillVelocityGhosts(si.t_end);
		implicitViscous(A.cn, si.t_end);
	}
	const int passes = m_forcingFn ? m_def.forcing_passes : 1;
	for (int pass = 0; pass < passes; ++pass)
	{
		if (m_forcingFn)
		{
			StageInfo sp = si;
			sp.pass = pass;
			sp.passes = passes;
			fillVelocityGhosts(si.t_end);
			m_forcingFn(*this, sp);
		}
		if (I.hasOutflow)
			correctOutflowFlux();
		fillVelocityGhosts(si.t_end);
		project(si.alpha_dt, true);
	}
	fillVelocityGhosts(si.t_end);
	fillScalarGhosts(m_p);
}

// --- dt control ----------------------------------------------------------------------------------

namespace {

double viscousSum(const Grid& g)
{
	double s = 1.0 / (g.dx * g.dx) + 1.0 / (g.dy * g.dy);
	if (g.dim == 3)
		s += 1.0 / (g.dz * g.dz);
	return s;
}

// the viscosity the explicit step must keep stable (m^2/s): nu (0 with implicit viscosity) + nu_t
double explicitNu(const SolverDef& def, double nut)
{
	return (def.implicit_viscosity ? 0.0 : def.nu) + nut;
}

// the largest dt (s) with Courant number dt sigma <= cfl and viscous number dt nu sum(1/h^2) <= vn,
// for the Courant sum sigma (1/s) and max nu_t (m^2/s) of a state
double dtLimit(const SolverDef& def, const Grid& g, double sigma, double nut, double cfl, double vn)
{
	const double sv = explicitNu(def, nut) * viscousSum(g);
	const double dc = sigma > 0.0 ? cfl / sigma : 1e300;
	const double dv = sv > 0.0 ? vn / sv : 1e300;
	return std::min(dc, dv);
}

// the stability limit: cfl_max and the RK3 viscous limit 0.4125
double stableLimit(const SolverDef& def, const Grid& g, double sigma, double nut)
{
	return dtLimit(def, g, sigma, nut, def.cfl_max, kViscousLimit);
}

// the adaptive step: the targets cfl and viscous_number, at most dt_max (min(min(a, b), c) picks
// the same value as std::min({a, b, c}): the first smallest)
double adaptiveLimit(const SolverDef& def, const Grid& g, double sigma, double nut)
{
	return std::min(dtLimit(def, g, sigma, nut, def.cfl, def.viscous_number), def.dt_max);
}

}  // namespace

double Solver::courant(double dt) const
{
	double sigma, nut;
	bool bad;
	measureState(sigma, nut, bad);
	return dt * sigma;
}

double Solver::stableDt() const
{
	double sigma, nut;
	bool bad;
	measureState(sigma, nut, bad);
	return stableLimit(m_def, m_grid, sigma, nut);
}

double Solver::adaptiveDt() const
{
	double sigma, nut;
	bool bad;
	measureState(sigma, nut, bad);
	return adaptiveLimit(m_def, m_grid, sigma, nut);
}

namespace {

// the Courant sum max(|u|/dx + |v|/dy + |w|/dz), max nu_t and the guard of one row of cells
// (branch-free and vectorised, one version per instruction set: row_kernel.h; every comparison
// with a NaN fails, so NaN and inf are caught)
template <bool ThreeD>
WB_FLUID_ROW_KERNEL void measureRow(const double* U, const double* V, const double* W, const double* N, int nx,
	std::ptrdiff_t sy, std::ptrdiff_t sz, double idx, double idy, double idz, double lim, double& sigma, double& nut,
	int& bad)
{
	double sr = sigma, nr = nut;
	int br = bad;
WB_OMP_SIMD(reduction(max : sr, nr) reduction(| : br))
	for (int i = 0; i < nx; ++i)
	{
		const double au = std::max(std::fabs(U[i]), std::fabs(U[i + 1]));
		const double av = std::max(std::fabs(V[i]), std::fabs(V[i + sy]));
		const double aw = ThreeD ? std::max(std::fabs(W[i]), std::fabs(W[i + sz])) : 0.0;
		const double s = au * idx + av * idy + aw * idz;
		const bool ok = (au <= lim) & (av <= lim) & (aw <= lim) & (N[i] >= 0.0) & (N[i] <= DBL_MAX);
		br |= int(!ok);
		sr = std::max(sr, s);
		nr = std::max(nr, N[i]);
	}
	sigma = sr;
	nut = nr;
	bad = br;
}

}  // namespace

// Computes the Courant sum and max nu_t of the current state and whether it holds a NaN/inf, a
// speed above the blow-up limit or a negative nu_t (scanState names the cell).
void Solver::measureState(double& sigmaOut, double& nutOut, bool& badOut) const
{
	const Grid& g = m_grid;
	const int nx = g.nx, ny = g.ny, nz = g.nz;
	const std::ptrdiff_t sy = g.sy, sz = g.sz, o = g.idx(0, 0, 0);
	const double idx = 1.0 / g.dx, idy = 1.0 / g.dy, idz = 1.0 / g.dz;
	const bool threeD = g.dim == 3;
	const double* U = m_u.data() + o;
	const double* V = m_v.data() + o;
	const double* W = m_w.data() + o;
	const double* N = m_nuT.data() + o;
	const double lim = m_blowup;
	double sigma = 0.0, nut = 0.0;
	int bad = 0;
#pragma omp parallel for collapse(2) schedule(static) reduction(max : sigma, nut) reduction(| : bad) if (m_impl->parallel)
	for (int k = 0; k < nz; ++k)
		for (int j = 0; j < ny; ++j)
		{
			const std::ptrdiff_t r = j * sy + k * sz;
			if (threeD)
				measureRow<true>(U + r, V + r, W + r, N + r, nx, sy, sz, idx, idy, idz, lim, sigma, nut, bad);
			else
				measureRow<false>(U + r, V + r, W + r, N + r, nx, sy, sz, idx, idy, idz, lim, sigma, nut, bad);
		}
	sigmaOut = std::max(sigma, m_impl->bcSigma);
	nutOut = nut;
	badOut = bad != 0;
}

void Solver::scanState(const char* when)
{
	const Grid& g = m_grid;
	const int nx = g.nx, ny = g.ny, nz = g.nz;
	const bool threeD = g.dim == 3;
	const double lim = m_blowup;
	double sigma, nut;
	bool bad;
	measureState(sigma, nut, bad);
	if (bad)
	{
		// find the first offending face (serial, rare path)
		const Field* comps[3] = {&m_u, &m_v, &m_w};
		const char* names[3] = {"u", "v", "w"};
		for (int k = 0; k < nz; ++k)
			for (int j = 0; j < ny; ++j)
				for (int i = 0; i < nx; ++i)
					for (int cpt = 0; cpt < (threeD ? 4 : 3); ++cpt)
					{
						const int cc = threeD ? cpt : (cpt == 2 ? 3 : cpt);
						const double val = cc == 3 ? m_nuT(i, j, k) : (*comps[cc])(i, j, k);
						const bool isBad = cc == 3 ? !(std::isfinite(val) && val >= 0.0) : !(std::fabs(val) <= lim);
						if (!isBad)
							continue;
						std::ostringstream os;
						os << "fluid solver stopped " << when << ": " << (cc == 3 ? "nu_t" : names[cc]) << " = " << val
						   << (!std::isfinite(val) ? " is not finite"
						       : cc == 3 ? " m^2/s is negative (the eddy-viscosity hook must return nu_t >= 0)"
						                 : " m/s exceeds the blow-up limit " + fmt(lim) + " m/s")
						   << " at cell (" << i << ", " << j << ", " << k << "), frame position ("
						   << fmt(g.xc(i)) << ", " << fmt(g.yc(j)) << ", " << fmt(g.zc(k)) << ") m, step " << m_step
						   << ", t = " << fmt(m_time) << " s";
						if (!m_impl->lastCheckpoint.empty())
							os << "; last good checkpoint: " << m_impl->lastCheckpoint;
						else
							os << "; no checkpoint was written (checkpoint_every = 0)";
						throw SolverError(os.str());
					}
		throw SolverError(std::string("fluid solver stopped ") + when + ": non-finite value found at step "
			+ std::to_string(m_step));
	}
	m_impl->sigmaConv = sigma;
	m_impl->maxNuT = nut;
}

// --- the step ------------------------------------------------------------------------------------

double Solver::step(double dtIn)
{
	if (!(std::isfinite(dtIn) && dtIn >= 0.0))
		throw InputError("dt = " + fmt(dtIn) + " s is out of range: must be finite and >= 0 s (0 = adaptive)");
	if (m_step == 0 && m_def.blowup_velocity == 0.0)
	{
		// automatic limit: 1000 x the largest of 1 m/s, the boundary speeds and the initial max |u|
		const double s0 = maxSpeed();
		if (std::isfinite(s0))
			m_blowup = std::max(m_blowup, 1000.0 * s0);
	}
	scanState("before the step");
	double dt = dtIn;
	if (dtIn > 0.0)
	{
		const double co = dtIn * m_impl->sigmaConv;
		const double vn = dtIn * explicitNu(m_def, m_impl->maxNuT) * viscousSum(m_grid);
		if (co > m_def.cfl_max || vn > kViscousLimit)
		{
			const double lim = stableLimit(m_def, m_grid, m_impl->sigmaConv, m_impl->maxNuT);
			std::ostringstream os;
			os << "dt = " << fmt(dtIn) << " s is above the stability limit " << fmt(lim)
			   << " s at step " << m_step << " (t = " << fmt(m_time) << " s): Courant number = " << fmt(co)
			   << " (limit cfl_max = " << fmt(m_def.cfl_max) << "), viscous number = " << fmt(vn)
			   << " (limit 0.4125)";
			throw InputError(os.str());
		}
	}
	else
	{
		dt = adaptiveLimit(m_def, m_grid, m_impl->sigmaConv, m_impl->maxNuT);
		if (!(dt < 1e29))
			throw InputError("adaptive dt is undefined: the flow is at rest and nu = 0; pass dt > 0 or set dt_max");
	}
	const double t0 = m_time;
	omp_set_num_threads(m_threads);
	for (int k = 0; k < 3; ++k)
		runStage(k, t0, dt);
	// frame position: Simpson's rule on V(t) (exact for constant acceleration)
	const Vec3 v0 = frameMotion(t0).velocity_W, vm = frameMotion(t0 + 0.5 * dt).velocity_W,
		v1 = frameMotion(t0 + dt).velocity_W;
	m_framePos_W = m_framePos_W + (dt / 6.0) * (v0 + 4.0 * vm + v1);
	m_time = t0 + dt;
	m_lastDt = dt;
	++m_step;
	scanState("after the step");
	if (m_def.checkpoint_every > 0 && m_step % m_def.checkpoint_every == 0)
		writeAutoCheckpoint();
	if (m_postStepFn)
		m_postStepFn(*this);
	return dt;
}

void Solver::writeAutoCheckpoint()
{
	saveCheckpoint(m_def.checkpoint_path);
	m_impl->lastCheckpoint = m_def.checkpoint_path + " (step " + std::to_string(m_step) + ", t = " + fmt(m_time) + " s)";
}

}  // namespace wb::fluid
