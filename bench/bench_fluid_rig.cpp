// bench_fluid_rig: the cost of the immersed-body LES rig that every coupled debris flight uses,
// against the bare solver on the same grid, on 1 and 2 threads.
//
//   bench_fluid_rig [--n 12] [--steps 5] [--repeats 3] [--fft measure|estimate]
//
// The measurement is rig_timing.h's (bench_coupled reports the same ratio):
// rig:  wb_fluid forced-rotation --dim 3 with its defaults (the same set-up code, plate_rig.h):
//       a 9 L x 6 L x 4 L box at L/n, uniform inflow, convective outflow, free-slip sides, QUICK
//       advection, Vreman LES, one square plate of immersed-boundary markers spinning at
//       omega* = 0.75 (3 multidirect iterations per RK stage), all-Neumann Poisson (FFTs on x
//       and y, tridiagonal lines along z).
// bare: the same cells and box, every face periodic, central advection, constant nu, no LES, no
//       bodies (a Taylor-Green field), r2c FFT Poisson.
// Both use adaptive steps (step(0)) and the same FFTW planning (--fft, default measure as
// wb_fluid); like wb_fluid the bench runs with OMP_WAIT_POLICY=PASSIVE unless it is set. Each
// configuration is timed as the fastest of --repeats blocks of --steps steps, the bare and rig
// blocks interleaved so that both see the same machine load. The ratio uses CPU time on one
// thread (the work done, without waiting for a core on a shared machine); the speed-up uses wall
// time. Beside it: the CPU-time efficiency of the 2-thread rig (CPU 1 thread / CPU 2 threads,
// 1 = no parallel overhead) and the speed-up a core per thread would give, CPU 1 thread / CPU of
// the master thread on 2 threads (the master runs every serial part, and with the passive wait a
// thread waiting at a barrier uses no CPU), which a shared machine still measures.
#include "cli.h"
#include "cli11_app.h"
#include "provenance.h"
#include "rig_timing.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

using wb::bench::Block;
using wb::bench::RigBarePair;
using wb::bench::timeRigAndBare;

namespace {

int run(int argc, char** argv)
{
	std::setvbuf(stdout, nullptr, _IOLBF, 0);
	long nOpt = 12, stepsOpt = 5, repeatsOpt = 3;
	std::string fft = "measure";
	CLI::App app("bench_fluid_rig: wb_fluid's rotating-plate rig against the bare periodic solver.", "bench_fluid_rig");
	wb::setupToolApp(app, std::string("bench_fluid_rig ") + wb::windborneVersion());
	wb::Cli11Options o(app);
	o.integer({"n", "", "N", "", "cells per chord"}, nOpt, 4, 1000);
	o.integer({"steps", "", "K", "", "steps per timed block"}, stepsOpt, 1, 1000000);
	o.integer({"repeats", "", "R", "", "timed blocks (the fastest counts)"}, repeatsOpt, 1, 1000);
	o.choice({"fft", "", "PLAN", "", "FFTW planning"}, fft, {"measure", "estimate"});
	if (!wb::parseToolCommandLine(app, argc, argv, std::cout))
		return 0;
	const int n = int(nOpt), steps = int(stepsOpt), repeats = int(repeatsOpt);
	std::printf("bench_fluid_rig: 9 L x 6 L x 4 L box at L/%d, FFTW %s, fastest of %d blocks of %d steps\n", n,
		fft.c_str(), repeats, steps);
	std::printf("load average before: %s (2 cores shared; other jobs inflate the wall times)\n",
		wb::loadAverage().c_str());
	double cells = 0.0;
	const RigBarePair t1 = timeRigAndBare(n, 1, steps, repeats, fft, cells);
	const RigBarePair t2 = timeRigAndBare(n, 2, steps, repeats, fft, cells);
	std::printf("%.0f cells\n\n%-22s %8s %20s %20s %12s\n", cells, "run", "threads", "wall ns/cell/step",
		"CPU ns/cell/step", "cores used");
	auto row = [cells](const char* name, int threads, const Block& b)
	{
		std::printf("%-22s %8d %20.1f %20.1f %12.2f\n", name, threads, 1e9 * b.wall / cells, 1e9 * b.cpu / cells,
			b.cpu / b.wall);
	};
	row("bare periodic", 1, t1.bare);
	row("rig", 1, t1.rig);
	row("bare periodic", 2, t2.bare);
	row("rig", 2, t2.rig);
	const double ratio = t1.rig.cpu / t1.bare.cpu;
	const double speedup = t1.rig.wall / t2.rig.wall;
	std::printf("\nrig / bare, 1 thread, CPU time: %.2f (target <= 2.5)\n", ratio);
	std::printf("rig 1 -> 2 threads: wall speed-up %.2f (target >= 1.7 on an idle machine), CPU-time efficiency %.2f,\n"
	            "  speed-up with a core per thread (CPU 1 thread / master CPU 2 threads) %.2f\n",
		speedup, t1.rig.cpu / t2.rig.cpu, t1.rig.cpu / t2.rig.master);
	if (t2.rig.cpu / t2.rig.wall < 1.6)
		std::printf("WARNING: the 2-thread rig used %.2f cores on average: the machine is shared, so the wall speed-up\n"
		            "is not a property of the code; the CPU-time efficiency is.\n", t2.rig.cpu / t2.rig.wall);
	std::printf("load average after: %s\n", wb::loadAverage().c_str());
	std::printf("rig_over_bare_ratio=%.3f\n", ratio);
	std::printf("rig_openmp_speedup=%.3f\n", speedup);
	return 0;
}

}  // namespace

int main(int argc, char** argv)
{
	wb::reexecWithPassiveOpenMpWait(argv);  // as wb_fluid: idle threads sleep instead of spinning
	return wb::runToolMain("bench_fluid_rig", run, argc, argv);
}
