// wb_fluid cylinder: 2D circular cylinder at Re 100 with immersed boundaries.
//
//   wb_fluid cylinder [--n 24] [--re 100] [--t-end 120] [--length 25] [--height 20]
//                     [--confined 1] [--iterations 3] [--retraction 0.3] [--kernel roma|peskin|hat]
//                     [--wall no-slip|slip]
//                     [--steps K] [--dt DT] --out DIR
//
// Unconfined (default): D = 1 m, U = 1 m/s, nu = U D / Re, box x in [-8, length - 8] D,
// y in [-height/2, height/2] D, uniform inflow, convective outflow, free-slip sides. The cylinder
// spins at w = U/D for t < 5 D/U to trigger the shedding, then is held at rest.
// Confined (--confined 1): Schaefer & Turek (1996) benchmark 2D-2: channel 2.2 x 0.41 m, D = 0.1 m
// at (0.2, 0.2), parabolic inflow with mean 1 m/s (max 1.5 m/s), no-slip walls, nu = 1e-3 m^2/s.
// Figures: cd_mean (over whole lift cycles), cl_amplitude (half the mean peak-to-peak), strouhal,
// plus cd_max/cl_max (confined reference values), and forces.csv, cylinder_forces.png.
#include "ibm_cases_common.h"

#include <cstdio>

using namespace wb::fluid;
namespace ic = wb::fluid_cases::ibm;

WB_FLUID_CASE(runCylinder, "cylinder", "2D cylinder at Re 100, immersed (--n D/dx, default 24)",
              wb::fluid_cases::join({{{"confined", "0|1", "1: the Schaefer-Turek 2D-2 channel (default 0)"},
                                      {"t-end", "T", "end time in D/U (default 120; confined 8)"},
                                      {"length", "X", "box length in D, unconfined (default 25)"},
                                      {"height", "Y", "box height in D, unconfined (default 20)"}},
                                     ic::bodyOptions(), wb::fluid_cases::numerics::options()}))
{
	const bool confined = opts.extraInt("confined", 0) != 0;
	const int n = opts.n > 0 ? opts.n : 24;
	const double re = opts.re > 0.0 ? opts.re : 100.0;
	const double D = confined ? 0.1 : 1.0;
	const double U = 1.0;  // mean inflow speed (confined: channel mean)
	const double tEnd = ic::positiveOption(opts, "t-end", confined ? 8.0 : 120.0);

	SolverDef def;
	def.grid.dim = 2;
	const double dx = D / n;
	Eigen::Vector3d centre;
	if (confined)
	{
		def.grid.lx = 2.2;
		def.grid.ly = 0.41;
		// the Schaefer-Turek channel is 22 D x 4.1 D: only n with 4.1 n whole gives square cells
		if (!ic::isWholeCellCount(4.1 * n))
			throw InputError("--n = " + std::to_string(n) + " is out of range for --confined 1: the 0.41 m channel must be a "
			                 "whole number of cells, 4.1 n (here " + ic::shown(4.1 * n) + "); use a multiple of 10");
		def.grid.nx = 22 * n;
		def.grid.ny = int(std::lround(4.1 * n));
		def.grid.origin_F = {0.0, 0.0, 0.0};
		for (auto& bc : def.bc)
			bc.type = BcType::Wall;
		def.bc[0].type = BcType::Inflow;
		def.bc[1].type = BcType::Outflow;
		const double H = 0.41, Um = 1.5 * U;
		def.bc[0].inflow_plane = [H, Um](InflowPlane& p)
		{
			for (int a = 0; a < p.n1; ++a)
			{
				const double y = p.c1[a];
				p.un[a] = 4.0 * Um * y * (H - y) / (H * H);  // Schaefer & Turek (1996) inflow
				p.ut1[a] = 0.0;
				if (p.ut2)
					p.ut2[a] = 0.0;
			}
		};
		centre = Eigen::Vector3d(0.2, 0.2, 0.0);
	}
	else
	{
		const double length = ic::positiveOption(opts, "length", 25.0);
		const double height = ic::positiveOption(opts, "height", 20.0);
		def.grid.lx = length * D;
		def.grid.ly = height * D;
		def.grid.nx = ic::wholeCells("--length", length, n);
		def.grid.ny = ic::wholeCells("--height", height, n);
		def.grid.origin_F = {-8.0 * D, -0.5 * height * D, 0.0};
		ic::tunnelBoundaries(def, U);
		centre = Eigen::Vector3d::Zero();
	}
	def.nu = U * D / re;
	def.rho = 1.0;
	def.threads = opts.threads;
	wb::fluid_cases::numerics::applyOptions(def, opts);
	Solver solver(def);
	if (confined)
	{
		solver.u().fill(0.0);
		solver.applyBoundaryConditions();
		solver.projectInitial();
		solver.applyBoundaryConditions();
	}
	else
		ic::uniformStart(solver, U);

	IbmParams ip = ic::ibmParamsFromOptions(opts);
	ImmersedBoundary ibm = makeImmersedBoundary(solver, ip);
	BodyDef body;
	body.name = "cylinder";
	body.shape.kind = ShapeKind::Circle;
	body.shape.radius = 0.5 * D;
	body.shape.retraction = opts.extraDouble("retraction", 0.3) * dx;
	body.shape.wall = ic::wallFromOptions(opts, WallCondition::NoSlip);
	body.state.p_GB = centre;
	const double spinUntil = confined ? 0.0 : 5.0 * D / U;
	if (spinUntil > 0.0)
		body.state.w_WB = Eigen::Vector3d(0.0, 0.0, U / D);
	const int id = ibm.addBody(body);
	attachToSolver(solver, ibm);

	const double q = 0.5 * def.rho * U * U;
	std::vector<double> t, cd, cl, slip;
	wb::fluid_cases::StepClock clock;
	long steps = 0;
	bool spinning = spinUntil > 0.0;
	while (opts.steps >= 0 ? steps < opts.steps : solver.time() < tEnd)
	{
		if (spinning && solver.time() >= spinUntil)
		{
			RigidState s = ibm.state(id);
			s.w_WB.setZero();
			ibm.updateBody(id, s);
			spinning = false;
		}
		clock.time([&] { solver.step(opts.dt); });
		++steps;
		const BodyLoads& L = ibm.loads(id);
		t.push_back(solver.time());
		cd.push_back(L.F_W.x() / (q * D));
		cl.push_back(L.F_W.y() / (q * D));
		slip.push_back(L.slipAfter / U);
	}

	// averages over whole lift cycles in the second half of the run
	const double tAvg = t.empty() ? 0.0 : 0.5 * t.back();
	std::size_t i0 = 0;
	while (i0 < t.size() && t[i0] < tAvg)
		++i0;
	const std::vector<double> up = ic::upCrossings(t, cl, i0);
	double cdMean = std::nan(""), clAmp = std::nan(""), st = std::nan(""), clRms = std::nan("");
	double cdMax = std::nan(""), clMax = std::nan("");
	if (up.size() >= 3)
	{
		const double ta = up.front(), tb = up.back();
		const double period = (tb - ta) / double(up.size() - 1);
		st = D / (period * U);
		double s = 0.0, w = 0.0, s2 = 0.0, mx = -1e300, mn = 1e300, cdx = -1e300;
		for (std::size_t i = 1; i < t.size(); ++i)
			if (t[i] > ta && t[i] <= tb)
			{
				const double dt = t[i] - t[i - 1];
				s += cd[i] * dt;
				s2 += cl[i] * cl[i] * dt;
				w += dt;
				mx = std::max(mx, cl[i]);
				mn = std::min(mn, cl[i]);
				cdx = std::max(cdx, cd[i]);
			}
		cdMean = s / w;
		clRms = std::sqrt(s2 / w);
		clAmp = 0.5 * (mx - mn);
		clMax = mx;
		cdMax = cdx;
	}
	std::vector<std::vector<double>> rows;
	for (std::size_t i = 0; i < t.size(); ++i)
		rows.push_back({t[i], cd[i], cl[i], slip[i]});
	writeCsv(opts.path("forces.csv"), {"t", "cd", "cl", "slip_over_U"}, rows);
	ic::plotHistory(opts.path("cylinder_forces.png"),
	                confined ? "cylinder, Schaefer-Turek 2D-2" : "cylinder Re " + std::to_string(int(re)), t,
	                {cd, cl}, {"C_D", "C_L"}, confined ? "t (s)" : "t U / D", 0.25 * solver.time());

	result.set("cells", double(solver.grid().cells()));
	result.set("steps", double(steps));
	clock.report(result, double(solver.grid().cells()), steps);
	result.set("cd_mean", cdMean);
	result.set("cl_amplitude", clAmp);
	result.set("strouhal", st);
	result.set("cl_rms", clRms);
	result.set("cd_max", cdMax);
	result.set("cl_max", clMax);
	result.set("cycles_averaged", up.size() >= 2 ? double(up.size() - 1) : 0.0);
	result.set("advection", wb::fluid_cases::numerics::advectionName(def.advection));
	result.set("wall", ic::wallName(body.shape.wall));
	result.set("re", re);
	result.set("d_over_dx", double(n));
	result.set("confined", confined ? "schaefer-turek-2d-2" : "unconfined");
	result.set("blockage", D / def.grid.ly);
	result.set("t_end", solver.time());
	result.set("markers", double(ibm.markers(id).size()));
	result.set("slip_after_forcing_max", slip.empty() ? 0.0 : *std::max_element(slip.begin() + i0, slip.end()));
	result.set("slip_after_projection", projectedSlip(solver, ibm, id) / U);
}
