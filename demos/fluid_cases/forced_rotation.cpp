// wb_fluid forced-rotation: a flat plate spun about its span axis (world +Z) at a prescribed
// rate in a uniform stream, the seed's forced-rotation procedure (Kakimpa et al. 2012 Sect. 4.2.1,
// Figs 6-7). wb_fluid free-rotation (end of this file): the same plate free to turn about that axis.
//
//   wb_fluid forced-rotation [--omega-star 0.75] [--dim 2|3] [--n 24|12] [--re 1e5]
//                            [--thickness 0.0254] [--cycles 2] [--transient 1]
//                            [--les vreman|wale|none] [--advection quick|central] [--retraction 0.3]
//                            [--wall slip|no-slip]
//                            [--kernel roma|peskin|hat] [--iterations 3] [--forcing-passes 1]
//                            [--upstream 6|3] [--length 20|9] [--height 12|6] [--width 4] [--span 1]
//                            [--ti 0] [--tl 0.5] [--z-shift 0]
//                            [--sweep 1 [--omega-list 0.1,0.25,...]] [--fft measure|estimate]
//                            [--phase-bins 12] [--checkpoint-every K] [--restart FILE] --out DIR
//
// Defaults (2D|3D): QUICK advection, the closer of the two schemes to a body-fitted reference
// (docs/validation/forced-rotation.md, "Method"), and a 0.3-cell edge retraction; in 3D L/12 in
// the 9 L x 6 L x 4 L box. The plate is a slip wall (bodies.h WallCondition: its markers impose the
// normal velocity only), which brings the 3D moment at omega* 0.4 and the 2D moment at L/24-L/48 to
// a body-fitted reference's (same page, "3D square plate, slip wall"); --advection central,
// --retraction 0 and --wall no-slip select the other numerics of that page.
// L = 1 m chord, U = 1 m/s, omega = omega* U / L > 0 (counter-clockwise about +Z). In 3D the span
// is W = --span L (default 1: the square plate; at most --width). --span equal to --width makes
// the plate span the whole box with periodic Z faces: the infinite strip, the 3D version of the
// 2D case, with no tips (markers evenly spaced across the period, the span edges not retracted).
// The inflow is uniform unless --ti I > 0 adds synthetic turbulence of intensity I and integral
// scale --tl L (as the plate case; the seed's inlet has I = 1 %). Without it a strip stays uniform
// along Z to round-off, i.e. it computes the 2D flow. --z-shift S (3D, cells in [0, 1)) moves the
// plate by S dx along Z from the box centre (a cell face when --width x --n is even): the tips'
// position in their cells, which the rotation never changes and which moves the 3D moment by up to
// 0.013 at 12-16 cells per chord (data/validation/forced-rotation/runs.md, "Where the tips sit in
// their cell").
// Coefficients as docs/models/static-coefficients.md with the wind w = +X: C_D = F_x / (q A),
// C_L = F_y / (q A) (lift along Z x w = +Y), C_M = M_z / (q A L), q = rho U^2 / 2, A = L W
// (2D: A = L per unit depth), and the side force C_S = F_z / (q A) (0 in 2D and while the flow
// keeps its mirror symmetry in Z). forces.csv holds t, cd, cl, cm, cs per step. Means and rms
// (sqrt of the mean square, which includes the mean, as docs/models/static-coefficients.md) are time averages
// over whole rotations after the transient ones, C_S's among them (cs_mean, cs_rms); a single run
// also reports the mean C_M of each measured rotation (cm_per_rotation) and the standard error of
// their mean (cm_mean_stderr), the scatter the sign of C_M must be read against, and
// phase.csv / forced_rotation_phase.png: the window means of C_D, C_L, C_M in --phase-bins
// (default 12) equal bins of the angle of attack alpha = omega t mod 180 deg, the angle from the
// wind (+X) to the chord (0 edge-on at t = 0, 90 broadside), as the seed's Fig. 9 plots them.
// The sweep also writes coefficients.csv in the docs/models/static-coefficients.md table format, where the
// mean lift is the Magnus-sense magnitude (CL_mean = -s C_L,mean with s = sgn omega = +1) and
// the mean moment is s C_M,mean.
// A single run with --checkpoint-every K writes DIR/checkpoint.bin (atomically) every K steps: the
// solver, the plate and this case's histories and sums. --restart FILE continues such a run (same
// options and --threads) and ends with the same forces.csv and figures, bit for bit, as the run
// that was never stopped (timings excepted: they add the first part's).
#include "ibm_cases_common.h"
#include "plate_rig.h"

#include "windborne/fluid/les.h"

#include <array>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>

using namespace wb::fluid;
namespace ic = wb::fluid_cases::ibm;
using namespace wb::fluid_cases::rig;

namespace {

const double kPi = 3.14159265358979323846;

struct RotationResult
{
	double omegaStar = 0.0;
	double cdMean = 0.0, clMean = 0.0, cmMean = 0.0, cdRms = 0.0, clRms = 0.0, cmRms = 0.0;
	// mean and rms side-force coefficient C_S = F_z / (q A) over the window: both 0 while the flow
	// keeps its Z symmetry (a plate placed symmetrically in the grid, uniform inflow)
	double csMean = 0.0, csRms = 0.0;
	double cycles = 0.0;
	long steps = 0;
	std::size_t cells = 0;
	wb::fluid_cases::StepClock clock;  // the solver steps only
	double slipMax = 0.0;
	// max over the markers of |U_body - I u| / U on the projected field, after every step of the
	// window: its maximum and its time mean (the no-slip the projection leaves)
	double slipProjMax = 0.0, slipProjMean = 0.0;
	int passes = 1;  // SolverDef::forcing_passes of the run
	RigSettings settings;  // the rig's plate and inflow settings
	std::vector<double> t, cd, cl, cm, cs;  // per step; cs is 0 in 2D
	// mean C_M of each measured rotation, and the standard error of their mean (NaN below two)
	std::vector<double> cmPerRotation;
	double cmStdErr = 0.0;
	// phase means of C_D, C_L, C_M over the window, bins of the angle of attack (phaseMeans)
	std::vector<double> alphaDeg, cdPhase, clPhase, cmPhase;
};

// Time-weighted sums of a per-step load over equal bins of time: bin k is [t0 + k dT, t0 + (k + 1) dT)
// [s], folded onto slot k mod n. Step i covers (t[i-1], t[i]] (t[-1] = 0) with its mean load c[i];
// only its part inside the window [tA, tB] counts (tA >= t0), split exactly between the bins it
// crosses. Fills sum[slot] (load x s) and w[slot] (s), each of size n.
void binnedSums(const std::vector<double>& t, const std::vector<double>& c, double tA, double tB, double t0,
                double dT, int n, std::vector<double>& sum, std::vector<double>& w)
{
	sum.assign(n, 0.0);
	w.assign(n, 0.0);
	double prev = 0.0;
	for (std::size_t i = 0; i < t.size(); ++i)
	{
		const double a = std::max(prev, tA), b = std::min(t[i], tB);
		prev = t[i];
		if (!(b > a))
			continue;
		const long k0 = long(std::floor((a - t0) / dT)), k1 = long(std::floor((b - t0) / dT));
		for (long k = k0; k <= k1; ++k)
		{
			const double lo = std::max(a, t0 + double(k) * dT), hi = std::min(b, t0 + double(k + 1) * dT);
			if (hi > lo)
			{
				sum[k % n] += c[i] * (hi - lo);
				w[k % n] += hi - lo;
			}
		}
	}
}

// Means of c over the rotations [tA + k P, tA + (k + 1) P], k < round((tB - tA) / P), of the window
// [tA, tB]; a rotation with less than half a period of data is left out (--steps may stop early)
std::vector<double> perRotationMeans(const std::vector<double>& t, const std::vector<double>& c, double tA,
                                     double tB, double period)
{
	const int n = int(std::lround((tB - tA) / period));
	std::vector<double> out;
	if (n < 1)
		return out;
	std::vector<double> sum, w;
	binnedSums(t, c, tA, std::min(tB, tA + n * period), tA, period, n, sum, w);
	for (int k = 0; k < n; ++k)
		if (w[k] > 0.5 * period)
			out.push_back(sum[k] / w[k]);
	return out;
}

// Phase means: the means of c over nBins equal bins of the angle of attack alpha = omega t mod pi
// in [0, pi) [rad] (the plate looks the same after a half turn), over the window [tA, tB] [s]. For
// a window of whole half turns every bin has the same weight, so the mean of the bins is the
// window mean. NaN for a bin the window does not reach.
std::vector<double> phaseMeans(const std::vector<double>& t, const std::vector<double>& c, double tA, double tB,
                               double omega, int nBins)
{
	std::vector<double> sum, w;
	binnedSums(t, c, tA, tB, 0.0, kPi / omega / nBins, nBins, sum, w);
	std::vector<double> out(nBins);
	for (int k = 0; k < nBins; ++k)
		out[k] = w[k] > 0.0 ? sum[k] / w[k] : std::nan("");
	return out;
}

// standard error of the mean of x (NaN for fewer than two values)
double standardError(const std::vector<double>& x)
{
	if (x.size() < 2)
		return std::nan("");
	double m = 0.0, v = 0.0;
	for (double a : x)
		m += a;
	m /= double(x.size());
	for (double a : x)
		v += (a - m) * (a - m);
	v /= double(x.size() - 1);
	return std::sqrt(v / double(x.size()));
}

// The next step [s]: --dt (fixed, > 0) or the adaptive one, shortened to land exactly on the
// averaging window's edges tA and tB [s], so that the averages cover whole rotations; the last two
// steps before an edge share the remainder, so no step is shorter than dt/2 (a tiny step would
// turn the previous step's residual slip into a force spike)
double windowStep(const Solver& solver, double fixedDt, double tA, double tB)
{
	double dt = fixedDt > 0.0 ? fixedDt : solver.adaptiveDt();
	const double t0 = solver.time();
	const double edge = t0 < tA - 1e-9 * dt ? tA : tB;
	const double rem = edge - t0;
	if (rem <= dt)
		dt = rem;
	else if (rem < 2.0 * dt)
		dt = 0.5 * rem;
	return dt;
}

// --checkpoint-every K (steps, 0 = none) and --restart FILE of the single-run cases
struct CheckpointOptions
{
	long every = 0;
	std::string restart;
};

// the two options, as --help lists them
wb::fluid_cases::CaseOptionList checkpointOptionList()
{
	return {{"checkpoint-every", "K", "write DIR/checkpoint.bin every K steps, >= 0 (default 0: none)"},
	        {"restart", "FILE", "continue from a checkpoint written with the same options"}};
}

CheckpointOptions checkpointOptions(const wb::fluid_cases::FluidCaseOptions& opts)
{
	CheckpointOptions ck;
	ck.every = opts.extraInt("checkpoint-every", 0);
	if (ck.every < 0)
		throw InputError("--checkpoint-every = " + std::to_string(ck.every) + " is out of range: must be >= 0 (steps)");
	ck.restart = opts.extraString("restart", "");
	return ck;
}

// A case loop's own part of a checkpoint, stored by a CheckpointHook beside the solver's fields so
// that a restarted run ends bit for bit as the run that was never stopped (same options and
// --threads). It holds the settings a restart must share (compared exactly; a mismatch is an
// InputError naming the option), the loop's step count, running scalars and clock, and its per-step
// series (equal lengths), all as doubles: [settings, scalars, series length, settings..., steps,
// scalars..., wall s, CPU s, series...]. The pointers are the loop's own variables.
struct CaseState
{
	std::string name;                                       // the hook's name, e.g. "free-rotation"
	std::vector<std::pair<std::string, double>> settings;  // (how the option reads, value)
	// the rig's inflow turbulence (null without): its hook is registered after this record's, so a
	// restart with another --ti or --tl is refused by the option's name first
	std::shared_ptr<const InflowTurbulence> turbulence;
	long* steps = nullptr;
	std::vector<double*> scalars;  // running sums, extremes, the state of the solid
	wb::fluid_cases::StepClock* clock = nullptr;
	std::vector<std::vector<double>*> series;

	// registers the hook and, when restart names a file, loads it
	void attach(Solver& solver, const std::string& restart) const
	{
		CheckpointHook hook;
		hook.name = name;
		// copies: the hook may outlive this object
		hook.save = [st = *this]()
		{
			const std::size_t len = st.series.empty() ? 0 : st.series[0]->size();
			std::vector<double> d = {double(st.settings.size()), double(st.scalars.size() + 3), double(len)};
			for (const auto& kv : st.settings)
				d.push_back(kv.second);
			d.push_back(double(*st.steps));
			for (const double* v : st.scalars)
				d.push_back(*v);
			d.push_back(st.clock->wall());
			d.push_back(st.clock->cpu());
			for (const std::vector<double>* v : st.series)
				d.insert(d.end(), v->begin(), v->end());
			return std::string(reinterpret_cast<const char*>(d.data()), d.size() * sizeof(double));
		};
		hook.load = [st = *this, restart](const std::string& bytes)
		{
			std::vector<double> d(bytes.size() / sizeof(double));
			std::memcpy(d.data(), bytes.data(), d.size() * sizeof(double));
			const std::size_t nSet = st.settings.size(), nScalars = st.scalars.size() + 3;
			const bool fits = d.size() >= 3 && d[0] == double(nSet) && d[1] == double(nScalars) && d[2] >= 0.0 &&
			                  d.size() == 3 + nSet + nScalars + st.series.size() * std::size_t(d[2]);
			if (!fits || bytes.size() % sizeof(double) != 0)
				throw InputError("--restart " + restart + ": its " + st.name + " record does not fit this case (damaged, or written by another version of wb_fluid)");
			for (std::size_t k = 0; k < nSet; ++k)
				if (d[3 + k] != st.settings[k].second)
					throw InputError("--restart " + restart + " was written with " + st.settings[k].first +
					                 ic::shown(d[3 + k]) + ", this run has " + ic::shown(st.settings[k].second) +
					                 ": restart with the options of the first run");
			std::size_t at = 3 + nSet;
			*st.steps = long(d[at++]);
			for (double* v : st.scalars)
				*v = d[at++];
			st.clock->addSeconds(d[at], d[at + 1]);
			at += 2;
			const std::size_t len = std::size_t(d[2]);
			for (std::vector<double>* v : st.series)
			{
				v->assign(d.begin() + at, d.begin() + at + len);
				at += len;
			}
		};
		solver.addCheckpointHook(hook);
		if (turbulence)
			solver.addCheckpointHook(turbulence->checkpointHook());
		if (!restart.empty())
			solver.loadCheckpoint(restart);
	}
};

RotationResult runOne(const wb::fluid_cases::FluidCaseOptions& opts, double omegaStar)
{
	if (!(omegaStar > 0.0 && omegaStar <= 10.0))
		throw InputError("--omega-star = " + ic::shown(omegaStar) + " is out of range: must be in (0, 10]");
	const double cycles = ic::positiveOption(opts, "cycles", 2.0);
	const double transient = opts.extraDouble("transient", 1.0);
	if (!(std::isfinite(transient) && transient >= 0.0))
		throw InputError("--transient = " + ic::shown(transient) + " is out of range: must be >= 0 (rotations)");
	const int phaseBins = opts.extraInt("phase-bins", 12);
	if (phaseBins < 2 || phaseBins > 360)
		throw InputError("--phase-bins = " + std::to_string(phaseBins) + " is out of range: must be in [2, 360]");
	const std::unique_ptr<PlateRig> rig = makeRig(opts, omegaStar);
	Solver& solver = *rig->solver;
	const double omega = omegaStar * rig->U / rig->L;

	const double period = 2.0 * kPi / omega;
	const double tA = transient * period, tB = tA + cycles * period;
	RotationResult r;
	r.omegaStar = omegaStar;
	double sw = 0.0, s[6] = {0, 0, 0, 0, 0, 0}, slipProjSum = 0.0, csSum = 0.0, csSq = 0.0;

	// checkpoint and restart: the solver's state (fields, IBM bodies, FFTW wisdom) plus this loop's
	// own (histories, sums, step count, clock)
	const CheckpointOptions ck = checkpointOptions(opts);
	CaseState state;
	state.name = "forced-rotation";
	state.settings = rig->set.checkpointSettings();
	state.settings.insert(state.settings.begin(), {"--omega-star ", omegaStar});
	state.settings.insert(state.settings.end(), {{"the averaging window starting (--transient) at t = ", tA},
	                                             {"the averaging window ending (--cycles) at t = ", tB}});
	state.steps = &r.steps;
	state.turbulence = rig->turbulence;
	state.scalars = {&sw, &s[0], &s[1], &s[2], &s[3], &s[4], &s[5], &r.slipMax, &r.slipProjMax, &slipProjSum, &csSum, &csSq};
	state.clock = &r.clock;
	state.series = {&r.t, &r.cd, &r.cl, &r.cm, &r.cs};
	state.attach(solver, ck.restart);

	while (opts.steps >= 0 ? r.steps < opts.steps : solver.time() < tB - 1e-12)
	{
		const double dt = windowStep(solver, opts.dt, tA, tB);
		r.clock.time([&] { solver.step(dt); });
		++r.steps;
		const std::array<double, 3> c = rig->coefficients();
		r.t.push_back(solver.time());
		r.cd.push_back(c[0]);
		r.cl.push_back(c[1]);
		r.cm.push_back(c[2]);
		const double cs = rig->sideCoefficient();
		r.cs.push_back(cs);
		if (solver.time() > tA + 1e-12)
		{
			// the step's loads are its mean impulse: weight by dt
			const double h = solver.lastDt();
			for (int k = 0; k < 3; ++k)
			{
				s[k] += c[k] * h;
				s[3 + k] += c[k] * c[k] * h;
			}
			sw += h;
			csSum += cs * h;
			csSq += cs * cs * h;
			r.slipMax = std::max(r.slipMax, rig->ibm->loads(rig->id).slipAfter / rig->U);
			const double sp = projectedSlip(solver, *rig->ibm, rig->id) / rig->U;
			r.slipProjMax = std::max(r.slipProjMax, sp);
			slipProjSum += sp * h;
		}
		if (ck.every > 0 && r.steps % ck.every == 0)
			solver.saveCheckpoint(opts.path("checkpoint.bin"));
	}
	r.cells = solver.grid().cells();
	r.passes = solver.def().forcing_passes;
	r.settings = rig->set;
	r.cycles = sw / period;
	if (sw > 0.0)
	{
		r.cdMean = s[0] / sw;
		r.clMean = s[1] / sw;
		r.cmMean = s[2] / sw;
		r.cdRms = std::sqrt(s[3] / sw);
		r.clRms = std::sqrt(s[4] / sw);
		r.cmRms = std::sqrt(s[5] / sw);
		r.csMean = csSum / sw;
		r.csRms = std::sqrt(csSq / sw);
		r.slipProjMean = slipProjSum / sw;
	}
	else
		r.cdMean = r.clMean = r.cmMean = r.cdRms = r.clRms = r.cmRms = r.csMean = r.csRms = r.slipProjMean = std::nan("");
	r.cmPerRotation = perRotationMeans(r.t, r.cm, tA, tB, period);
	r.cmStdErr = standardError(r.cmPerRotation);
	r.cdPhase = phaseMeans(r.t, r.cd, tA, tB, omega, phaseBins);
	r.clPhase = phaseMeans(r.t, r.cl, tA, tB, omega, phaseBins);
	r.cmPhase = phaseMeans(r.t, r.cm, tA, tB, omega, phaseBins);
	for (int k = 0; k < phaseBins; ++k)
		r.alphaDeg.push_back((k + 0.5) * 180.0 / phaseBins);
	return r;
}

std::vector<double> parseList(const std::string& text)
{
	std::vector<double> out;
	std::string bad;
	if (!wb::fluid_cases::positiveList(text, out, bad))
		throw InputError("--omega-list entry '" + bad + "' is out of range: must be a number > 0");
	if (out.empty())
		throw InputError("--omega-list = '" + text + "' is out of range: must list at least one rate > 0 (e.g. 0.4,0.75,1.2)");
	return out;
}

}  // namespace

WB_FLUID_CASE(runForcedRotation, "forced-rotation", "plate spun about its span axis at omega* = omega L / U",
              wb::fluid_cases::join({{{"omega-star", "W", "rotation rate omega L / U (default 0.75)"},
                                      {"sweep", "0|1", "1: run every rate of --omega-list, the coefficient table (default 0)"},
                                      {"omega-list", "W1,W2,...", "the sweep's rates > 0 (default 0.1,0.25,...,2.5)"},
                                      {"cycles", "C", "rotations averaged, > 0 (default 2)"},
                                      {"transient", "C", "rotations before the averages, >= 0 (default 1)"},
                                      {"phase-bins", "B", "phase-average bins per rotation, in [2, 360] (default 12)"}},
                                     checkpointOptionList(), rigOptions()}))
{
	const bool sweep = opts.extraInt("sweep", 0) != 0;
	if (sweep && (opts.has("checkpoint-every") || opts.has("restart")))
		throw InputError("--checkpoint-every and --restart work on single runs, not with --sweep 1");
	if (!sweep)
	{
		const RotationResult r = runOne(opts, opts.extraDouble("omega-star", 0.75));
		std::vector<std::vector<double>> rows;
		for (std::size_t i = 0; i < r.t.size(); ++i)
			rows.push_back({r.t[i], r.cd[i], r.cl[i], r.cm[i], r.cs[i]});
		writeCsv(opts.path("forces.csv"), {"t", "cd", "cl", "cm", "cs"}, rows);
		char title[96];
		std::snprintf(title, sizeof title, "forced rotation, omega* = %.3g", r.omegaStar);
		ic::plotHistory(opts.path("forced_rotation_forces.png"), title, r.t, {r.cd, r.cl, r.cm},
		                {"C_D", "C_L", "C_M"}, "t U / L", r.t.empty() ? 0.0 : 0.25 * r.t.back());
		std::vector<std::vector<double>> phaseRows;
		for (std::size_t k = 0; k < r.alphaDeg.size(); ++k)
			phaseRows.push_back({r.alphaDeg[k], r.cdPhase[k], r.clPhase[k], r.cmPhase[k]});
		writeCsv(opts.path("phase.csv"), {"alpha_deg", "cd", "cl", "cm"}, phaseRows);
		std::snprintf(title, sizeof title, "forced rotation, omega* = %.3g: phase means over the window", r.omegaStar);
		ic::plotHistory(opts.path("forced_rotation_phase.png"), title, r.alphaDeg, {r.cdPhase, r.clPhase, r.cmPhase},
		                {"C_D", "C_L", "C_M"}, "angle of attack alpha = omega t mod 180 [deg]");
		result.set("cells", double(r.cells));
		result.set("steps", double(r.steps));
		r.clock.report(result, double(r.cells), r.steps);
		result.set("omega_star", r.omegaStar);
		result.set("cd_mean", r.cdMean);
		result.set("cl_mean", r.clMean);
		result.set("cm_mean", r.cmMean);
		result.set("cd_rms", r.cdRms);
		result.set("cl_rms", r.clRms);
		result.set("cm_rms", r.cmRms);
		result.set("cs_mean", r.csMean);
		result.set("cs_rms", r.csRms);
		result.set("cycles_averaged", r.cycles);
		result.set("cm_per_rotation", r.cmPerRotation);
		result.set("cm_mean_stderr", r.cmStdErr);
		result.set("slip_after_forcing_max", r.slipMax);
		result.set("slip_after_projection_max", r.slipProjMax);
		result.set("slip_after_projection_mean", r.slipProjMean);
		result.set("forcing_passes", double(r.passes));
		r.settings.report(result);
		return;
	}
	const std::vector<double> list =
	    parseList(opts.extraString("omega-list", "0.1,0.25,0.4,0.55,0.7,0.85,1.0,1.2,1.5,2.0,2.5"));
	wb::fluid_cases::StepClock clock;
	double cellSteps = 0.0;
	long steps = 0;
	std::vector<RotationResult> runs;
	for (double w : list)
	{
		runs.push_back(runOne(opts, w));
		const RotationResult& r = runs.back();
		std::fprintf(stderr, "forced-rotation omega* = %.3f: CD %.3f CL %.3f CM %.4f (rms %.3f %.3f %.4f, CS mean %.2g rms %.2g), %ld steps, %.1f s\n",
		             w, r.cdMean, r.clMean, r.cmMean, r.cdRms, r.clRms, r.cmRms, r.csMean, r.csRms, r.steps, r.clock.wall());
		clock.add(r.clock);
		steps += r.steps;
		cellSteps += double(r.cells) * double(r.steps);
	}
	// one figure of every run, in --omega-list order
	const auto column = [&runs](double RotationResult::*figure)
	{
		std::vector<double> out;
		for (const RotationResult& r : runs)
			out.push_back(r.*figure);
		return out;
	};
	std::vector<std::vector<double>> table, signedRows;
	for (const RotationResult& r : runs)
	{
		// docs/models/static-coefficients.md columns (s = sgn omega = +1 here)
		table.push_back({r.omegaStar, r.cdMean, -r.clMean, r.cmMean, r.cdRms, r.clRms, r.cmRms});
		signedRows.push_back({r.omegaStar, r.cdMean, r.clMean, r.cmMean, r.cdRms, r.clRms, r.cmRms, r.csMean, r.csRms,
		                      r.cycles, double(r.steps), r.cmStdErr});
	}
	writeCsv(opts.path("coefficients.csv"), {"omega_star", "CD_mean", "CL_mean", "CM_mean", "CD_rms", "CL_rms", "CM_rms"},
	         table);
	writeCsv(opts.path("sweep_signed.csv"),
	         {"omega_star", "cd_mean", "cl_mean", "cm_mean", "cd_rms", "cl_rms", "cm_rms", "cs_mean", "cs_rms", "cycles", "steps",
	          "cm_stderr"},
	         signedRows);
	const std::vector<double> ws = column(&RotationResult::omegaStar), cms = column(&RotationResult::cmMean);
	ic::plotHistory(opts.path("forced_rotation_means.png"), "forced rotation: cycle means (signed, omega > 0)", ws,
	                {column(&RotationResult::cdMean), column(&RotationResult::clMean), cms},
	                {"C_D mean", "C_L mean", "C_M mean"}, "omega* = omega L / U");
	ic::plotHistory(opts.path("forced_rotation_rms.png"), "forced rotation: cycle rms", ws,
	                {column(&RotationResult::cdRms), column(&RotationResult::clRms), column(&RotationResult::cmRms)},
	                {"C_D rms", "C_L rms", "C_M rms"}, "omega* = omega L / U");
	// the zero of the mean moment, by linear interpolation between the first sign change
	double zero = std::nan("");
	for (std::size_t k = 1; k < ws.size(); ++k)
		if (cms[k - 1] > 0.0 && cms[k] <= 0.0)
		{
			zero = ws[k - 1] + (ws[k] - ws[k - 1]) * cms[k - 1] / (cms[k - 1] - cms[k]);
			break;
		}
	// cells and settings are the same for every run of the sweep (never empty: parseList refuses that)
	result.set("cells", double(runs.back().cells));
	result.set("steps", double(steps));
	wb::fluid_cases::reportCost(result, clock.wall(), clock.cpu(), cellSteps);
	// the driver's ns_per_cell_step uses cells * steps of the last run; this is the sweep's own
	result.set("sweep_ns_per_cell_step", cellSteps > 0.0 ? 1e9 * clock.wall() / cellSteps : std::nan(""));
	result.set("cm_zero_omega_star", zero);
	runs.back().settings.report(result);
	wb::Json sweepRuns = wb::Json::array();
	for (const RotationResult& r : runs)
	{
		wb::Json run = wb::Json::object();
		run.set("omega_star", r.omegaStar).set("cd_mean", r.cdMean).set("cl_mean", r.clMean).set("cm_mean", r.cmMean);
		run.set("cd_rms", r.cdRms).set("cl_rms", r.clRms).set("cm_rms", r.cmRms).set("cs_mean", r.csMean);
		run.set("cs_rms", r.csRms);
		sweepRuns.push(run);
	}
	result.set("sweep", sweepRuns);
}

// wb_fluid free-rotation: the same plate, free to turn about its fixed span axis (Iversen
// 1979, "free rotation about a fixed axis"). The solid obeys I dw/dt = M_z, with M_z the
// hydrodynamic torque about the centroid (forcing plus internal-fluid part) and I = I* rho L^4 W
// (W = L in 3D, unit depth in 2D). Each step uses the angular velocity set after the previous
// one (explicit coupling, stable while the fluid's added inertia, about pi rho L^4 W / 128, stays
// well below I). A heavy plate started at --omega-star W0 moves towards the rate where the
// forced-rotation mean moment crosses zero (2D L/12, I* = 2, --advection central --retraction 0 --wall no-slip:
// it ends within 0.50-0.72 of a forced zero at 0.66, docs/validation/forced-rotation.md), with an
// oscillation at twice the rotation frequency whose size falls as I* grows; a light one (the
// default) may stall and swing instead.
// --checkpoint-every K and --restart FILE work as in forced-rotation (same options and --threads;
// a restart with another --omega-star, --inertia, --t-end or --t-avg is refused).
WB_FLUID_CASE(runFreeRotation, "free-rotation", "plate free to spin about its fixed span axis",
              wb::fluid_cases::join({{{"omega-star", "W0", "initial rate omega L / U, in [0, 10] (default 0.3)"},
                                      {"inertia", "I", "inertia about the span axis I / (rho L^4 W), > 0 (default 0.204)"},
                                      {"t-end", "T", "end time in L/U (default 80)"},
                                      {"t-avg", "T", "length of the averaging window in L/U, < --t-end (default 40)"}},
                                     checkpointOptionList(), rigOptions()}))
{
	const double omega0 = opts.extraDouble("omega-star", 0.3);
	if (!(omega0 >= 0.0 && omega0 <= 10.0))
		throw InputError("--omega-star = " + ic::shown(omega0) + " is out of range: must be in [0, 10]");
	// default: the seed's plate (3.0 kg, 1 m x 1 m x 0.0254 m, I = m (L^2 + t^2) / 12 about the
	// span axis) in air of 1.225 kg/m^3: I* = 0.2502 / 1.225 = 0.204
	const double inertiaStar = ic::positiveOption(opts, "inertia", 0.204);
	const double tEnd = ic::positiveOption(opts, "t-end", 80.0);
	const double tAvg = ic::positiveOption(opts, "t-avg", 40.0);
	if (!(tAvg < tEnd))
		throw InputError("--t-avg = " + ic::shown(tAvg) + " is out of range: must be below --t-end = " +
		                 ic::shown(tEnd));
	const std::unique_ptr<PlateRig> rig = makeRig(opts, omega0);
	Solver& solver = *rig->solver;
	ImmersedBoundary& ibm = *rig->ibm;
	const double L = rig->L, U = rig->U;
	const double rho = solver.def().rho;
	const double inertia = inertiaStar * rho * L * L * L * (rig->dim == 3 ? L * rig->set.span * L : L);
	const double tA = (tEnd - tAvg) * L / U, tB = tEnd * L / U;

	wb::fluid_cases::StepClock clock;
	long steps = 0;
	double omega = omega0 * U / L, angle = 0.0, angleA = 0.0;
	double sw = 0.0, sW = 0.0, sW2 = 0.0, s[3] = {0, 0, 0};
	double wMin = 1e300, wMax = -1e300, slipMax = 0.0;
	std::vector<double> ts, ws, cds, cls, cms;  // per step: t U / L, omega*, C_D, C_L, C_M
	const CheckpointOptions ck = checkpointOptions(opts);
	CaseState state;
	state.name = "free-rotation";
	state.settings = rig->set.checkpointSettings();
	state.settings.insert(state.settings.begin(), {"--omega-star ", omega0});
	state.settings.insert(state.settings.end(), {{"--inertia ", inertiaStar}, {"--t-end ", tEnd}, {"--t-avg ", tAvg}});
	state.steps = &steps;
	state.turbulence = rig->turbulence;
	state.scalars = {&omega, &angle, &angleA, &sw, &sW, &sW2, &s[0], &s[1], &s[2], &wMin, &wMax, &slipMax};
	state.clock = &clock;
	state.series = {&ts, &ws, &cds, &cls, &cms};
	state.attach(solver, ck.restart);
	while (opts.steps >= 0 ? steps < opts.steps : solver.time() < tB - 1e-12)
	{
		const double dt = windowStep(solver, opts.dt, tA, tB);
		clock.time([&] { solver.step(dt); });
		++steps;
		const double h = solver.lastDt();
		const std::array<double, 3> c = rig->coefficients();
		const double wStep = omega * L / U;  // the rate the step was run at
		angle += omega * h;
		if (solver.time() > tA + 1e-12)
		{
			for (int k = 0; k < 3; ++k)
				s[k] += c[k] * h;
			sW += wStep * h;
			sW2 += wStep * wStep * h;
			sw += h;
			wMin = std::min(wMin, wStep);
			wMax = std::max(wMax, wStep);
			slipMax = std::max(slipMax, ibm.loads(rig->id).slipAfter / U);
		}
		else
			angleA = angle;
		// the solid's response to the step's mean torque
		omega += ibm.loads(rig->id).M_W.z() / inertia * h;
		if (!std::isfinite(omega))
			throw SolverError("free-rotation: the angular velocity is not finite at t = " + ic::shown(solver.time()) +
			                  " s (step " + std::to_string(steps) + ")");
		RigidState st = ibm.state(rig->id);
		st.w_WB = Eigen::Vector3d(0.0, 0.0, omega);
		ibm.updateBody(rig->id, st);
		ts.push_back(solver.time() * U / L);
		ws.push_back(wStep);
		cds.push_back(c[0]);
		cls.push_back(c[1]);
		cms.push_back(c[2]);
		if (ck.every > 0 && steps % ck.every == 0)
			solver.saveCheckpoint(opts.path("checkpoint.bin"));
	}
	std::vector<std::vector<double>> rows;
	for (std::size_t i = 0; i < ts.size(); ++i)
		rows.push_back({ts[i], ws[i], cds[i], cls[i], cms[i]});
	writeCsv(opts.path("rotation.csv"), {"t", "omega_star", "cd", "cl", "cm"}, rows);
	ic::plotHistory(opts.path("free_rotation.png"), "free rotation about the span axis", ts, {ws, cms},
	                {"omega* = omega L / U", "C_M"}, "t U / L", ts.empty() ? 0.0 : 0.25 * ts.back());
	result.set("cells", double(solver.grid().cells()));
	result.set("steps", double(steps));
	clock.report(result, double(solver.grid().cells()), steps);
	result.set("inertia_star", inertiaStar);
	rig->set.report(result);
	result.set("omega_star_start", omega0);
	const double nan = std::nan("");
	const double wMean = sw > 0.0 ? sW / sw : nan;
	result.set("omega_star_mean", wMean);
	result.set("omega_star_std", sw > 0.0 ? std::sqrt(std::max(0.0, sW2 / sw - wMean * wMean)) : nan);
	result.set("omega_star_min", sw > 0.0 ? wMin : nan);
	result.set("omega_star_max", sw > 0.0 ? wMax : nan);
	result.set("omega_star_end", omega * L / U);
	result.set("rotations_averaged", (angle - angleA) / (2.0 * kPi));
	result.set("cd_mean", sw > 0.0 ? s[0] / sw : nan);
	result.set("cl_mean", sw > 0.0 ? s[1] / sw : nan);
	result.set("cm_mean", sw > 0.0 ? s[2] / sw : nan);
	result.set("t_avg_from", tA * U / L);
	result.set("slip_after_forcing_max", sw > 0.0 ? slipMax : nan);
}
