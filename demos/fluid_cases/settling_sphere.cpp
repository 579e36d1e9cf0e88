// wb_fluid settling-sphere: a sphere released from rest in a closed box of fluid, through the same
// coupling as a debris flight: a Bullet sphere (gravity, contact with the bottom) and the coupled
// CFD model (wb::cfd::CfdAeroModel) in a box fixed in the world with no-slip walls, the sphere's
// markers no-slip, the fluid inside it integrated (Kempe & Froehlich 2012), Crank-Nicolson
// viscosity and central advection (a low-Reynolds-number flow, no subgrid model).
//
//   wb_fluid settling-sphere [--case E1|E2|E3|E4] [--diameter D] [--density-particle RHO_P]
//                            [--density-fluid RHO_F] [--viscosity MU] [--box LX,LY,LZ]
//                            [--release-height H] [--n CELLS_PER_DIAMETER] [--t-end T]
//                            [--coupling explicit|implicit] [--internal-fluid integrated|rigid]
//                            [--retraction 0.3]
//                            [--threads T] --out DIR
//
// Defaults: ten Cate et al. (2002, Phys. Fluids 14, 4012) case E4: D = 15 mm, rho_p = 1120 kg/m^3,
// rho_f = 960 kg/m^3, mu = 0.058 Pa s, a 100 x 100 x 160 mm box (x, z horizontal; y up, the 160 mm
// height), the centre released 127.5 mm above the bottom, 15 cells per diameter, 1.5 s. --case Ek
// takes the fluid of case Ek (E1: 970 kg/m^3, 0.373 Pa s; E2: 965, 0.212; E3: 962, 0.113; E4: 960,
// 0.058), whose measured terminal velocity u_inf (0.038, 0.060, 0.091, 0.128 m/s) the summary
// compares with. Explicit options override the case.
// Outputs: velocity.csv (t [s], y [m], v [m/s], the settling velocity -v_y), settling_sphere.png
// (v(t) against the measured u_inf), summary.json with u_terminal (the largest settling speed, m/s),
// re_terminal = rho_f u_terminal D / mu, the reference u_inf and the relative error, the coupling's
// counters and cost.
#include "ibm_cases_common.h"

#include "coupled_case.h"

#include <sstream>

namespace {

namespace ic = wb::fluid_cases::ibm;

// ten Cate et al. (2002) Table 1: fluid density [kg/m^3], viscosity [Pa s], measured u_inf [m/s]
struct TenCate
{
	const char* name;
	double rho_f, mu, u_inf, re;
};
const TenCate kTenCate[4] = {
	{"E1", 970.0, 0.373, 0.038, 1.5},
	{"E2", 965.0, 0.212, 0.060, 4.1},
	{"E3", 962.0, 0.113, 0.091, 11.6},
	{"E4", 960.0, 0.058, 0.128, 31.9},
};

btVector3 boxOption(const wb::fluid_cases::FluidCaseOptions& opts, const btVector3& fallback)
{
	if (!opts.has("box"))
		return fallback;
	const std::vector<double> v =
	    wb::fluid_cases::positiveSizes("box", opts.extraString("box", ""), 3, "sizes > 0 m, e.g. 0.1,0.16,0.1");
	return btVector3(v[0], v[1], v[2]);
}

}  // namespace

WB_FLUID_CASE(runSettlingSphere, "settling-sphere",
              "a sphere settling in a closed box through the Bullet coupling, ten Cate et al. (2002) (--n cells per D, default 15)",
              {{"case", "E1|E2|E3|E4", "ten Cate et al.'s fluid (default E4)"},
               {"diameter", "D", "sphere diameter [m] (default 0.015)"},
               {"density-particle", "RHO", "sphere density [kg/m^3] (default 1120)"},
               {"density-fluid", "RHO", "fluid density [kg/m^3] (default: the case's)"},
               {"viscosity", "MU", "dynamic viscosity [Pa s] (default: the case's)"},
               {"box", "X,Y,Z", "the closed box [m] (default 0.1,0.16,0.1)"},
               {"release-height", "H", "initial height of the centre [m] (default 0.1275)"},
               {"t-end", "T", "end time [s] (default 1.5)"},
               {"fft", "measure|estimate", "FFTW planning (default measure)"},
               {"coupling", "explicit|implicit", "fluid-body coupling (default explicit)"},
               {"internal-fluid", "integrated|rigid", "the fluid inside the sphere (default integrated)"},
               {"retraction", "R", "edge retraction of the markers in cells (default 0.3)"}})
{
	const std::string caseName = opts.extraChoice("case", "E4", {"E1", "E2", "E3", "E4"});
	const TenCate& tc = kTenCate[caseName[1] - '1'];
	const double D = ic::positiveOption(opts, "diameter", 0.015);
	const double rhoP = ic::positiveOption(opts, "density-particle", 1120.0);
	const double rhoF = ic::positiveOption(opts, "density-fluid", tc.rho_f);
	const double mu = ic::positiveOption(opts, "viscosity", tc.mu);
	const btVector3 box = boxOption(opts, btVector3(0.1, 0.16, 0.1));
	const double H = ic::positiveOption(opts, "release-height", 0.1275);
	const int n = opts.n > 0 ? opts.n : 15;
	const double tEnd = ic::positiveOption(opts, "t-end", 1.5);
	if (!(H - 0.5 * D > 0 && H + 0.5 * D < box.y()))
		throw wb::fluid::InputError("--release-height = " + ic::shown(H) + " m is out of range: the sphere must start inside the box (" +
		                            ic::shown(0.5 * D) + " m to " + ic::shown(box.y() - 0.5 * D) + " m)");
	// the preset's reference holds only for its own fluid and sphere
	const bool reference = !opts.has("diameter") && !opts.has("density-particle") && !opts.has("density-fluid") &&
	                       !opts.has("viscosity");

	wb::cfd::CfdModelDef def;
	def.dim = 3;
	def.cells_per_length = n;
	def.box = box / D;
	def.box_mode = wb::cfd::BoxMode::Fixed;
	def.box_origin_W = btVector3(-0.5 * box.x(), 0.0, -0.5 * box.z());
	def.wall = wb::fluid::WallCondition::NoSlip;
	def.kinematic_viscosity = mu / rhoF;
	def.advection = wb::fluid::Advection::Central;
	def.les = wb::fluid::SgsModel::None;
	def.implicit_viscosity = true;
	def.threads = opts.threads;
	def.fft_measure = opts.extraChoice("fft", "measure", {"measure", "estimate"}) == "measure";
	def.coupling = opts.extraChoice("coupling", "explicit", {"explicit", "implicit"}) == "explicit" ? wb::cfd::Coupling::Explicit
	                                                                                               : wb::cfd::Coupling::Implicit;
	def.internal_fluid = opts.extraChoice("internal-fluid", "integrated", {"integrated", "rigid"}) == "integrated"
	                         ? wb::fluid::InternalFluid::Integrated
	                         : wb::fluid::InternalFluid::Rigid;
	def.retraction = opts.extraDouble("retraction", 0.3);

	// the Bullet world: gravity, the box's bottom as the ground, the sphere at rest
	wb::DebrisDef sd;
	sd.shape = wb::BodyShape::sphere(0.5 * D);
	sd.density = rhoP;
	sd.x_WP = btVector3(0, H, 0);
	wb::fluid_cases::CoupledRun run(def, sd, rhoF, 9.81, 0.0);

	// steps of the fluid's CFL-limited length; the flight ends at the bottom or at --t-end
	std::vector<double> ts{0.0}, ys{H}, vs{0.0};
	wb::fluid_cases::StepClock clock;
	long steps = 0;
	double uMax = 0.0, tMax = 0.0;
	while (run.time() < tEnd - 1e-12 && !run.touched() && (opts.steps < 0 || steps < opts.steps))
	{
		clock.time([&] { run.step(opts.dt, tEnd - run.time()); });
		++steps;
		const btVector3 x = run.body()->getCenterOfMassPosition(), v = run.body()->getLinearVelocity();
		ts.push_back(run.time());
		ys.push_back(x.y());
		vs.push_back(-v.y());
		if (-v.y() > uMax)
		{
			uMax = -v.y();
			tMax = run.time();
		}
	}
	std::vector<std::vector<double>> rows;
	for (std::size_t k = 0; k < ts.size(); ++k)
		rows.push_back({ts[k], ys[k], vs[k]});
	wb::fluid::writeCsv(opts.path("velocity.csv"), {"t", "y", "v"}, rows);
	std::vector<double> ref(ts.size(), reference ? tc.u_inf : std::nan(""));
	ic::plotHistory(opts.path("settling_sphere.png"), "settling sphere, ten Cate " + caseName + ", D/h = " + std::to_string(n), ts,
	                reference ? std::vector<std::vector<double>>{vs, ref} : std::vector<std::vector<double>>{vs},
	                reference ? std::vector<std::string>{"settling velocity [m/s]", "measured u_inf (ten Cate 2002)"}
	                          : std::vector<std::string>{"settling velocity [m/s]"},
	                "t [s]", -1e300, "settling velocity [m/s]");
	const wb::cfd::CfdStats& st = run.model().stats();
	const std::size_t cells = run.model().cellsPerBox();
	result.set("case", caseName);
	result.set("cells", double(cells));
	result.set("steps", double(steps));
	clock.report(result, double(cells), steps);
	result.set("diameter", D);
	result.set("density_particle", rhoP);
	result.set("density_fluid", rhoF);
	result.set("viscosity", mu);
	result.set("cells_per_diameter", double(n));
	result.set("coupling", def.coupling == wb::cfd::Coupling::Explicit ? "explicit" : "implicit");
	result.set("internal_fluid", def.internal_fluid == wb::fluid::InternalFluid::Integrated ? "integrated" : "rigid");
	result.set("retraction_cells", def.retraction);
	result.set("u_terminal", uMax);
	result.set("t_terminal", tMax);
	result.set("re_terminal", rhoF * uMax * D / mu);
	result.set("u_inf_measured", reference ? tc.u_inf : std::nan(""));
	result.set("u_terminal_error", reference ? uMax / tc.u_inf - 1.0 : std::nan(""));
	result.set("t_end", run.time());
	result.setBool("touched_bottom", run.touched());
	result.set("fluid_steps", double(st.fluid_steps));
	result.set("coupling_iterations", double(st.iterations));
	result.set("coupling_iterations_max", double(st.max_iterations_used));
}
