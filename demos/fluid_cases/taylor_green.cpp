// wb_fluid taylor-green: the Taylor-Green vortex (Taylor & Green 1937; Brachet et al. 1983).
//   2D (--dim 2, default): [0, 2 pi]^2 periodic, U = 1, k = 1, nu = 1/Re; error_l2 against the
//      exact decay u = -cos x sin y F(t), v = sin x cos y F(t), F = exp(-2 nu t), at --t-end.
//   3D (--dim 3): Brachet et al. (1983) Re 1600 case, u = sin x cos y cos z, v = -cos x sin y cos z,
//      w = 0 in (2 pi)^3; writes energy.csv (t, E, -dE/dt, nu <grad u : grad u>) and reports the
//      peak dissipation and its time (literature: about 0.0127-0.013 near t = 9, C.1).
#include "solver_options.h"
#include "fluid_case.h"

#include "windborne/fluid/io.h"
#include "windborne/fluid/solver.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace {

using namespace wb::fluid;
namespace numerics = wb::fluid_cases::numerics;

const double kPi = 3.14159265358979323846;

SolverDef tgvDef(int dim, int n, double re, int threads)
{
	SolverDef d;
	d.grid.dim = dim;
	d.grid.nx = d.grid.ny = d.grid.nz = n;
	d.grid.lx = d.grid.ly = d.grid.lz = 2 * kPi;
	for (auto& b : d.bc)
		b.type = BcType::Periodic;
	d.nu = 1.0 / re;
	d.threads = threads;
	return d;
}

}  // namespace

WB_FLUID_CASE(runTaylorGreen, "taylor-green",
	"Taylor-Green vortex (--n default 64, --re default 2D 100, 3D 1600)",
	wb::fluid_cases::join({{{"dim", "2|3", "2D decaying vortex or the 3D Brachet case (default 2)"},
	                        {"t-end", "T", "end time without --steps (default 2D 1, 3D 20)"},
	                        {"cfl", "C", "CFL number of the adaptive step (default 0.5)"},
	                        {"sample-every", "S", "3D: energy sample every S steps, >= 1 (default 1)"},
	                        {"implicit", "0|1", "1: Crank-Nicolson viscosity (default 0)"},
	                        {"vtk", "0|1", "1: also write the final field as VTK (default 0)"}},
	                       numerics::options()}))
{
	const int dim = opts.extraInt("dim", 2);
	if (dim != 2 && dim != 3)
		throw std::invalid_argument("--dim = " + std::to_string(dim) + " is out of range: must be 2 or 3");
	const int n = opts.n > 0 ? opts.n : 64;
	const double re = opts.re > 0 ? opts.re : (dim == 2 ? 100.0 : 1600.0);
	const double tEnd = opts.extraDouble("t-end", dim == 2 ? 1.0 : 20.0);
	const int sampleEvery = opts.extraInt("sample-every", 1);
	if (sampleEvery < 1)
		throw std::invalid_argument("--sample-every must be >= 1");
	SolverDef d = tgvDef(dim, n, re, opts.threads);
	d.cfl = opts.extraDouble("cfl", 0.5);
	d.implicit_viscosity = opts.extraInt("implicit", 0) != 0;
	numerics::applyOptions(d, opts);
	Solver s(d);
	const Grid& g = s.grid();
	for (int k = 0; k < g.nz; ++k)
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i < g.nx; ++i)
				if (dim == 2)
				{
					s.u()(i, j, k) = -std::cos(g.xf(i)) * std::sin(g.yc(j));
					s.v()(i, j, k) = std::sin(g.xc(i)) * std::cos(g.yf(j));
					s.p()(i, j, k) = -0.25 * (std::cos(2 * g.xc(i)) + std::cos(2 * g.yc(j)));
				}
				else
				{
					s.u()(i, j, k) = std::sin(g.xf(i)) * std::cos(g.yc(j)) * std::cos(g.zc(k));
					s.v()(i, j, k) = -std::cos(g.xc(i)) * std::sin(g.yf(j)) * std::cos(g.zc(k));
					s.w()(i, j, k) = 0.0;
					s.p()(i, j, k) = (std::cos(2 * g.xc(i)) + std::cos(2 * g.yc(j))) * (std::cos(2 * g.zc(k)) + 2.0) / 16.0;
				}
	s.applyBoundaryConditions(0.0);

	std::vector<std::vector<double>> hist;
	auto sample = [&]() { hist.push_back({s.time(), s.kineticEnergy(), s.dissipation()}); };
	sample();
	wb::fluid_cases::StepClock clock;
	long steps = 0;
	const long maxSteps = opts.steps >= 0 ? opts.steps : -1;
	while (maxSteps >= 0 ? steps < maxSteps : s.time() < tEnd - 1e-12)
	{
		double dt = opts.dt > 0 ? opts.dt : 0.0;
		if (maxSteps < 0)
		{
			const double left = tEnd - s.time();
			if (dt == 0.0 && s.adaptiveDt() > left)
				dt = left;
			dt = dt > 0.0 ? std::min(dt, left) : dt;
		}
		clock.time([&] { s.step(dt); });
		++steps;
		if (dim == 3 && steps % sampleEvery == 0)
			sample();
	}
	result.set("advection", numerics::advectionName(d.advection));
	result.set("dim", double(dim));
	result.set("n", double(n));
	result.set("re", re);
	result.set("cells", double(g.cells()));
	result.set("steps", double(steps));
	clock.report(result, double(g.cells()), steps);
	result.set("t_end", s.time());
	result.set("max_divergence_h", s.maxDivergence() * g.dx);
	if (dim == 2)
	{
		const double F = std::exp(-2.0 / re * s.time());
		double e = 0.0;
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i < g.nx; ++i)
			{
				const double du = s.u()(i, j, 0) + std::cos(g.xf(i)) * std::sin(g.yc(j)) * F;
				const double dv = s.v()(i, j, 0) - std::sin(g.xc(i)) * std::cos(g.yf(j)) * F;
				e += du * du + dv * dv;
			}
		result.set("error_l2", std::sqrt(e / (2.0 * g.nx * g.ny)));
		result.set("energy_ratio", s.kineticEnergy() / 0.25);
		result.set("energy_ratio_exact", F * F);
	}
	else
	{
		if (hist.back()[0] != s.time())
			sample();
		// -dE/dt by central differences of the sampled energy
		std::vector<std::vector<double>> rows;
		double peak = 0.0, tPeak = 0.0, peakV = 0.0, tPeakV = 0.0;
		for (std::size_t q = 0; q < hist.size(); ++q)
		{
			const std::size_t a = q == 0 ? 0 : q - 1, b = q + 1 < hist.size() ? q + 1 : q;
			const double eps = b > a ? -(hist[b][1] - hist[a][1]) / (hist[b][0] - hist[a][0]) : 0.0;
			rows.push_back({hist[q][0], hist[q][1], eps, hist[q][2]});
			if (eps > peak)
			{
				peak = eps;
				tPeak = hist[q][0];
			}
			if (hist[q][2] > peakV)
			{
				peakV = hist[q][2];
				tPeakV = hist[q][0];
			}
		}
		writeCsv(opts.path("energy.csv"), {"t", "kinetic_energy", "dissipation_dEdt", "dissipation_viscous"}, rows);
		result.set("peak_dissipation", peak);
		result.set("peak_dissipation_time", tPeak);
		result.set("peak_dissipation_viscous", peakV);
		result.set("peak_dissipation_viscous_time", tPeakV);
		result.set("kinetic_energy_end", s.kineticEnergy());
	}
	if (opts.extraInt("vtk", 0))
		s.writeVtk(opts.path("taylor_green.vtk"), true);
}
