// The subgrid models and the synthetic inflow inside the solver (fluid/src/les.cpp,
// fluid/src/inflow_turbulence.cpp through the hooks of fluid/include/windborne/fluid/solver.h).
#include "windborne/fluid/inflow_turbulence.h"
#include "windborne/fluid/les.h"
#include "windborne/fluid/solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

using namespace wb::fluid;

namespace {

// plane Couette flow: periodic in x and z, walls at y = 0 (at rest) and y = H (moving at U)
SolverDef couetteDef()
{
	SolverDef d;
	d.grid.dim = 3;
	d.grid.nx = 8;
	d.grid.ny = 12;
	d.grid.nz = 6;
	d.grid.lx = 1.0;
	d.grid.ly = 0.6;
	d.grid.lz = 0.5;
	d.bc[int(Face::XMin)].type = d.bc[int(Face::XMax)].type = BcType::Periodic;
	d.bc[int(Face::ZMin)].type = d.bc[int(Face::ZMax)].type = BcType::Periodic;
	d.bc[int(Face::YMin)].type = d.bc[int(Face::YMax)].type = BcType::Wall;
	d.bc[int(Face::YMax)].wall_velocity_W = {2.0, 0.0, 0.0};
	d.nu = 1e-3;
	d.threads = 1;
	d.fft_measure = false;
	return d;
}

SolverDef tgvDef(int n)
{
	SolverDef d;
	d.grid.dim = 3;
	d.grid.nx = d.grid.ny = d.grid.nz = n;
	d.grid.lx = d.grid.ly = d.grid.lz = 2.0 * M_PI;
	for (auto& bc : d.bc)
		bc.type = BcType::Periodic;
	d.nu = 1.0 / 1600.0;
	d.threads = 1;
	d.fft_measure = false;
	return d;
}

void setTgv(Solver& s)
{
	const Grid& g = s.grid();
	for (int k = 0; k < g.nz; ++k)
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i < g.nx; ++i)
			{
				s.u()(i, j, k) = std::sin(g.xf(i)) * std::cos(g.yc(j)) * std::cos(g.zc(k));
				s.v()(i, j, k) = -std::cos(g.xc(i)) * std::sin(g.yf(j)) * std::cos(g.zc(k));
				s.w()(i, j, k) = 0.0;
			}
	s.applyBoundaryConditions(0.0);
}

}  // namespace

// Couette flow is pure shear: both models give nu_t = 0 at every cell, including the cells next to
// the walls (whose ghosts continue the linear profile), and the exact linear profile stays the
// steady solution with LES on.
TEST(LesInSolver, CouetteFlowHasZeroEddyViscosity)
{
	for (SgsModel model : {SgsModel::Vreman, SgsModel::Wale})
	{
		Solver s(couetteDef());
		const Grid& g = s.grid();
		for (int k = 0; k < g.nz; ++k)
			for (int j = 0; j < g.ny; ++j)
				for (int i = 0; i < g.nx; ++i)
					s.u()(i, j, k) = 2.0 * g.yc(j) / g.ly;
		s.applyBoundaryConditions(0.0);
		LesDef les;
		les.model = model;
		int calls = 0;
		const EddyViscosityFn hook = makeEddyViscosityHook(les);
		s.setEddyViscosity([&](const Solver& solver, const StageInfo& st, Field& nut)
		{
			++calls;
			hook(solver, st, nut);
		});
		for (int m = 0; m < 5; ++m)
			s.step(0.01);
		EXPECT_EQ(calls, 15) << "one call per RK3 stage";
		double maxNut = 0.0, maxErr = 0.0;
		for (int k = 0; k < g.nz; ++k)
			for (int j = 0; j < g.ny; ++j)
				for (int i = 0; i < g.nx; ++i)
				{
					maxNut = std::max(maxNut, s.nuT()(i, j, k));
					maxErr = std::max(maxErr, std::fabs(s.u()(i, j, k) - 2.0 * g.yc(j) / g.ly));
				}
		EXPECT_EQ(maxNut, 0.0) << sgsModelName(model);
		EXPECT_LT(maxErr, 1e-12) << sgsModelName(model);
	}
}

// In the 3D Taylor-Green vortex (rotational, rank-3 gradients) the models are active: nu_t > 0
// somewhere, >= 0 everywhere, below the bound c Delta^2 |g| of the models, and the kinetic energy
// decays faster than without a model.
TEST(LesInSolver, TaylorGreenEddyViscosityPositiveAndDissipative)
{
	const int n = 16;
	Solver dns(tgvDef(n));
	setTgv(dns);
	const double e0 = dns.kineticEnergy();
	for (int m = 0; m < 4; ++m)
		dns.step(0.05);
	const double eDns = dns.kineticEnergy();
	for (SgsModel model : {SgsModel::Vreman, SgsModel::Wale})
	{
		Solver s(tgvDef(n));
		setTgv(s);
		LesDef les;
		les.model = model;
		attachLes(s, les);
		for (int m = 0; m < 4; ++m)
			s.step(0.05);
		const Grid& g = s.grid();
		double maxNut = 0.0, minNut = 1.0;
		for (int k = 0; k < n; ++k)
			for (int j = 0; j < n; ++j)
				for (int i = 0; i < n; ++i)
				{
					maxNut = std::max(maxNut, s.nuT()(i, j, k));
					minNut = std::min(minNut, s.nuT()(i, j, k));
				}
		// |grad u| <= sqrt(6) for the TGV amplitudes here (|g_ij| <= 1, 6 non-zero entries);
		// Vreman: nu_t <= c sqrt(B / aa) <= c Delta^2 |g| / sqrt(3); WALE: <= Cw^2 Delta^2 |g| (loose)
		const double bound = (model == SgsModel::Vreman ? 0.07 : 0.325 * 0.325) * g.dx * g.dx * std::sqrt(6.0);
		EXPECT_GE(minNut, 0.0) << sgsModelName(model);
		EXPECT_GT(maxNut, 1e-4 * bound) << sgsModelName(model);
		EXPECT_LT(maxNut, bound) << sgsModelName(model);
		EXPECT_LT(s.kineticEnergy(), eDns) << sgsModelName(model);
		EXPECT_LT(eDns, e0);
	}
}

namespace {

SolverDef inflowDef(std::shared_ptr<const InflowTurbulence> gen)
{
	SolverDef d;
	d.grid.dim = 3;
	d.grid.nx = 16;
	d.grid.ny = 8;
	d.grid.nz = 8;
	d.grid.lx = 2.0;
	d.grid.ly = d.grid.lz = 1.0;
	d.grid.origin_F = {-0.5, 0.0, 0.0};
	d.bc[int(Face::YMin)].type = d.bc[int(Face::YMax)].type = BcType::Periodic;
	d.bc[int(Face::ZMin)].type = d.bc[int(Face::ZMax)].type = BcType::Periodic;
	d.bc[int(Face::XMin)].type = BcType::Inflow;
	d.bc[int(Face::XMax)].type = BcType::Outflow;
	d.bc[int(Face::XMin)].inflow_plane = InflowTurbulence::planeFunction(gen, d.grid.origin_F.x());
	d.nu = 1e-3;
	d.threads = 1;
	d.fft_measure = false;
	return d;
}

InflowTurbulenceDef turbDef()
{
	InflowTurbulenceDef td;
	td.mean_velocity_W = {5.0, 0.0, 0.0};
	td.intensity = 0.1;
	td.length_scale = 0.3;
	td.min_wavelength = 4.0 * 0.125;
	td.base_modes = 16;
	return td;
}

void startUniform(Solver& s, double U)
{
	const Grid& g = s.grid();
	for (int k = 0; k < g.nz; ++k)
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i <= g.nx; ++i)
				s.u()(i, j, k) = U;
	s.applyBoundaryConditions(0.0);
}

}  // namespace

// Synthetic turbulence through the inflow-plane callback: the inlet face velocities equal the
// generator's U + u'_x at the face points at the end of the step, and the projected field stays
// divergence-free.
TEST(InflowTurbulenceInSolver, InletFaceCarriesGeneratedSignal)
{
	auto gen = std::make_shared<const InflowTurbulence>(turbDef());
	Solver s(inflowDef(gen));
	const Grid& g = s.grid();
	startUniform(s, 5.0);
	for (int m = 0; m < 3; ++m)
		s.step(0.01);
	double maxErr = 0.0, maxFluct = 0.0;
	for (int k = 0; k < g.nz; ++k)
		for (int j = 0; j < g.ny; ++j)
		{
			const Vec3 ref = gen->velocity({g.xf(0), g.yc(j), g.zc(k)}, s.time());
			maxErr = std::max(maxErr, std::fabs(s.u()(0, j, k) - ref.x()));
			maxFluct = std::max(maxFluct, std::fabs(ref.x() - 5.0));
		}
	EXPECT_GT(maxFluct, 0.05);   // the signal is there (I U = 0.5 m/s)
	EXPECT_LT(maxErr, 1e-12);
	EXPECT_LT(s.maxDivergence() * g.dx, 1e-12);
}

// Checkpoint and restart with the generator registered: the restarted run matches the
// uninterrupted one bit for bit; a restart with another seed is refused.
TEST(InflowTurbulenceInSolver, RestartBitForBit)
{
	auto gen = std::make_shared<const InflowTurbulence>(turbDef());
	const std::string path = ::testing::TempDir() + "/f3_inflow_restart.ckpt";
	Solver a(inflowDef(gen));
	a.addCheckpointHook(gen->checkpointHook());
	startUniform(a, 5.0);
	for (int m = 0; m < 2; ++m)
		a.step(0.01);
	a.saveCheckpoint(path);
	for (int m = 0; m < 2; ++m)
		a.step(0.01);

	auto gen2 = std::make_shared<const InflowTurbulence>(turbDef());
	Solver b(inflowDef(gen2));
	b.addCheckpointHook(gen2->checkpointHook());
	b.loadCheckpoint(path);
	for (int m = 0; m < 2; ++m)
		b.step(0.01);
	EXPECT_EQ(a.time(), b.time());
	EXPECT_EQ(a.u().raw(), b.u().raw());
	EXPECT_EQ(a.v().raw(), b.v().raw());
	EXPECT_EQ(a.w().raw(), b.w().raw());

	InflowTurbulenceDef other = turbDef();
	other.seed = 99;
	auto gen3 = std::make_shared<const InflowTurbulence>(other);
	Solver c(inflowDef(gen3));
	c.addCheckpointHook(gen3->checkpointHook());
	EXPECT_THROW(c.loadCheckpoint(path), InputError);
	std::remove(path.c_str());
}

// 2D: the same inflow callback on a 2D grid (the plane has one point across, z = zc(0)), with an
// LES model on; the inlet carries the generator's u, and the run stays finite and divergence-free.
TEST(InflowTurbulenceInSolver, TwoDimensionalInletWithLes)
{
	auto gen = std::make_shared<const InflowTurbulence>(turbDef());
	SolverDef d = inflowDef(gen);
	d.grid.dim = 2;
	d.grid.nz = 1;
	Solver s(d);
	const Grid& g = s.grid();
	for (int j = 0; j < g.ny; ++j)
		for (int i = 0; i <= g.nx; ++i)
			s.u()(i, j, 0) = 5.0;
	s.applyBoundaryConditions(0.0);
	LesDef les;
	les.model = SgsModel::Wale;
	attachLes(s, les);
	for (int m = 0; m < 3; ++m)
		s.step(0.01);
	double maxErr = 0.0;
	for (int j = 0; j < g.ny; ++j)
	{
		const Vec3 ref = gen->velocity({g.xf(0), g.yc(j), g.zc(0)}, s.time());
		maxErr = std::max(maxErr, std::fabs(s.u()(0, j, 0) - ref.x()));
	}
	EXPECT_LT(maxErr, 1e-12);
	EXPECT_LT(s.maxDivergence() * g.dx, 1e-12);
	EXPECT_TRUE(std::isfinite(s.kineticEnergy()));
}

// Energy budget of the subgrid term through the solver: inviscid (nu = 0) Taylor-Green vortex,
// one small step. The kinetic-energy loss rate equals the subgrid dissipation <2 nu_t S:S>
// evaluated with the same cell-centred gradients (within 3 % at 32^3; the difference is the
// staggered operator's edge interpolation of nu_t and the time step). Without a model the central
// scheme conserves the energy. The subgrid dissipation falls about as Delta^2 (16^3 -> 32^3: / 4).
TEST(LesInSolver, EnergyBudgetClosesInviscidTaylorGreen)
{
	auto run = [](int n, SgsModel model, double& rate, double& sgs)
	{
		SolverDef d = tgvDef(n);
		d.nu = 0.0;
		Solver s(d);
		setTgv(s);
		LesDef les;
		les.model = model;
		if (model != SgsModel::None)
			attachLes(s, les);
		const Grid& g = s.grid();
		auto sgsDissipation = [&]()
		{
			Field nut(g);
			computeEddyViscosity(les, g, s.u(), s.v(), s.w(), nut);
			double sum = 0.0;
			for (int k = 0; k < n; ++k)
				for (int j = 0; j < n; ++j)
					for (int i = 0; i < n; ++i)
					{
						const Gradient3 gr = cellGradient(g, s.u(), s.v(), s.w(), i, j, k);
						double ss = 0.0;
						for (int a = 0; a < 3; ++a)
							for (int b = 0; b < 3; ++b)
								ss += 0.25 * (gr[a][b] + gr[b][a]) * (gr[a][b] + gr[b][a]);
						sum += 2.0 * nut(i, j, k) * ss;
					}
			return sum / double(g.cells());
		};
		const double dt = 0.002;
		const double e0 = s.kineticEnergy(), p0 = sgsDissipation();
		s.step(dt);
		const double e1 = s.kineticEnergy(), p1 = sgsDissipation();
		rate = -(e1 - e0) / dt;
		sgs = 0.5 * (p0 + p1);
	};
	double rate, sgs;
	run(32, SgsModel::None, rate, sgs);
	EXPECT_LT(std::fabs(rate), 1e-7);  // vs ~1e-3 with a model
	for (SgsModel model : {SgsModel::Vreman, SgsModel::Wale})
	{
		double rate16, sgs16, rate32, sgs32;
		run(16, model, rate16, sgs16);
		run(32, model, rate32, sgs32);
		EXPECT_GT(sgs32, 0.0);
		EXPECT_NEAR(rate32 / sgs32, 1.0, 0.03) << sgsModelName(model);
		EXPECT_NEAR(rate16 / sgs16, 1.0, 0.06) << sgsModelName(model);
		// Delta^2 at a fixed gradient is exact (les_test.cpp); here the discrete gradients change with
		// h too (O(h^2) = 2-3 % at 16^3, amplified by WALE's invariant ratio): 7.5 % tolerance
		EXPECT_NEAR(sgs16 / sgs32, 4.0, 0.3) << sgsModelName(model);
	}
}

// End to end: synthetic turbulence (I = 5 %, L = 0.5 m, U = 5 m/s) enters through the inlet of a
// 4 m x 1 m x 1 m box (12 cells per metre, periodic sides, convective outflow) and is carried
// downstream by the central scheme without numerical damping: the rms of u over the cross-section
// and 1 s < t < 5 s stays within [0.85, 1.2] I U at 1, 2 and 4 L downstream. Measured: 1.074,
// 1.085, 1.070 (the inlet face itself carries 1.00 I U; the 5-8 % rise just downstream of it is
// probably the central scheme's response to the imposed inlet field, which is not an NS solution;
// not investigated further; with QUICK
// advection it is 4 % at 1 L and decays to 0.96 at 6 L).
TEST(InflowTurbulenceInSolver, TurbulenceSurvivesDownstream)
{
	const double L = 0.5, U = 5.0, I = 0.05;
	const int n = 12;
	const double dx = 1.0 / n;
	InflowTurbulenceDef td;
	td.mean_velocity_W = {U, 0.0, 0.0};
	td.intensity = I;
	td.length_scale = L;
	td.min_wavelength = 4.0 * dx;
	td.base_modes = 32;
	auto gen = std::make_shared<const InflowTurbulence>(td);
	SolverDef d;
	d.grid.dim = 3;
	d.grid.nx = 4 * n;
	d.grid.ny = d.grid.nz = n;
	d.grid.lx = 4.0;
	d.grid.ly = d.grid.lz = 1.0;
	d.bc[int(Face::YMin)].type = d.bc[int(Face::YMax)].type = BcType::Periodic;
	d.bc[int(Face::ZMin)].type = d.bc[int(Face::ZMax)].type = BcType::Periodic;
	d.bc[int(Face::XMin)].type = BcType::Inflow;
	d.bc[int(Face::XMax)].type = BcType::Outflow;
	d.bc[int(Face::XMin)].inflow_plane = InflowTurbulence::planeFunction(gen, 0.0);
	d.nu = 1e-5;
	d.threads = 1;
	d.fft_measure = false;
	Solver s(d);
	startUniform(s, U);
	const Grid& g = s.grid();
	const int stations[3] = {n / 2, n, 2 * n};  // x = 1, 2, 4 L
	double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0};
	long count = 0;
	const double dt = 0.4 * dx / U;
	while (s.time() < 5.0)
	{
		s.step(dt);
		if (s.time() < 1.0)
			continue;  // the initial uniform field leaves the 4 m box in 0.8 s
		for (int q = 0; q < 3; ++q)
			for (int k = 0; k < g.nz; ++k)
				for (int j = 0; j < g.ny; ++j)
				{
					const double v = s.u()(stations[q], j, k);
					sum[q] += v;
					sum2[q] += v * v;
				}
		count += long(g.ny) * g.nz;
	}
	for (int q = 0; q < 3; ++q)
	{
		const double mean = sum[q] / count;
		const double rms = std::sqrt(sum2[q] / count - mean * mean) / (I * U);
		std::printf("  x = %.2f L: rms / (I U) = %.3f\n", g.xf(stations[q]) / L, rms);
		EXPECT_GT(rms, 0.85) << "station x = " << g.xf(stations[q]) << " m";
		EXPECT_LT(rms, 1.2) << "station x = " << g.xf(stations[q]) << " m";
	}
	EXPECT_LT(s.maxDivergence() * g.dx, 1e-12);
}
