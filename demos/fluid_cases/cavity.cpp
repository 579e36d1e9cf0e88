// wb_fluid cavity: unit lid-driven cavity, lid u = 1 at y = 1, nu = 1/Re, run to steady state
// (max |du/dt| < --tol) unless --steps is given. Writes u_centerline.csv (y, u at x = 0.5),
// v_centerline.csv (x, v at y = 0.5), ghia.csv and the max deviation from Ghia, Ghia & Shin (1982).
#include "solver_options.h"
#include "fluid_case.h"
#include "ghia1982.h"

#include "windborne/fluid/io.h"
#include "windborne/fluid/solver.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace {

using namespace wb::fluid;
namespace numerics = wb::fluid_cases::numerics;
namespace ghia = wb::ghia1982;

}  // namespace

WB_FLUID_CASE(runCavity, "cavity",
	"lid-driven cavity to steady state (--n default 128, --re default 100; Ghia tables for 100, 400, 1000)",
	wb::fluid_cases::join({{{"tol", "T", "steady-state tolerance on max |du/dt| (default 1e-6)"},
	                        {"t-max", "T", "end time without --steps or a steady state (default 200)"},
	                        {"cfl", "C", "CFL number of the adaptive step (default 0.5)"},
	                        {"implicit", "0|1", "1: Crank-Nicolson viscosity (default 0)"},
	                        {"vtk", "0|1", "1: also write cavity.vtk (default 0)"}},
	                       numerics::options()}))
{
	const int n = opts.n > 0 ? opts.n : 128;
	const double re = opts.re > 0 ? opts.re : 100.0;
	const double tol = opts.extraDouble("tol", 1e-6);
	const double tMax = opts.extraDouble("t-max", 200.0);
	SolverDef d;
	d.grid.dim = 2;
	d.grid.nx = d.grid.ny = n;
	d.grid.lx = d.grid.ly = 1.0;
	for (auto& b : d.bc)
		b.type = BcType::Wall;
	d.bc[int(Face::YMax)].wall_velocity_W = {1.0, 0.0, 0.0};
	d.nu = 1.0 / re;
	d.cfl = opts.extraDouble("cfl", 0.5);
	d.implicit_viscosity = opts.extraInt("implicit", 0) != 0;
	numerics::applyOptions(d, opts);
	d.threads = opts.threads;
	Solver s(d);
	const Grid& g = s.grid();

	std::vector<double> prevU, prevV;
	wb::fluid_cases::StepClock clock;
	double residual = -1.0;
	long steps = 0;
	const long check = 50;
	bool steady = false;
	while (opts.steps >= 0 ? steps < opts.steps : s.time() < tMax)
	{
		if (opts.steps < 0 && steps % check == 0)
		{
			prevU = s.u().raw();
			prevV = s.v().raw();
		}
		clock.time([&] { s.step(opts.dt); });
		++steps;
		if (opts.steps < 0 && steps % check == 0)
		{
			// max |du/dt| over the last `check` steps
			double m = 0.0;
			for (std::size_t q = 0; q < prevU.size(); ++q)
				m = std::max({m, std::fabs(s.u().raw()[q] - prevU[q]), std::fabs(s.v().raw()[q] - prevV[q])});
			residual = m / (check * s.lastDt());
			if (residual < tol)
			{
				steady = true;
				break;
			}
		}
	}
	// centrelines
	std::vector<std::vector<double>> urows, vrows;
	urows.push_back({0.0, 0.0});
	for (int j = 0; j < g.ny; ++j)
	{
		const double p[3] = {0.5, g.yc(j), 0.0};
		double uvw[3];
		s.sampleVelocity(p, uvw, 1);
		urows.push_back({g.yc(j), uvw[0]});
	}
	urows.push_back({1.0, 1.0});
	vrows.push_back({0.0, 0.0});
	for (int i = 0; i < g.nx; ++i)
	{
		const double p[3] = {g.xc(i), 0.5, 0.0};
		double uvw[3];
		s.sampleVelocity(p, uvw, 1);
		vrows.push_back({g.xc(i), uvw[1]});
	}
	vrows.push_back({1.0, 0.0});
	writeCsv(opts.path("u_centerline.csv"), {"y", "u"}, urows);
	writeCsv(opts.path("v_centerline.csv"), {"x", "v"}, vrows);

	const int table = ghia::tableIndex(re);
	result.set("advection", numerics::advectionName(d.advection));
	result.set("re", re);
	result.set("n", double(n));
	result.set("cells", double(g.cells()));
	result.set("steps", double(steps));
	clock.report(result, double(g.cells()), steps);
	result.set("t_end", s.time());
	result.setBool("steady", steady);
	result.setBool("implicit_viscosity", d.implicit_viscosity);
	result.set("steady_residual", residual);
	result.set("max_divergence_h", s.maxDivergence() * g.dx);
	if (table >= 0)
	{
		double du = 0.0, dv = 0.0;
		std::vector<std::vector<double>> rows;
		for (int q = 0; q < ghia::kPoints; ++q)
		{
			const double pu[3] = {0.5, ghia::kY[q], 0.0}, pv[3] = {ghia::kX[q], 0.5, 0.0};
			double a[3], b[3];
			s.sampleVelocity(pu, a, 1);
			s.sampleVelocity(pv, b, 1);
			du = std::max(du, std::fabs(a[0] - ghia::kU[table][q]));
			if (ghia::vUsable(table, q))
				dv = std::max(dv, std::fabs(b[1] - ghia::kV[table][q]));
			rows.push_back({ghia::kY[q], a[0], ghia::kU[table][q], ghia::kX[q], b[1], ghia::kV[table][q]});
		}
		writeCsv(opts.path("ghia.csv"), {"y", "u", "u_ghia", "x", "v", "v_ghia"}, rows);
		result.set("ghia_max_du", du);
		result.set("ghia_max_dv", dv);
	}
	if (opts.extraInt("vtk", 0))
		s.writeVtk(opts.path("cavity.vtk"), true);
}
