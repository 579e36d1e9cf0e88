// wb_fluid immersed-body cases (cylinder, plate, forced-rotation): shared set-up and statistics.
// Header-only so that each case file stays self-contained; everything is inline.
#ifndef WINDBORNE_DEMOS_IBM_CASES_COMMON_H
#define WINDBORNE_DEMOS_IBM_CASES_COMMON_H

#include "solver_options.h"
#include "fluid_case.h"
#include "plot.h"
#include "step_clock.h"

#include "windborne/fluid/ibm.h"
#include "windborne/fluid/inflow_turbulence.h"
#include "windborne/fluid/io.h"
#include "windborne/fluid/les.h"
#include "windborne/fluid/solver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace wb::fluid_cases::ibm {

// a wind tunnel: uniform inflow U_W at x-min, convective outflow at x-max, free-slip elsewhere
inline void tunnelBoundaries(wb::fluid::SolverDef& def, double U)
{
	using wb::fluid::BcType;
	for (auto& bc : def.bc)
		bc.type = BcType::FreeSlip;
	def.bc[0].type = BcType::Inflow;
	def.bc[0].inflow_velocity_W = {U, 0.0, 0.0};
	def.bc[1].type = BcType::Outflow;
}

// --iterations, --spacing, --kernel and --wall of the immersed-body cases, as --help lists them
inline CaseOptionList bodyOptions()
{
	return {{"iterations", "K", "multidirect forcing iterations per RK stage (default 3)"},
	        {"spacing", "S", "marker spacing in cells (default 1)"},
	        {"kernel", "roma|peskin|hat", "regularised delta kernel (default roma)"},
	        {"wall", "no-slip|slip", "what the body's markers impose (default no-slip; the rotating plates: slip)"},
	        {"retraction", "R", "edge retraction of the body's markers in cells (default 0.3)"}};
}

// --les, --ti and --tl of the LES tunnel cases (plate, the rotating plates), as --help lists them
inline CaseOptionList tunnelOptions()
{
	return {{"les", "vreman|wale|none", "subgrid-scale model (default vreman)"},
	        {"ti", "I", "inflow turbulence intensity u'_rms / U, in [0, 1] (0: uniform inflow)"},
	        {"tl", "S", "inflow turbulence integral scale in body lengths, > 0 (default 0.5)"}};
}

// --iterations, --spacing and --kernel roma|peskin|hat of the immersed-body cases
inline wb::fluid::IbmParams ibmParamsFromOptions(const FluidCaseOptions& opts)
{
	wb::fluid::IbmParams ip;
	ip.iterations = opts.extraInt("iterations", ip.iterations);
	ip.spacingFactor = opts.extraDouble("spacing", ip.spacingFactor);
	const std::string kernel = opts.extraChoice("kernel", "roma", {"roma", "peskin", "hat"});
	ip.kernel = kernel == "peskin" ? wb::fluid::DeltaKernel::Peskin4
	                               : (kernel == "hat" ? wb::fluid::DeltaKernel::Hat2 : wb::fluid::DeltaKernel::Roma3);
	return ip;
}

// the --wall name of a wall condition (bodies.h WallCondition), as summaries report it
inline std::string wallName(wb::fluid::WallCondition w)
{
	return w == wb::fluid::WallCondition::Slip ? "slip" : "no-slip";
}

// --wall no-slip|slip: what a case's body markers impose (default: the case's own)
inline wb::fluid::WallCondition wallFromOptions(const FluidCaseOptions& opts, wb::fluid::WallCondition byDefault)
{
	using wb::fluid::WallCondition;
	const std::string slip = wallName(WallCondition::Slip);
	const std::string name = opts.extraChoice("wall", wallName(byDefault), {wallName(WallCondition::NoSlip), slip});
	return name == slip ? WallCondition::Slip : WallCondition::NoSlip;
}

// the fluid settings of the LES tunnel cases (plate, forced-rotation): nu = U L / Re, rho = 1,
// --threads, --advection central|quick (default: the case's defaultAdvection; returned, for the
// summary)
inline std::string lesTunnelSettings(wb::fluid::SolverDef& def, const FluidCaseOptions& opts, double U, double L,
                                     double re, const std::string& defaultAdvection)
{
	def.nu = U * L / re;
	def.rho = 1.0;
	def.threads = opts.threads;
	numerics::applyOptions(def, opts, defaultAdvection);
	return numerics::advectionName(def.advection);
}

// --les vreman|wale|none (default vreman) attached to the solver; returns the definition used
inline wb::fluid::LesDef attachLesFromOptions(wb::fluid::Solver& solver, const FluidCaseOptions& opts)
{
	wb::fluid::LesDef les;
	les.model = wb::fluid::sgsModelFromName(opts.extraString("les", "vreman"));
	wb::fluid::attachLes(solver, les);
	return les;
}

// initial condition: the uniform stream everywhere, projected
inline void uniformStart(wb::fluid::Solver& s, double U)
{
	s.u().fill(U);
	s.v().fill(0.0);
	s.w().fill(0.0);
	s.applyBoundaryConditions();
	s.projectInitial();
	s.applyBoundaryConditions();
}

// mean of x over [i0, end)
inline double mean(const std::vector<double>& x, std::size_t i0 = 0)
{
	double s = 0.0;
	for (std::size_t i = i0; i < x.size(); ++i)
		s += x[i];
	return x.size() > i0 ? s / double(x.size() - i0) : std::nan("");
}

// root mean square sqrt(mean(x^2)) over [i0, end) (the "rms" of docs/models/static-coefficients.md, which
// includes the mean: Crms^2 = Cbar^2 + variance)
inline double rms(const std::vector<double>& x, std::size_t i0 = 0)
{
	double s = 0.0;
	for (std::size_t i = i0; i < x.size(); ++i)
		s += x[i] * x[i];
	return x.size() > i0 ? std::sqrt(s / double(x.size() - i0)) : std::nan("");
}

// times of the upward zero crossings of x - mean(x) at or after index i0 (linear interpolation)
inline std::vector<double> upCrossings(const std::vector<double>& t, const std::vector<double>& x, std::size_t i0)
{
	const double m = mean(x, i0);
	std::vector<double> out;
	for (std::size_t i = std::max<std::size_t>(i0, 1); i < x.size(); ++i)
	{
		const double a = x[i - 1] - m, b = x[i] - m;
		if (a < 0.0 && b >= 0.0)
			out.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a));
	}
	return out;
}

// a time-history plot of several coefficient series into a PNG file
inline void plotHistory(const std::string& path, const std::string& title, const std::vector<double>& t,
                        const std::vector<std::vector<double>>& ys, const std::vector<std::string>& labels,
                        const std::string& xLabel = "t U / L", double yRangeFrom = -1e300,
                        const std::string& yLabel = "coefficient")
{
	wb::Canvas canvas(900, 500);
	wb::Plot plot;
	// y limits from the samples at x >= yRangeFrom (keeps start-up spikes from flattening the plot)
	double lo = 1e300, hi = -1e300;
	for (const auto& y : ys)
		for (std::size_t i = 0; i < y.size() && i < t.size(); ++i)
			if (t[i] >= yRangeFrom && std::isfinite(y[i]))
			{
				lo = std::min(lo, y[i]);
				hi = std::max(hi, y[i]);
			}
	if (hi > lo)
	{
		plot.yMin = lo - 0.1 * (hi - lo);
		plot.yMax = hi + 0.1 * (hi - lo);
	}
	plot.title = title;
	plot.xLabel = xLabel;
	plot.yLabel = yLabel;
	const wb::Rgb colours[] = {{200, 30, 30}, {30, 90, 200}, {20, 150, 60}, {120, 60, 160}};
	for (std::size_t k = 0; k < ys.size(); ++k)
	{
		wb::PlotSeries s;
		s.x = t;
		s.y = ys[k];
		s.color = colours[k % 4];
		s.thickness = 2;
		s.label = labels[k];
		plot.series.push_back(s);
	}
	plot.legend = wb::LegendCorner::TopRight;
	wb::drawPlot(canvas, 0, 0, 900, 500, plot);
	canvas.writePng(path);
}

// a number for an error message, as the user would type it (%.10g: 2, 0.55, 1e+05)
inline std::string shown(double v)
{
	char buf[32];
	std::snprintf(buf, sizeof buf, "%.10g", v);
	return buf;
}

// refuses non-positive / non-finite numeric options with the option's name and the range
inline double positiveOption(const FluidCaseOptions& opts, const std::string& key, double fallback)
{
	const double v = opts.extraDouble(key, fallback);
	if (!(v > 0.0) || !std::isfinite(v))
		throw wb::fluid::InputError("--" + key + " = " + shown(v) + " is out of range: must be > 0");
	return v;
}

// whether a cell count computed from a size in body lengths is whole, to round-off in the product
// (an absolute 1e-6 cell: a relative bound would let a large count through with a fraction of a cell)
inline bool isWholeCellCount(double cells)
{
	return std::abs(cells - std::round(cells)) <= 1e-6;
}

// The cells across a box size of `chords` body lengths at n cells per length: refuses a size that is
// not a whole number of cells (the solver would otherwise get cells of another size in that
// direction, silently). `option` names the size, e.g. "--width".
inline int wholeCells(const std::string& option, double chords, int n)
{
	const double cells = chords * n;
	if (!isWholeCellCount(cells))
		throw wb::fluid::InputError(option + " = " + shown(chords) + " is out of range at --n " + std::to_string(n) +
		                            ": must be a whole number of cells (" + shown(chords) + " x " + std::to_string(n) +
		                            " = " + shown(cells) + ")");
	return int(std::round(cells));
}

// --ti I and --tl S of the tunnel cases: synthetic inflow turbulence of intensity I (every
// component, u'_rms / U) and longitudinal integral scale S L (the random-Fourier-mode generator of docs/models/inflow_turbulence.md,
// docs/models/inflow_turbulence.md), modes down to 3 dx. The seed's inlet has I = 1 % at a 0.02 L
// scale, below these grids; the default scale is 0.5 L. Returns null for I = 0 (uniform inflow).
// The generator is a pure function of (x, t); a case that checkpoints adds its checkpointHook(),
// which refuses a restart with another generator. The turbulence also breaks the symmetries the discretisation otherwise keeps
// to round-off: the plate's mirror symmetry, and the span-periodic strip's uniformity along Z.
inline std::shared_ptr<wb::fluid::InflowTurbulence> attachInflowTurbulence(wb::fluid::SolverDef& def,
	const FluidCaseOptions& opts, double U, double L, int n, double defaultIntensity)
{
	const double ti = opts.extraDouble("ti", defaultIntensity);
	if (!(ti >= 0.0 && ti <= 1.0))
		throw wb::fluid::InputError("--ti = " + shown(ti) + " is out of range: must be in [0, 1]");
	if (ti == 0.0)
		return nullptr;
	wb::fluid::InflowTurbulenceDef td;
	td.mean_velocity_W = {U, 0.0, 0.0};
	td.intensity = ti;
	td.length_scale = positiveOption(opts, "tl", 0.5) * L;
	td.min_wavelength = 3.0 * L / n;
	td.base_modes = 32;
	td.seed = 2012;
	auto turbulence = std::make_shared<wb::fluid::InflowTurbulence>(td);
	def.bc[0].inflow_plane = wb::fluid::InflowTurbulence::planeFunction(turbulence, def.grid.origin_F.x());
	return turbulence;
}

}  // namespace wb::fluid_cases::ibm

#endif
