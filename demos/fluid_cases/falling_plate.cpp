// wb_fluid falling-plate: a 2D plate falling freely from rest through a quiescent fluid (Andersen,
// Pesavento & Wang 2005 type), through the Bullet coupling: a planar Bullet box (the plate, thickness
// included) and the coupled CFD model in a box that follows it down (the relative flow leaves through
// its top), the plate's markers no-slip, the fluid inside it integrated, QUICK advection without a
// subgrid model. Its broadside added mass is about 2.3 times its mass, so it needs the implicit
// (sub-iterated, Aitken-relaxed) coupling; --coupling explicit is refused (it diverges on this body).
//
//   wb_fluid falling-plate [--chord 1] [--thickness 0.125] [--density-ratio 2.7] [--viscosity 1.5e-3]
//                          [--gravity 9.81] [--theta0 11.5] [--n 24] [--box 8,12] [--t-end 20]
//                          [--coupling implicit|explicit] [--tolerance 1e-4] [--threads T] --out DIR
//
// Non-dimensional units with the fluid density 1 (the body's density is --density-ratio) and depth
// 1, as the body-fitted OpenFOAM reference (bench/openfoam/falling_plate,
// docs/validation/falling-plate-openfoam.md): chord l = 1, thickness l/8, nu = 1.5e-3, g = 9.81, the
// chord tilted by theta0 anticlockwise about +Z (the end at +X up). --n: cells per chord; --box: the
// flow box in chords (x, y), the plate a third of it from the bottom, centred across.
// Outputs: trajectory.csv (t, x, y, theta_deg, u, v, omega: the centre, the chord's angle from +X
// anticlockwise and unwrapped, the velocities; the OpenFOAM reference's columns), falling_plate.png
// (theta and the velocities against t), summary.json (the coupling's iterations per step, the mean
// descent speed over the second half, cost).
#include "coupled_case.h"
#include "ibm_cases_common.h"

#include <sstream>

namespace {

namespace ic = wb::fluid_cases::ibm;

btVector3 boxInChords(const wb::fluid_cases::FluidCaseOptions& opts)
{
	const std::vector<double> v =
	    wb::fluid_cases::positiveSizes("box", opts.extraString("box", "8,12"), 2, "sizes > 0 in chords, e.g. 8,12");
	return btVector3(v[0], v[1], 1.0);
}

}  // namespace

WB_FLUID_CASE(runFallingPlate, "falling-plate",
              "a 2D plate falling freely through still fluid via the Bullet coupling (--n cells per chord, default 24)",
              {{"chord", "L", "chord [m] (default 1)"},
               {"thickness", "H", "thickness in chords (default 0.125)"},
               {"density-ratio", "R", "plate density / fluid density (default 2.7)"},
               {"viscosity", "NU", "kinematic viscosity [m^2/s] (default 1.5e-3)"},
               {"gravity", "G", "gravity [m/s^2] (default 9.81)"},
               {"theta0", "DEG", "initial tilt [deg], in (-90, 90) (default 11.5)"},
               {"t-end", "T", "end time [s] (default 20)"},
               {"box", "X,Y", "the moving fluid box in chords (default 8,12)"},
               {"fft", "measure|estimate", "FFTW planning (default measure)"},
               {"coupling", "implicit|explicit", "fluid-body coupling (default implicit; explicit diverges here)"},
               {"tolerance", "TOL", "implicit coupling tolerance, > 0 (default 1e-4)"},
               {"retraction", "R", "edge retraction of the markers in cells (default 0.3)"}})
{
	const double kPi = 3.14159265358979323846;
	const double l = ic::positiveOption(opts, "chord", 1.0);
	const double h = ic::positiveOption(opts, "thickness", 0.125) * l;
	const double ratio = ic::positiveOption(opts, "density-ratio", 2.7);
	const double nu = ic::positiveOption(opts, "viscosity", 1.5e-3);
	const double g = ic::positiveOption(opts, "gravity", 9.81);
	const double theta0 = opts.extraDouble("theta0", 11.5);
	const double tEnd = ic::positiveOption(opts, "t-end", 20.0);
	const int n = opts.n > 0 ? opts.n : 24;
	if (!(theta0 > -90 && theta0 < 90))
		throw wb::fluid::InputError("--theta0 = " + ic::shown(theta0) + " deg is out of range: must be in (-90, 90) deg");

	wb::cfd::CfdModelDef def;
	def.dim = 2;
	def.cells_per_length = n;
	def.box = boxInChords(opts);
	def.wall = wb::fluid::WallCondition::NoSlip;
	def.kinematic_viscosity = nu;
	def.advection = wb::fluid::Advection::Quick;
	def.les = wb::fluid::SgsModel::None;
	def.ground = false;
	def.threads = opts.threads;
	def.fft_measure = opts.extraChoice("fft", "measure", {"measure", "estimate"}) == "measure";
	def.coupling = opts.extraChoice("coupling", "implicit", {"implicit", "explicit"}) == "implicit" ? wb::cfd::Coupling::Implicit
	                                                                                               : wb::cfd::Coupling::Explicit;
	def.tolerance = ic::positiveOption(opts, "tolerance", 1e-4);
	def.retraction = opts.extraDouble("retraction", 0.3);

	// the plate: a planar Bullet box of the plate's size and density (unit depth), tilted by theta0
	wb::DebrisDef pd;
	pd.shape = wb::BodyShape::box(btVector3(l, h, 1.0));
	pd.density = ratio;  // the fluid density is 1
	pd.q_WP = btQuaternion(btVector3(0, 0, 1), theta0 * kPi / 180.0);
	pd.planar = true;
	pd.ccd = false;
	wb::fluid_cases::CoupledRun run(def, pd, 1.0, g, -1e9);

	std::vector<std::vector<double>> rows;
	std::vector<double> ts, thetas, us, vs;
	double thetaPrev = theta0, turns = 0.0;
	auto record = [&]() {
		const btTransform& X = run.body()->getCenterOfMassTransform();
		const btMatrix3x3& R = X.getBasis();
		double th = std::atan2(R[1][0], R[0][0]) * 180.0 / kPi + 360.0 * turns;
		// unwrap
		while (th - thetaPrev > 180.0)
		{
			th -= 360.0;
			turns -= 1.0;
		}
		while (th - thetaPrev < -180.0)
		{
			th += 360.0;
			turns += 1.0;
		}
		thetaPrev = th;
		const btVector3 v = run.body()->getLinearVelocity(), w = run.body()->getAngularVelocity();
		rows.push_back({run.time(), X.getOrigin().x(), X.getOrigin().y(), th, v.x(), v.y(), w.z()});
		ts.push_back(run.time());
		thetas.push_back(th);
		us.push_back(v.x());
		vs.push_back(v.y());
	};
	record();
	wb::fluid_cases::StepClock clock;
	long steps = 0;
	while (run.time() < tEnd - 1e-12 && (opts.steps < 0 || steps < opts.steps))
	{
		clock.time([&] { run.step(opts.dt, tEnd - run.time()); });
		++steps;
		record();
	}
	wb::fluid::writeCsv(opts.path("trajectory.csv"), {"t", "x", "y", "theta_deg", "u", "v", "omega"}, rows);
	std::vector<double> th10;
	for (double th : thetas)
		th10.push_back(th / 45.0);
	ic::plotHistory(opts.path("falling_plate.png"), "falling plate, " + std::to_string(n) + " cells per chord", ts, {th10, us, vs},
	                {"theta / 45 deg", "u", "v"}, "t", -1e300, "theta / 45 deg, velocity");
	// the mean descent speed over the second half of the run
	double y0 = 0, y1 = 0, t0 = 0, t1 = 0;
	for (const auto& r : rows)
		if (r[0] >= 0.5 * run.time())
		{
			y0 = r[2];
			t0 = r[0];
			break;
		}
	y1 = rows.back()[2];
	t1 = rows.back()[0];
	const wb::cfd::CfdStats& st = run.model().stats();
	result.set("cells", double(run.model().cellsPerBox()));
	result.set("steps", double(steps));
	clock.report(result, double(run.model().cellsPerBox()), steps);
	result.set("coupling", def.coupling == wb::cfd::Coupling::Implicit ? "implicit" : "explicit");
	result.set("cells_per_chord", double(n));
	result.set("mass_per_depth", run.debris().mass());
	result.set("added_mass_ratio_broadside", kPi * l * l / 4.0 / run.debris().mass());
	result.set("t_end", run.time());
	result.set("descent_speed_second_half", t1 > t0 ? (y0 - y1) / (t1 - t0) : std::nan(""));
	result.set("theta_end_deg", thetas.back());
	result.set("fluid_steps", double(st.fluid_steps));
	result.set("coupling_iterations", double(st.iterations));
	result.set("coupling_iterations_per_step", steps > 0 ? double(st.iterations) / double(steps) : std::nan(""));
	result.set("coupling_iterations_max", double(st.max_iterations_used));
}
