// bench_coupled: the cost of the coupled CFD flight (wb_flight --model cfd) against the same box,
// grid and solver with the plate's motion prescribed (wb_fluid's forced-rotation rig), against the
// bare periodic solver, and on 1 and 2 threads.
//
//   bench_coupled [--n 12] [--hold 0.05] [--steps 100] [--block 20] [--fft measure|estimate]
//
// coupled: runFlight (demos/common/flight_run.cpp) of the seed's reference flight with the cfd
//          model's defaults except the grid: the 1 m x 1 m x 0.0254 m, 3 kg plate released at
//          alpha0 = 30 deg into a 20 m/s wind, a 9 L x 6 L x 4 L box at L/n following it, slip plate,
//          QUICK, Vreman, explicit coupling, steps of min(--dt 1e-3 s, the CFL step). The flow
//          develops for --hold s around the held plate, then --steps steps of the free flight are
//          timed in blocks of --block steps (the Bullet step, the box's motion, the load transfer
//          and the far-field inflow sampled on the faces at every Runge-Kutta stage included).
// rig:     the same box, grid and solver settings with the plate spinning at a prescribed
//          omega* = 0.75 (plate_rig.h, timed by rig_timing.h); one rig block of --block steps is
//          run after every block of the flight (from its progress callback), so that both see the
//          same machine load.
// bare:    bench_fluid_rig's measurement (rig_timing.h): the rig against the periodic solver on
//          the same cells, 1 thread, the fastest of 3 interleaved blocks of 5 steps.
// Each configuration is the fastest of its blocks. The ratios use CPU time on one thread (the work
// done, without waiting for a core on a shared machine); the speed-up uses wall time, with the
// CPU-time efficiency (CPU 1 thread / CPU 2 threads) and the speed-up a core per thread would give
// (CPU 1 thread / CPU of the master thread on 2 threads) beside it. Like wb_fluid the bench runs
// with OMP_WAIT_POLICY=PASSIVE unless it is set.
#include "cli.h"
#include "cli11_app.h"
#include "provenance.h"
#include "rig_timing.h"
#include "windborne/errors.h"

#include "flight.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <cstdlib>
#include <optional>
#include <string>

using wb::bench::Block;
using wb::bench::BlockTimer;

namespace {

struct CoupledRun
{
	Block flight, rig;        // fastest blocks, per step
	long timedSteps = 0;      // flight steps inside the timed blocks
	double cells = 0;         // of the flight's box
	double rigCells = 0;
	double fluidPerStep = 0;  // fluid steps per Bullet step of the whole flight (hold included)
};

// the coupled reference flight at L/n on `threads` threads, a rig block after each flight block
CoupledRun timeCoupled(int n, int threads, double hold, int steps, int block, const std::string& fft)
{
	CoupledRun out;
	const auto rig = wb::bench::makeRig(n, threads, fft);
	out.rigCells = double(rig->solver->grid().cells());
	for (int m = 0; m < 2; ++m)
		rig->solver->step();

	wb::FlightConfig c;
	c.model = "cfd";
	c.cfd.cells_per_length = n;
	c.cfd.threads = threads;
	c.cfd.fft = fft;
	c.cfd.hold = hold;
	c.duration = steps * c.dt;

	std::optional<BlockTimer> timer;
	long blockStart = 0;
	wb::FlightRunControl control;
	control.progress = [&](const wb::FlightProgress& p)
	{
		if (p.t < -1e-9)
			return;  // held
		if (!timer)
		{
			// the release: the first block starts
			blockStart = p.steps;
			timer.emplace();
			return;
		}
		if (p.steps - blockStart < block)
			return;
		timer->stop(p.steps - blockStart, out.flight);
		out.timedSteps += p.steps - blockStart;
		wb::bench::timeBlock(*rig->solver, block, out.rig);
		blockStart = p.steps;
		timer.emplace();
	};
	const wb::FlightResult r = wb::runFlight(c, control);
	out.cells = r.cfd.cells;
	out.fluidPerStep = r.cfd.substeps > 0 ? r.cfd.fluid_steps / r.cfd.substeps : 0.0;
	return out;
}

int run(int argc, char** argv)
{
	std::setvbuf(stdout, nullptr, _IOLBF, 0);
	long nOpt = 12, stepsOpt = 100, blockOpt = 20;
	double hold = 0.05;
	std::string fft = "measure";
	CLI::App app("bench_coupled: the coupled flight's step against wb_fluid's rig on the same grid.", "bench_coupled");
	wb::setupToolApp(app, std::string("bench_coupled ") + wb::windborneVersion());
	wb::Cli11Options o(app);
	o.integer({"n", "", "N", "", "cells per chord"}, nOpt, 4, 1000);
	o.number({"hold", "", "S", "s", "hold before the release"}, hold, wb::Range::closed(0.0, 1.0));
	o.integer({"steps", "", "K", "", "flight steps after the release, >= --block"}, stepsOpt, 1, 1000000);
	o.integer({"block", "", "B", "", "steps per timed block"}, blockOpt, 1, 1000000);
	o.choice({"fft", "", "PLAN", "", "FFTW planning"}, fft, {"measure", "estimate"});
	if (!wb::parseToolCommandLine(app, argc, argv, std::cout))
		return 0;
	if (stepsOpt < blockOpt)
		throw wb::InputError("--steps = " + std::to_string(stepsOpt) + " is out of range: must be >= --block = " +
		                     std::to_string(blockOpt));
	const int n = int(nOpt), steps = int(stepsOpt), block = int(blockOpt);
	std::printf("bench_coupled: the reference flight (alpha0 30 deg, 20 m/s) in a 9 L x 6 L x 4 L box at L/%d, FFTW %s,\n"
	            "  %g s hold, then %d steps timed in blocks of %d, a rig block after each\n",
		n, fft.c_str(), hold, steps, block);
	std::printf("load average before: %s (2 cores shared; other jobs inflate the wall times)\n",
		wb::loadAverage().c_str());
	const CoupledRun c1 = timeCoupled(n, 1, hold, steps, block, fft);
	const CoupledRun c2 = timeCoupled(n, 2, hold, steps, block, fft);
	double cells = 0.0;
	const wb::bench::RigBarePair rb = wb::bench::timeRigAndBare(n, 1, 5, 3, fft, cells);
	if (c1.timedSteps == 0 || c2.timedSteps == 0)
	{
		std::fprintf(stderr, "no flight block was timed: --steps = %d gave fewer than --block = %d steps after the release\n",
			steps, block);
		return 1;
	}
	if (c1.cells != c1.rigCells || cells != c1.rigCells)
	{
		std::fprintf(stderr, "the flight's box has %.0f cells, the rig %.0f, the bare solver %.0f: not the same grid\n",
			c1.cells, c1.rigCells, cells);
		return 1;
	}
	std::printf("%.0f cells; %ld + %ld flight steps timed; fluid steps per flight step %.3f (1 thread), %.3f (2 threads)\n\n",
		cells, c1.timedSteps, c2.timedSteps, c1.fluidPerStep, c2.fluidPerStep);
	std::printf("%-22s %8s %20s %20s %12s\n", "run", "threads", "wall ns/cell/step", "CPU ns/cell/step", "cores used");
	auto row = [cells](const char* name, int threads, const Block& b)
	{
		std::printf("%-22s %8d %20.1f %20.1f %12.2f\n", name, threads, 1e9 * b.wall / cells, 1e9 * b.cpu / cells,
			b.cpu / b.wall);
	};
	row("bare periodic", 1, rb.bare);
	row("rig (bare's blocks)", 1, rb.rig);
	row("rig (flight's blocks)", 1, c1.rig);
	row("coupled flight", 1, c1.flight);
	row("rig (flight's blocks)", 2, c2.rig);
	row("coupled flight", 2, c2.flight);
	// per Bullet step; with more than one fluid step per Bullet step the flight's cost is per fluid step
	const double coupling = (c1.flight.cpu / std::max(1.0, c1.fluidPerStep)) / c1.rig.cpu;
	const double rigBare = rb.rig.cpu / rb.bare.cpu;
	const double speedup = c1.flight.wall / c2.flight.wall;
	std::printf("\ncoupled / rig, 1 thread, CPU time: %.3f (target <= 1.25); 2 threads: %.3f\n", coupling,
		(c2.flight.cpu / std::max(1.0, c2.fluidPerStep)) / c2.rig.cpu);
	std::printf("rig / bare, 1 thread, CPU time: %.3f (target <= 2.5)\n", rigBare);
	std::printf("coupled flight 1 -> 2 threads: wall speed-up %.2f, CPU-time efficiency %.2f,\n"
	            "  speed-up with a core per thread (CPU 1 thread / master CPU 2 threads) %.2f\n",
		speedup, c1.flight.cpu / c2.flight.cpu, c1.flight.cpu / c2.flight.master);
	if (c2.flight.cpu / c2.flight.wall < 1.6)
		std::printf("WARNING: the 2-thread flight used %.2f cores on average: the machine is shared, so the wall speed-up\n"
		            "is not a property of the code; the CPU-time efficiency is.\n", c2.flight.cpu / c2.flight.wall);
	std::printf("load average after: %s\n", wb::loadAverage().c_str());
	std::printf("coupling_overhead_ratio=%.3f\n", coupling);
	std::printf("rig_over_bare_ratio=%.3f\n", rigBare);
	std::printf("openmp_speedup=%.3f\n", speedup);
	return 0;
}

}  // namespace

int main(int argc, char** argv)
{
	wb::reexecWithPassiveOpenMpWait(argv);  // as wb_fluid: idle threads sleep instead of spinning
	return wb::runToolMain("bench_coupled", run, argc, argv);
}
