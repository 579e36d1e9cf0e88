// bench_ensemble: the throughput of wb_ensemble's flights against one wb_flight run measured in
// the same process, the MPI parallel efficiency from 1 to 2 ranks, and the makespan of a small
// ensemble of coupled 2D CFD flights of unequal cost against the best possible schedule.
//
//   bench_ensemble [--flights 100000] [--threads 2] [--mpi-flights 2000] [--cfd-flights 6]
//
// single:   one wb_flight run of the reference plate (1.0 x 1.0 x 0.0254 m, 3 kg, 10 m, QS3D,
//           alpha0 = 30 deg, U = 20 m/s): runFlight, its summary and its trajectory CSV (what
//           wb_flight computes before writing), the fastest of 20, in CPU seconds.
// ensemble: --flights flights of examples/ensemble.toml (the reference plate, alpha0 and yaw
//           uniform over all angles, wind normal(20, 2) m/s), each flown to its first ground
//           contact exactly as wb_ensemble flies it (flyEnsembleFlight), on --threads OpenMP
//           threads with a dynamic schedule. Flights per second per core = flights / process CPU
//           seconds (the work done, without the waits for a core of a shared machine); the
//           wall-clock rate is printed beside it.
// mpi:      build/bin/wb_ensemble (next to this executable) run by mpirun -np 1 and -np 2 on
//           --mpi-flights flights, one thread per rank; efficiency = T(1) / (2 T(2)) in wall time
//           (the load average is printed: other work on the machine lowers it), with the work
//           efficiency CPU(1) / CPU(2) of all ranks beside it (the cost of the exchanges alone).
// cfd:      --cfd-flights coupled 2D flights (L/8 or L/16 at random, heights 2 to 10 m, 3 s at
//           most), flown by two threads that take the next flight when free (what the ranks do),
//           each flight's cost its own wall time; makespan against max(max cost, sum / 2), the
//           lower bound of any schedule on two workers.
// The last two lines are `flights_per_second_per_core=X` and `mpi_efficiency_2=Y`
// (Y = not_built without MPI, not_run for --mpi-flights 0).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <omp.h>
#include <unistd.h>

#include "cli.h"
#include "config_file.h"
#include "ensemble_config.h"
#include "ensemble_run.h"
#include "flight.h"
#include "process_clock.h"
#include "trajectory_csv.h"

namespace {

using namespace wb;

// the text of examples/ensemble.toml without its comments
const char* const kEnsemble = "model = \"qs3d\"\nlength = 1.0\nwidth = 1.0\nthickness = 0.0254\nmass = 3.0\nheight = 10.0\n"
                              "alpha0 = { uniform = [-180, 180] }\nyaw = { uniform = [-180, 180] }\nwind = { normal = [20, 2] }\n";

long option(int argc, char** argv, const std::string& name, long fallback)
{
	for (int i = 1; i + 1 < argc; ++i)
		if (argv[i] == "--" + name) return parseInteger(name, argv[i + 1]);
	return fallback;
}

std::string binDir()
{
	char buf[4096];
	const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
	if (n <= 0) return ".";
	std::string p(buf, std::size_t(n));
	return p.substr(0, p.rfind('/'));
}

// wall seconds of the run (-1 if it failed); `cpu` its CPU seconds, every rank's
double runMpi(const std::string& tool, const std::string& config, int np, long flights, const std::string& out, double& cpu)
{
	const std::string cmd = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np " + std::to_string(np) +
	                        " " + tool + " --config " + config + " --flights " + std::to_string(flights) +
	                        " --threads 1 --out " + out + " > /dev/null 2>&1";
	std::system(("rm -rf " + out).c_str());
	const double t0 = wallSeconds(), c0 = childrenCpuSeconds();
	const int rc = std::system(cmd.c_str());
	const double t = wallSeconds() - t0;
	cpu = childrenCpuSeconds() - c0;
	std::system(("rm -rf " + out).c_str());
	return rc == 0 ? t : -1;
}

}  // namespace

int main(int argc, char** argv)
{
	const long flights = option(argc, argv, "flights", 100000);
	const int threads = int(option(argc, argv, "threads", 2));
	const long mpiFlights = option(argc, argv, "mpi-flights", 2000);
	const long cfdFlights = option(argc, argv, "cfd-flights", 6);
	std::printf("bench_ensemble: %ld QS3D flights on %d threads; load average %s\n", flights, threads, loadAverage().c_str());

	// one wb_flight run
	FlightConfig single;
	single.model = "qs3d";
	double tSingle = 1e300;
	for (int k = 0; k < 20; ++k) {
		const double c0 = processCpuSeconds();
		const FlightResult r = runFlight(single);
		const std::string csv = trajectoryCsv(r);
		const std::string json = flightSummary(single, r).dump(2);
		tSingle = std::min(tSingle, processCpuSeconds() - c0);
		if (csv.empty() || json.empty()) return 1;
	}
	std::printf("single wb_flight run (reference plate, QS3D, 10 m): %.3f ms CPU\n", 1e3 * tSingle);

	// the ensemble's flights
	const EnsembleConfig e = parseEnsembleConfig(config::parseConfigText(kEnsemble, "ensemble.toml"));
	std::vector<double> distance(std::size_t(flights), 0.0);
	const double w0 = wallSeconds(), c0 = processCpuSeconds();
#pragma omp parallel for schedule(dynamic, 16) num_threads(threads)
	for (long i = 0; i < flights; ++i) distance[std::size_t(i)] = flyEnsembleFlight(e, i).distance;
	const double wall = wallSeconds() - w0, cpu = processCpuSeconds() - c0;
	double mean = 0;
	for (double d : distance) mean += d / double(flights);
	const double perCore = double(flights) / cpu;
	std::printf("ensemble: %ld flights in %.2f s wall, %.2f s CPU: %.1f flights/s (wall), %.1f flights/s per core (CPU); "
	            "mean landing distance %.3f m\n",
	            flights, wall, cpu, double(flights) / wall, perCore, mean);
	std::printf("cost per ensemble flight / single wb_flight run: %.3f (%.3f ms CPU per flight)\n", cpu / double(flights) / tSingle,
	            1e3 * cpu / double(flights));

	// 2D coupled flights of unequal cost on two workers
	if (cfdFlights > 0) {
		const EnsembleConfig ec = parseEnsembleConfig(config::parseConfigText(
			"model = \"cfd\"\ncfd_dim = 2\ncells_per_length = { choice = [8, 16] }\nheight = { uniform = [2, 10] }\n"
			"alpha0 = { uniform = [-60, 60] }\nhold = 0.1\nduration = 3\nfft = \"estimate\"\n",
			"cfd.toml"));
		std::vector<double> cost(std::size_t(cfdFlights), 0.0);
		const double m0 = wallSeconds();
#pragma omp parallel for schedule(dynamic, 1) num_threads(2)
		for (long i = 0; i < cfdFlights; ++i) {
			const double t0 = wallSeconds();
			flyEnsembleFlight(ec, i);
			cost[std::size_t(i)] = wallSeconds() - t0;
		}
		const double makespan = wallSeconds() - m0;
		double sum = 0, worst = 0;
		for (double c : cost) {
			sum += c;
			worst = std::max(worst, c);
		}
		const double bound = std::max(worst, sum / 2);
		std::printf("cfd: %ld 2D flights, costs %.2f to %.2f s (ratio %.1f), makespan on 2 workers %.2f s, lower bound "
		            "max(max cost, sum/2) = %.2f s: makespan / bound = %.3f\n",
		            cfdFlights, *std::min_element(cost.begin(), cost.end()), worst,
		            worst / std::max(*std::min_element(cost.begin(), cost.end()), 1e-9), makespan, bound, makespan / bound);
	}

	// 1 and 2 MPI ranks on the tool
	std::string efficiency = mpiFlights > 0 ? "not_built" : "not_run";
	const std::string tool = binDir() + "/wb_ensemble";
	const std::string version = "OMPI_ALLOW_RUN_AS_ROOT=1 " + tool + " --version 2>/dev/null | grep -q 'MPI: Open MPI'";
	if (mpiFlights > 0 && std::system(version.c_str()) == 0) {
		char dir[] = "/tmp/bench_ensemble_XXXXXX";
		if (!mkdtemp(dir)) return 1;
		const std::string config = std::string(dir) + "/ensemble.toml";
		FILE* f = std::fopen(config.c_str(), "w");
		std::fputs(kEnsemble, f);
		std::fclose(f);
		double cpu1 = 0, cpu2 = 0;
		const double t1 = runMpi(tool, config, 1, mpiFlights, std::string(dir) + "/np1", cpu1);
		const double t2 = runMpi(tool, config, 2, mpiFlights, std::string(dir) + "/np2", cpu2);
		std::system((std::string("rm -rf ") + dir).c_str());
		if (t1 > 0 && t2 > 0) {
			char buf[64];
			std::snprintf(buf, sizeof buf, "%.3f", t1 / (2 * t2));
			efficiency = buf;
			std::printf("mpi: %ld flights, 1 rank %.2f s, 2 ranks %.2f s (wall; load average %s); CPU 1 rank %.2f s, 2 ranks "
			            "%.2f s: work efficiency CPU(1) / CPU(2) = %.3f\n",
			            mpiFlights, t1, t2, loadAverage().c_str(), cpu1, cpu2, cpu1 / cpu2);
		} else {
			efficiency = "failed";
		}
	}
	std::printf("flights_per_second_per_core=%.1f\n", perCore);
	std::printf("mpi_efficiency_2=%s\n", efficiency.c_str());
	return 0;
}
