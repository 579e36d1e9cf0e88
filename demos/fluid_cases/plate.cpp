// wb_fluid plate: a square flat plate normal to a uniform stream (3D; --dim 2 for the 2D strip),
// LES at high Reynolds number, immersed boundary.
//
//   wb_fluid plate [--dim 3|2] [--n 12|16] [--re 1e5] [--t-end 30|40] [--t-avg 12|15]
//                  [--thickness 0.0254] [--les vreman|wale|none] [--advection central|quick]
//                  [--ti 0.01] [--tl 0.5] [--kick 0.1] [--retraction 0.3] [--iterations 3] [--spacing 1]
//                  [--kernel roma|peskin|hat] [--wall no-slip|slip]
//                  [--length 12|24] [--height 6|20] [--width 6] [--steps K] --out DIR
// (defaults 3D|2D; the 3D defaults are the recorded run E of docs/validation/plate.md)
//
// L = W = 1 m, U = 1 m/s, nu = U L / Re, the plate normal along +X (the wind), centred at the
// origin; box x in [-4, length - 4] L, y in [-height/2, height/2] L, z likewise with width.
// Inflow: U plus synthetic turbulence of intensity ti and integral scale tl L (the
// random-Fourier-mode generator of docs/models/inflow_turbulence.md); ti = 0 gives a uniform inflow, and then the mirror-symmetric
// set-up keeps a symmetric, non-shedding wake (low drag).
// Reference: Cd 1.17-1.18 (Hoerner 1965, thin square plate, high Re);
// OpenFOAM coarse URANS on the same problem 1.31 (docs/validation/plate.md). 2D strip: Cd about
// 1.9-2.0 in experiment, 2D simulations overpredict (2.4-2.9, Najjar & Vanka 1995).
// Figures: cd_mean (time mean for t >= t-avg), cl_mean, cs_mean (side force), cd_rms and
// plate_forces.png, forces.csv.
#include "ibm_cases_common.h"

#include "windborne/fluid/inflow_turbulence.h"
#include "windborne/fluid/les.h"

#include <memory>

using namespace wb::fluid;
namespace ic = wb::fluid_cases::ibm;

WB_FLUID_CASE(runPlate, "plate", "square plate normal to the flow, LES, Re >= 1e5, immersed (--n L/dx)",
              wb::fluid_cases::join({{{"dim", "3|2", "3D plate or 2D strip (default 3)"},
                                      {"t-end", "T", "end time in L/U (default 3D 30, 2D 40)"},
                                      {"t-avg", "T", "start of the averages in L/U (default 3D 12, 2D 15)"},
                                      {"length", "X", "box length in L (default 3D 12, 2D 24)"},
                                      {"height", "Y", "box height in L (default 3D 6, 2D 20)"},
                                      {"width", "Z", "box width in L, 3D (default 6)"},
                                      {"thickness", "T", "plate thickness in L (default 0.0254)"},
                                      {"kick", "A", "start-up pitch kick angle [rad] (default 0.1)"}},
                                     ic::tunnelOptions(), ic::bodyOptions(), wb::fluid_cases::numerics::options()}))
{
	const int dim = opts.extraInt("dim", 3);
	if (dim != 2 && dim != 3)
		throw InputError("--dim = " + std::to_string(dim) + " is out of range: must be 2 or 3");
	const int n = opts.n > 0 ? opts.n : (dim == 3 ? 12 : 16);
	const double re = opts.re > 0.0 ? opts.re : 1e5;
	const double L = 1.0, U = 1.0;
	const double tEnd = ic::positiveOption(opts, "t-end", dim == 3 ? 30.0 : 40.0);
	const double tAvg = opts.extraDouble("t-avg", dim == 3 ? 12.0 : 15.0);
	const double length = ic::positiveOption(opts, "length", dim == 3 ? 12.0 : 24.0);
	const double height = ic::positiveOption(opts, "height", dim == 3 ? 6.0 : 20.0);
	const double width = ic::positiveOption(opts, "width", 6.0);

	SolverDef def;
	def.grid.dim = dim;
	def.grid.lx = length * L;
	def.grid.ly = height * L;
	def.grid.nx = ic::wholeCells("--length", length, n);
	def.grid.ny = ic::wholeCells("--height", height, n);
	if (dim == 3)
	{
		def.grid.lz = width * L;
		def.grid.nz = ic::wholeCells("--width", width, n);
	}
	def.grid.origin_F = {-4.0 * L, -0.5 * height * L, dim == 3 ? -0.5 * width * L : 0.0};
	ic::tunnelBoundaries(def, U);
	// inflow turbulence (the seed: 1 % intensity); it also breaks the mirror symmetry of the set-up,
	// which the discretisation otherwise keeps to round-off (a symmetric, non-shedding wake)
	const auto turbulence = ic::attachInflowTurbulence(def, opts, U, L, n, 0.01);
	const double ti = turbulence ? turbulence->def().intensity : 0.0;
	// central by default: the runs that meet the acceptance band (docs/validation/plate.md); QUICK
	// gives 1.228 against 1.189 at L/12 (run E's set-up)
	const std::string adv = ic::lesTunnelSettings(def, opts, U, L, re, "central");
	Solver solver(def);
	const LesDef les = ic::attachLesFromOptions(solver, opts);
	ic::uniformStart(solver, U);

	IbmParams ip = ic::ibmParamsFromOptions(opts);
	ImmersedBoundary ibm = makeImmersedBoundary(solver, ip);
	BodyDef body;
	body.name = "plate";
	body.shape.kind = ShapeKind::Plate;
	body.shape.size = Eigen::Vector3d(L, opts.extraDouble("thickness", 0.0254) * L, L);
	// edge retraction in cells (docs/models/ibm.md section 2; the cylinder case uses the same 0.3)
	body.shape.retraction = opts.extraDouble("retraction", 0.3) * L / n;
	body.shape.wall = ic::wallFromOptions(opts, WallCondition::NoSlip);
	// body y (the normal) along world +X: rotate by -90 degrees about +Z (chord along world Y)
	body.state.R_WB = Eigen::AngleAxisd(-0.5 * 3.14159265358979323846, Eigen::Vector3d::UnitZ()).toRotationMatrix();
	const int id = ibm.addBody(body);
	attachToSolver(solver, ibm);

	const double A = dim == 3 ? L * L : L;
	const double q = 0.5 * def.rho * U * U;
	std::vector<double> t, cd, cl, cs, h;
	wb::fluid_cases::StepClock clock;
	long steps = 0;
	double slipMax = 0.0;
	// start-up kick: the plate pitches about +Z to kick angle 0.1 rad (w = kick rad/s for 1 s) and
	// back, then stays exactly normal to the flow; it breaks the mirror symmetry that the
	// discretisation keeps otherwise (--kick 0 disables it)
	const double kick = opts.extraDouble("kick", 0.1);
	const Eigen::Matrix3d R0 = body.state.R_WB;
	int phase = kick != 0.0 ? 0 : 2;
	if (phase == 0)
	{
		RigidState s0 = ibm.state(id);
		s0.w_WB = Eigen::Vector3d(0.0, 0.0, kick);
		ibm.updateBody(id, s0);
	}
	while (opts.steps >= 0 ? steps < opts.steps : solver.time() < tEnd)
	{
		const double tk[2] = {1.0 * L / U, 2.0 * L / U};
		if (phase < 2 && solver.time() >= tk[phase] - 1e-12)
		{
			RigidState sk = ibm.state(id);
			sk.w_WB = Eigen::Vector3d(0.0, 0.0, phase == 0 ? -kick : 0.0);
			if (phase == 1)
				sk.R_WB = R0;
			ibm.updateBody(id, sk);
			++phase;
		}
		double dt = opts.dt > 0.0 ? opts.dt : solver.adaptiveDt();
		if (phase < 2 && solver.time() + dt > tk[phase])
			dt = tk[phase] - solver.time();
		clock.time([&] { solver.step(dt); });
		++steps;
		const BodyLoads& Ld = ibm.loads(id);
		t.push_back(solver.time());
		h.push_back(solver.lastDt());
		cd.push_back(Ld.F_W.x() / (q * A));
		cl.push_back(Ld.F_W.y() / (q * A));
		cs.push_back(Ld.F_W.z() / (q * A));
		if (solver.time() > tAvg)
			slipMax = std::max(slipMax, Ld.slipAfter / U);
	}
	double sw = 0.0, sd = 0.0, sl = 0.0, ss = 0.0, sd2 = 0.0;
	for (std::size_t i = 0; i < t.size(); ++i)
		if (t[i] > tAvg)
		{
			sw += h[i];
			sd += cd[i] * h[i];
			sl += cl[i] * h[i];
			ss += cs[i] * h[i];
			sd2 += cd[i] * cd[i] * h[i];
		}
	std::vector<std::vector<double>> rows;
	for (std::size_t i = 0; i < t.size(); ++i)
		rows.push_back({t[i], cd[i], cl[i], cs[i]});
	writeCsv(opts.path("forces.csv"), {"t", "cd", "cl", "cs"}, rows);
	ic::plotHistory(opts.path("plate_forces.png"), dim == 3 ? "square plate normal to the flow" : "2D strip normal to the flow",
	                t, {cd, cl}, {"C_D", "C_L"}, "t U / L", 0.25 * solver.time());
	result.set("cells", double(solver.grid().cells()));
	result.set("steps", double(steps));
	clock.report(result, double(solver.grid().cells()), steps);
	result.set("cd_mean", sw > 0.0 ? sd / sw : std::nan(""));
	result.set("cl_mean", sw > 0.0 ? sl / sw : std::nan(""));
	result.set("cs_mean", sw > 0.0 ? ss / sw : std::nan(""));
	result.set("cd_rms", sw > 0.0 ? std::sqrt(sd2 / sw) : std::nan(""));
	result.set("averaged_time", sw);
	result.set("dim", double(dim));
	result.set("re", re);
	result.set("l_over_dx", double(n));
	result.set("les", sgsModelName(les.model));
	result.set("inflow_intensity", ti);
	result.set("retraction_cells", body.shape.retraction * n / L);
	result.set("advection", adv);
	result.set("wall", ic::wallName(body.shape.wall));
	result.set("markers", double(ibm.markers(id).size()));
	result.set("slip_after_forcing_max", slipMax);
}
