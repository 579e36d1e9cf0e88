// bench_fluid_tgv: 3D Taylor-Green vortex (Re = 1600, (2 pi)^3 periodic box) on 1 and 2 threads.
// Prints the cost of a full RK3 step (3 FFT Poisson solves) in ns/cell/step next to the CaNS
// anchors measured on this machine class, the OpenMP speed-up 1 -> 2 threads, and the
// time-to-solution to t = 10 (L/V0) against CaNS doing the same number of steps.
//
//   bench_fluid_tgv [--n 128] [--steps 5] [--repeats 3] [--full] [--out DIR] [--no-timing]
//                   [--les none|vreman|wale] [--advection central|quick] [--full-threads 2]
//
// Each thread count is timed as the fastest of --repeats blocks of --steps fixed-dt steps.
//
// --full additionally runs to t = 10 on --full-threads threads with the adaptive dt (CFL 0.5),
// optionally with a subgrid model or QUICK advection, and reports the peak dissipation rate
// -dE/dt against the literature value (0.0127-0.013 near t = 9), the measured time-to-solution and
// the CaNS estimate for the same steps; with --out it writes
// DIR/tgv3d_<n>_<advection>_<les>.csv (t, E, -dE/dt, resolved 2 nu <S:S>). With an LES model
// -dE/dt includes the subgrid dissipation; the last column is the resolved molecular part only.
//
// Anchors (docs/validation/fluid.md, "Performance"; measured side by side on the same
// 2-core AMD EPYC VM): CaNS git 245a233, 3D TGV Re 1600 at 128^3, double precision, -O3, RK3 with
// 3 FFT Poisson solves per step: 1.42 s/step = 678 ns/cell/step on 1 core, 0.72-0.79 s/step =
// ~350 ns/cell/step on 2 MPI ranks.
#include "windborne/fluid/io.h"
#include "windborne/fluid/les.h"
#include "windborne/fluid/solver.h"

#include "cli.h"
#include "cli11_app.h"
#include "process_clock.h"
#include "provenance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

using namespace wb::fluid;

namespace {

constexpr double kCansNs1 = 678.0;  // ns/cell/step, 1 core (docs/validation/fluid.md)
constexpr double kCansNs2 = 350.0;  // ns/cell/step, 2 MPI ranks (docs/validation/fluid.md)

SolverDef tgvDef(int n, int threads, Advection adv = Advection::Central)
{
	SolverDef d;
	d.grid.dim = 3;
	d.grid.nx = d.grid.ny = d.grid.nz = n;
	d.grid.lx = d.grid.ly = d.grid.lz = 2.0 * M_PI;
	for (auto& bc : d.bc)
		bc.type = BcType::Periodic;
	d.nu = 1.0 / 1600.0;  // V0 = 1, L = 1, Re = 1600
	d.cfl = 0.5;
	d.threads = threads;
	d.advection = adv;
	return d;
}

// u0 = sin x cos y cos z, v0 = -cos x sin y cos z, w0 = 0 (discretely divergence-free on the MAC grid)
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

struct Timing
{
	double secondsPerStep = 0.0, nsPerCellStep = 0.0, dt = 0.0;
	double cpuPerStep = 0.0;  // CPU seconds per step summed over threads, mean over all blocks
};

// the fastest of `repeats` blocks of `steps` steps (the machine is shared: the minimum is the
// least disturbed estimate)
Timing timeSteps(int n, int threads, int steps, int repeats, SgsModel model = SgsModel::None)
{
	Solver s(tgvDef(n, threads));  // FFTW planning happens here, untimed
	setTgv(s);
	if (model != SgsModel::None)
	{
		LesDef les;
		les.model = model;
		attachLes(s, les);
	}
	const double dt = s.adaptiveDt();
	s.step(dt);  // warm-up (first touch, caches)
	double best = 1e300;
	const double c0 = wb::processCpuSeconds();
	for (int r = 0; r < repeats; ++r)
	{
		const double t0 = wb::wallSeconds();
		for (int m = 0; m < steps; ++m)
			s.step(dt);
		best = std::min(best, (wb::wallSeconds() - t0) / steps);
	}
	Timing t{best, 1e9 * best / double(s.grid().cells()), dt};
	t.cpuPerStep = (wb::processCpuSeconds() - c0) / (double(steps) * repeats);
	return t;
}

int run(int argc, char** argv)
{
	std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress is visible when piped to a file
	long nOpt = 128, stepsOpt = 5, repeatsOpt = 3, fullThreadsOpt = 2;
	bool full = false, noTiming = false;
	std::string out, lesName = "none", advName = "central";
	CLI::App app("bench_fluid_tgv: the 3D Taylor-Green step, timed, against published figures.", "bench_fluid_tgv");
	wb::setupToolApp(app, std::string("bench_fluid_tgv ") + wb::windborneVersion());
	wb::Cli11Options o(app);
	o.integer({"n", "", "N", "", "cells per side"}, nOpt, 8, 1024);
	o.integer({"steps", "", "K", "", "steps per timed block"}, stepsOpt, 1, 1000000);
	o.integer({"repeats", "", "R", "", "timed blocks (the fastest counts)"}, repeatsOpt, 1, 1000);
	o.flag({"full", "", "", "", "also run the case to t = 10 and compare its dissipation"}, full);
	o.text({"out", "", "DIR", "", "folder for the full run's files"}, out);
	o.choice({"les", "", "MODEL", "", "subgrid-scale model"}, lesName, {"none", "vreman", "wale"});
	o.choice({"advection", "", "SCHEME", "", "convective scheme"}, advName, {"central", "quick"});
	o.integer({"full-threads", "", "T", "", "threads of the full run"}, fullThreadsOpt, 1, 2);
	o.flag({"no-timing", "", "", "", "skip the timing"}, noTiming);
	if (!wb::parseToolCommandLine(app, argc, argv, std::cout))
		return 0;
	const int n = int(nOpt), steps = int(stepsOpt), repeats = int(repeatsOpt), fullThreads = int(fullThreadsOpt);
	const bool timing = !noTiming;
	const Advection adv = advName == "quick" ? Advection::Quick : Advection::Central;
	LesDef les;
	les.model = sgsModelFromName(lesName);
	const double cells = double(n) * n * n;
	std::printf("bench_fluid_tgv: 3D Taylor-Green, Re 1600, %d^3 = %.0f cells, full RK3 step (3 FFT Poisson solves)\n", n, cells);
	std::printf("load average before: %s (2 cores shared; other jobs inflate our times)\n", wb::loadAverage().c_str());
	const double tEnd = 10.0;
	if (timing)
	{
		const Timing t1 = timeSteps(n, 1, steps, repeats);
		const Timing t2 = timeSteps(n, 2, steps, repeats);
		std::printf("\n%-22s %10s %14s %14s %16s %14s\n", "run", "s/step", "ns/cell/step", "CPU s/step", "CaNS ns/c/s", "CaNS / ours");
		std::printf("%-22s %10.4f %14.1f %14.4f %16.1f %14.2f\n", "windborne 1 thread", t1.secondsPerStep, t1.nsPerCellStep, t1.cpuPerStep, kCansNs1, kCansNs1 / t1.nsPerCellStep);
		std::printf("%-22s %10.4f %14.1f %14.4f %16.1f %14.2f\n", "windborne 2 threads", t2.secondsPerStep, t2.nsPerCellStep, t2.cpuPerStep, kCansNs2, kCansNs2 / t2.nsPerCellStep);
		std::printf("(wall times: fastest block; CPU s/step: all threads, mean over the blocks; a CPU/wall ratio\n"
		            " well below the thread count means the threads were waiting for cores)\n");
		std::printf("OpenMP speed-up 1 -> 2 threads: %.2f (target >= 1.7)\n", t1.secondsPerStep / t2.secondsPerStep);
		// CPU seconds per wall second of the 2-thread run: ~2 when both cores were ours
		const double cores = t2.cpuPerStep / t2.secondsPerStep;
		if (cores < 1.6)
			std::printf("WARNING: the 2-thread run used %.2f cores on average: the machine is shared, so the speed-up\n"
			            "above is not a property of the code. Rerun on an idle machine; on a shared one\n"
			            "OMP_WAIT_POLICY=PASSIVE avoids the collapse of spinning barriers.\n", cores);
		// cost of the subgrid models (hook + variable-viscosity viscous term), 1 thread
		const Timing tv = timeSteps(n, 1, steps, repeats, SgsModel::Vreman);
		const Timing tw = timeSteps(n, 1, steps, repeats, SgsModel::Wale);
		std::printf("1 thread with LES: Vreman %.1f ns/cell/step (x%.2f of no model), WALE %.1f (x%.2f); CPU s/step %.4f, %.4f\n",
			tv.nsPerCellStep, tv.secondsPerStep / t1.secondsPerStep, tw.nsPerCellStep, tw.secondsPerStep / t1.secondsPerStep,
			tv.cpuPerStep, tw.cpuPerStep);
		if (n != 128)
			std::printf("note: the CaNS anchors are for 128^3; at %d^3 the ratios compare different sizes\n", n);

		// time-to-solution to t = 10 at the initial CFL-limited dt (the full run's adaptive dt
		// takes more steps: the Courant sum grows as the vortex stretches); CaNS is charged the
		// same number of steps at its measured cost
		const double nSteps = std::ceil(tEnd / t2.dt);
		const double ours = nSteps * t2.secondsPerStep, cans = nSteps * kCansNs2 * 1e-9 * cells;
		std::printf("\ntime-to-solution to t = %.0f with dt = %.5f (CFL 0.5 at t = 0): %.0f steps\n", tEnd, t2.dt, nSteps);
		std::printf("  windborne 2 threads %.0f s, CaNS 2 ranks (same steps, 350 ns/cell/step) %.0f s, ratio CaNS/ours %.2f\n", ours, cans, cans / ours);
		std::printf("  windborne 1 thread %.0f s, CaNS 1 core (same steps, 678 ns/cell/step) %.0f s, ratio CaNS/ours %.2f\n",
			nSteps * t1.secondsPerStep, nSteps * kCansNs1 * 1e-9 * cells, kCansNs1 * 1e-9 * cells / t1.secondsPerStep);
	}

	if (full)
	{
		std::printf("\nfull run to t = %.0f on %d thread(s), adaptive dt (CFL 0.5), advection %s, LES %s ...\n",
			tEnd, fullThreads, advName.c_str(), lesName.c_str());
		Solver s(tgvDef(n, fullThreads, adv));
		setTgv(s);
		if (les.model != SgsModel::None)
			attachLes(s, les);
		std::vector<std::vector<double>> rows;
		double tPrev = 0.0, ePrev = s.kineticEnergy();
		rows.push_back({0.0, ePrev, std::nan(""), s.dissipation()});
		double peak = 0.0, tPeak = 0.0, peakRes = 0.0, tPeakRes = 0.0;
		const double w0 = wb::wallSeconds();
		while (s.time() < tEnd - 1e-12)
		{
			const double dt = std::min(s.adaptiveDt(), tEnd - s.time());
			s.step(dt);
			const double e = s.kineticEnergy(), eps = s.dissipation();
			// -dE/dt at the midpoint of the step
			const double rate = -(e - ePrev) / (s.time() - tPrev);
			const double tMid = 0.5 * (s.time() + tPrev);
			if (rate > peak)
			{
				peak = rate;
				tPeak = tMid;
			}
			if (eps > peakRes)
			{
				peakRes = eps;
				tPeakRes = s.time();
			}
			rows.push_back({s.time(), e, rate, eps});
			tPrev = s.time();
			ePrev = e;
		}
		const double wall = wb::wallSeconds() - w0;
		const double nsCell = 1e9 * wall / (cells * double(s.stepCount()));
		std::printf("  %lld steps, wall %.1f s, %.1f ns/cell/step (%d thread(s))\n", (long long)s.stepCount(), wall, nsCell, fullThreads);
		std::printf("  peak -dE/dt = %.5f at t = %.2f; peak 2 nu <S:S> = %.5f at t = %.2f\n", peak, tPeak, peakRes, tPeakRes);
		std::printf("  literature (Brachet et al. 1983, van Rees et al. 2011): 0.0127-0.013 near t = 9\n");
		std::printf("  error of the peak -dE/dt vs 0.0127: %+.1f %%, vs 0.013: %+.1f %%\n", 100.0 * (peak / 0.0127 - 1.0), 100.0 * (peak / 0.013 - 1.0));
		std::printf("  time-to-solution: windborne %.0f s; CaNS 2 ranks for the same %lld steps %.0f s; ratio CaNS/ours %.2f\n",
			wall, (long long)s.stepCount(), kCansNs2 * 1e-9 * cells * double(s.stepCount()),
			kCansNs2 * 1e-9 * cells * double(s.stepCount()) / wall);
		if (!out.empty())
		{
			const std::string file = out + "/tgv3d_" + std::to_string(n) + "_" + advName + "_" + lesName + ".csv";
			writeCsv(file, {"t", "E", "minus_dEdt", "eps_resolved"}, rows);
			std::printf("  wrote %s\n", file.c_str());
		}
	}
	std::printf("\nload average after: %s\n", wb::loadAverage().c_str());
	return 0;
}

}  // namespace

int main(int argc, char** argv)
{
	return wb::runToolMain("bench_fluid_tgv", run, argc, argv);
}
