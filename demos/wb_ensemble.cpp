// wb_ensemble: Monte Carlo flights of plates whose inputs are drawn from distributions given in a
// configuration file (demos/common/ensemble_config.h), flown in parallel (OpenMP threads and,
// when built with MPI, ranks), summarised as flights.csv, ensemble_summary.json, an
// impact-density grid and pictures (demos/common/ensemble_outputs.h; docs/tools/ensemble.md).
//
// Reproducible: flight i's inputs depend only on (seed, i), so the rows are the same bit for bit
// for any --threads and any number of ranks (quasi-steady models). Resumable: finished flights
// are appended to DIR/flights.records (ensemble_run.h) and kept when the same command runs again.
// With MPI (mpirun -np R), rank 0 hands out chunks of flight indices to the ranks that ask
// (itself included, between its own flights), gathers their rows and writes every output once.
// Exit codes: 0 success (also --help, --version), 2 bad input (one line on stderr naming the key
// or option, its value and the accepted range; nothing is written), 130 interrupted (the finished
// flights are kept), 1 anything unexpected.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <omp.h>
#ifdef WB_HAVE_MPI
#include <mpi.h>
#endif

#include "atomic_file.h"
#include "cli.h"
#include "cli11_app.h"
#include "ensemble_config.h"
#include "ensemble_outputs.h"
#include "ensemble_run.h"
#include "json.h"
#include "process_clock.h"
#include "provenance.h"
#include "windborne/errors.h"

namespace {

using namespace wb;

std::atomic<bool> g_interrupt{false};
extern "C" void onInterrupt(int) { g_interrupt.store(true); }

int g_rank = 0, g_ranks = 1;
bool g_flying = false;  // the ranks are exchanging chunks: an error must stop them all
std::ostringstream g_quiet;  // the --help and --version text of the ranks other than 0

std::string mpiText()
{
#ifdef WB_HAVE_MPI
	char lib[MPI_MAX_LIBRARY_VERSION_STRING];
	int len = 0;
	MPI_Get_library_version(lib, &len);
	std::string s(lib, std::size_t(len));
	s = s.substr(0, s.find_first_of(",\n"));
	return "MPI: " + s;
#else
	return "MPI: not built (one process; install libopenmpi-dev and reconfigure for mpirun)";
#endif
}

// The flights of a chunk, flown on the OpenMP threads; `between` runs on thread 0 after each of
// its flights (rank 0 answers the other ranks there). Rows are returned in the chunk's order.
std::vector<EnsembleOutcome> flyChunk(const EnsembleConfig& e, const std::vector<long>& chunk, int threads,
                                      const std::function<void(const EnsembleOutcome&)>& done, const std::function<void()>& between)
{
	std::vector<EnsembleOutcome> out(chunk.size());
	std::string error;
	std::atomic<bool> failed{false};
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
	for (long k = 0; k < long(chunk.size()); ++k) {
		if (g_interrupt.load() || failed.load()) continue;
		try {
			out[std::size_t(k)] = flyEnsembleFlight(e, chunk[std::size_t(k)]);
			if (done) done(out[std::size_t(k)]);
		} catch (const std::exception& ex) {
#pragma omp critical(wb_ensemble_error)
			if (!failed.exchange(true)) error = "flight " + std::to_string(chunk[std::size_t(k)]) + ": " + ex.what();
		}
		if (between && omp_get_thread_num() == 0) between();
	}
	if (!error.empty()) throw SimulationError(error);
	if (g_interrupt.load()) {
		std::vector<EnsembleOutcome> finished;
		for (EnsembleOutcome& o : out)
			if (o.index >= 0) finished.push_back(o);
		return finished;
	}
	return out;
}

std::string rowsText(const std::vector<EnsembleOutcome>& rows)
{
	std::string s;
	for (const EnsembleOutcome& o : rows) s += outcomeRow(o) + "\n";
	return s;
}

#ifdef WB_HAVE_MPI
constexpr int kTagRows = 1, kTagWork = 2;

std::string receiveText(int source, int tag, int& from)
{
	MPI_Status st;
	MPI_Probe(source, tag, MPI_COMM_WORLD, &st);
	int len = 0;
	MPI_Get_count(&st, MPI_CHAR, &len);
	std::string s(std::size_t(len), '\0');
	MPI_Recv(s.data(), len, MPI_CHAR, st.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
	from = st.MPI_SOURCE;
	return s;
}

// a worker rank: asks rank 0 for chunks (sending the rows of the last one) until it gets none
void workerLoop(const EnsembleConfig& e, int threads)
{
	std::string rows;
	while (true) {
		MPI_Send(rows.data(), int(rows.size()), MPI_CHAR, 0, kTagRows, MPI_COMM_WORLD);
		MPI_Status st;
		MPI_Probe(0, kTagWork, MPI_COMM_WORLD, &st);
		int n = 0;
		MPI_Get_count(&st, MPI_LONG, &n);
		std::vector<long> chunk(static_cast<std::size_t>(n));
		MPI_Recv(chunk.data(), n, MPI_LONG, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
		if (n == 0) return;
		rows = rowsText(flyChunk(e, chunk, threads, {}, {}));
	}
}
#endif

int run(int argc, char** argv)
{
	CLI::App app("Flies an ensemble of plates whose inputs are drawn from the distributions of a configuration\n"
	             "file (keys: wb_flight's options with underscores; docs/tools/ensemble.md) and writes, in --out DIR,\n"
	             "flights.csv, ensemble_summary.json, impact_density.csv and the PNGs footprint, distributions,\n"
	             "exceedance and impact_density. Flight i depends only on (seed, i): the same for any --threads or\n"
	             "MPI ranks. Started again on the same DIR, it keeps the flights already finished.",
	             "wb_ensemble");
	setupToolApp(app, std::string("wb_ensemble ") + windborneVersion() + "\n" + mpiText());
	std::string configPath, dir = "ensemble", distanceList;
	long flights = 0, seed = -1, threads = 0;
	EnsembleOutputOptions opt;
	Cli11Options options(app);
	options.group("Ensemble", "");
	options.inputFile({"config", "", "FILE", "", "ensemble configuration (TOML)", "required"}, configPath);
	options.integer({"flights", "", "N", "", "number of flights", "0: the config's `flights` (default 1000)"}, flights, 0,
	                1000000000L);
	options.integer({"seed", "", "S", "", "seed of the samples", "-1: the config's `seed` (default 1)"}, seed, -1,
	                9007199254740992L);
	options.integer({"threads", "", "T", "", "OpenMP threads per process", "0: the OpenMP default (OMP_NUM_THREADS)"}, threads,
	                0, 1024);
	options.group("Output", "");
	options.text({"out", "", "DIR", "", "output directory, created if missing"}, dir);
	options.number({"cell", "", "M", "m", "side of the impact-density cells on the ground"}, opt.cell, Range::positive());
	options.number({"energy-threshold", "", "J", "J", "impact energy of the second impact-density map"}, opt.energy_threshold,
	               Range::nonNegative());
	options.text({"distances", "", "D1,D2,...", "m", "distances of the exceedance curves",
	              "none: 0 and the 50 and 90 % quantiles of the landing distance"},
	             distanceList);
	app.footer(mpiText());
	if (!parseToolCommandLine(app, argc, argv, g_rank == 0 ? static_cast<std::ostream&>(std::cout) : g_quiet)) return 0;
	if (configPath.empty()) throw InputError("--config is missing: give the ensemble configuration file (TOML)");
	if (dir.empty()) throw InputError("--out = '' is out of range: must be a directory path");
	if (!distanceList.empty()) {
		const OptionInfo info{"distances", "", "D1,D2,...", "m", ""};
		std::stringstream ss(distanceList);
		std::string item;
		while (std::getline(ss, item, ',')) {
			const double d = parseOptionNumber(info, item);
			if (d < 0) throw InputError("--distances = '" + distanceList + "' is out of range: each distance must be >= 0 m");
			opt.distances.push_back(d);
		}
	}
	EnsembleConfig e = readEnsembleConfig(configPath);
	if (flights > 0) e.flights = flights;
	if (seed >= 0) e.seed = std::uint64_t(seed);
	const int nThreads = threads > 0 ? int(threads) : omp_get_max_threads();
	const std::string commandLine = commandLineText(argc, argv);

	// rank 0 checks every flight and prepares DIR; the others wait for its verdict
	std::vector<EnsembleOutcome> results;
	std::unique_ptr<EnsembleRecords> records;
	std::vector<long> todo;
	long kept = 0;
	[[maybe_unused]] int go = 1;  // rank 0's verdict for the other ranks
	if (g_rank == 0) {
		try {
			// the error of the lowest flight index, whatever the threads
			std::string error;
			long errorIndex = e.flights;
			std::atomic<bool> cfdChecked{false};
#pragma omp parallel for schedule(static) num_threads(nThreads)
			for (long i = 0; i < e.flights; ++i) {
				bool later;
#pragma omp critical(wb_ensemble_error)
				later = i > errorIndex;
				if (later) continue;
				try {
					const EnsembleFlight f = sampleFlight(e, i);
					// the model's own checks (a planar model's start); a coupled model once (it builds a grid)
					if (f.config.model != "cfd" || !cfdChecked.exchange(true)) {
						try {
							validateFlightModel(f.config);
						} catch (const InputError& ex) {
							throw InputError("flight " + std::to_string(i) + " (seed " + std::to_string(e.seed) + "): " + ex.what());
						}
					}
				} catch (const InputError& ex) {
#pragma omp critical(wb_ensemble_error)
					if (i < errorIndex) {
						errorIndex = i;
						error = ex.what();
					}
				}
			}
			if (!error.empty()) throw InputError(error);
			const bool existed = std::filesystem::exists(dir);
			try {
				std::filesystem::create_directories(dir);
				records = std::make_unique<EnsembleRecords>(dir, e, e.flights, results);
			} catch (const std::filesystem::filesystem_error& ex) {
				throw InputError("--out = '" + dir + "' cannot be created: " + ex.code().message());
			} catch (...) {
				if (!existed) std::filesystem::remove_all(dir);
				throw;
			}
			kept = long(results.size());
			std::vector<char> have(std::size_t(e.flights), 0);
			for (const EnsembleOutcome& o : results) have[std::size_t(o.index)] = 1;
			for (long i = 0; i < e.flights; ++i)
				if (!have[std::size_t(i)]) todo.push_back(i);
		} catch (...) {
			go = 0;
#ifdef WB_HAVE_MPI
			MPI_Bcast(&go, 1, MPI_INT, 0, MPI_COMM_WORLD);
#endif
			throw;
		}
	}
	// Ctrl-C or a kill: every rank finishes the flights in progress, rank 0 keeps their rows
	std::signal(SIGINT, onInterrupt);
	std::signal(SIGTERM, onInterrupt);
#ifdef WB_HAVE_MPI
	MPI_Bcast(&go, 1, MPI_INT, 0, MPI_COMM_WORLD);
	if (!go) return 2;
	g_flying = true;
	if (g_rank != 0) {
		workerLoop(e, nThreads);
		return 0;
	}
#endif
	g_flying = true;

	// chunks: about 8 per thread of every rank, at most 256 flights
	const long total = long(todo.size());
	const long chunkSize = std::max(1L, std::min(256L, total / (8L * g_ranks * nThreads)));
	std::size_t next = 0;
	auto takeChunk = [&]() {
		std::vector<long> c;
		if (g_interrupt.load()) return c;
		while (next < todo.size() && long(c.size()) < chunkSize) c.push_back(todo[next++]);
		return c;
	};
	const double start = wallSeconds();
	double nextReport = start + 5.0;
	auto absorb = [&](const std::vector<EnsembleOutcome>& rows) {
		if (rows.empty()) return;
#pragma omp critical(wb_ensemble_records)
		{
			records->append(rowsText(rows));
			results.insert(results.end(), rows.begin(), rows.end());
		}
	};
	auto report = [&]() {
		const double now = wallSeconds();
		if (now < nextReport) return;
		nextReport = now + 5.0;
		long doneNow;
#pragma omp critical(wb_ensemble_records)
		doneNow = long(results.size()) - kept;
		const double rate = doneNow / std::max(now - start, 1e-9);
		std::fprintf(stderr, "wb_ensemble: %ld of %ld flights, %.1f flights/s, about %.0f s left\n", doneNow + kept, e.flights, rate,
		             (total - doneNow) / std::max(rate, 1e-9));
	};
#ifdef WB_HAVE_MPI
	int activeWorkers = g_ranks - 1;
#endif
	// rank 0 answers the other ranks' requests: their rows in, the next chunk out
	auto serve = [&](bool wait) {
#ifdef WB_HAVE_MPI
		while (activeWorkers > 0) {
			int flag = 0;
			MPI_Status st;
			if (wait) MPI_Probe(MPI_ANY_SOURCE, kTagRows, MPI_COMM_WORLD, &st), flag = 1;
			else MPI_Iprobe(MPI_ANY_SOURCE, kTagRows, MPI_COMM_WORLD, &flag, &st);
			if (!flag) return;
			int from = 0;
			const std::string text = receiveText(st.MPI_SOURCE, kTagRows, from);
			std::vector<EnsembleOutcome> rows;
			std::istringstream lines(text);
			std::string line;
			while (std::getline(lines, line)) {
				EnsembleOutcome o;
				if (!parseOutcomeRow(line, e.sampled().size(), o)) throw SimulationError("rank " + std::to_string(from) + " sent a malformed row");
				rows.push_back(o);
			}
			absorb(rows);
			const std::vector<long> c = takeChunk();
			MPI_Send(c.data(), int(c.size()), MPI_LONG, from, kTagWork, MPI_COMM_WORLD);
			if (c.empty()) --activeWorkers;
		}
#else
		(void)wait;
#endif
	};
	auto between = [&]() {
		serve(false);
		report();
	};
	while (true) {
		const std::vector<long> c = takeChunk();
		if (c.empty()) break;
		flyChunk(e, c, nThreads, [&](const EnsembleOutcome& o) { absorb({o}); }, between);
		between();
	}
	serve(true);
	records->sync();
	g_flying = false;
	// a rank that was interrupted alone returns fewer rows than it was given
	if (g_interrupt.load() || long(results.size()) < e.flights) {
		std::fprintf(stderr, "wb_ensemble: interrupted with %zu of %ld flights finished (kept in %s); run the same command again to continue\n",
		             results.size(), e.flights, EnsembleRecords::path(dir).c_str());
		return 130;
	}

	// the outputs, each complete or absent
	std::sort(results.begin(), results.end(), [](const EnsembleOutcome& a, const EnsembleOutcome& b) { return a.index < b.index; });
	const ImpactGrid grid = impactGrid(results, opt);
	Json summary = ensembleSummary(e, results, opt, grid);
	summary.set("kept_from_records", Json(kept));
	summary.set("ranks", Json(g_ranks));
	summary.set("threads_per_rank", Json(nThreads));
	summary.set("mpi", Json(mpiText()));
	recordProvenance(summary, commandLine);
	writeFileAtomically(dir + "/flights.csv", flightsCsv(e, results));
	writeFileAtomically(dir + "/impact_density.csv", impactGridCsv(grid, e.flights));
	writeFileAtomically(dir + "/ensemble_summary.json", summary.dump(2));
	footprintPicture(results).writePng(dir + "/footprint.png");
	distributionsPicture(results).writePng(dir + "/distributions.png");
	exceedancePicture(results, summary).writePng(dir + "/exceedance.png");
	impactDensityPicture(grid, opt).writePng(dir + "/impact_density.png");
	long landed = 0;
	for (const EnsembleOutcome& o : results) landed += o.landed ? 1 : 0;
	std::printf("wb_ensemble: %ld flights (%ld kept from an earlier run, %ld landed) on %d rank(s) x %d thread(s); wrote %s/flights.csv, "
	            "ensemble_summary.json, impact_density.csv and 4 PNGs\n",
	            e.flights, kept, landed, g_ranks, nThreads, dir.c_str());
	return 0;
}

#ifdef WB_HAVE_MPI
// a rank other than 0 keeps quiet about bad input (rank 0 prints the one error line); an error
// while flying is its own
int runQuiet(int argc, char** argv)
{
	try {
		return run(argc, argv);
	} catch (const std::exception& ex) {
		if (g_flying) std::fprintf(stderr, "wb_ensemble: rank %d: %s\n", g_rank, ex.what());
		return dynamic_cast<const InputError*>(&ex) || dynamic_cast<const SimulationError*>(&ex) ? 2 : 1;
	}
}

#endif

}  // namespace

int main(int argc, char** argv)
{
#ifdef WB_HAVE_MPI
	int provided = 0;
	MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
	MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
	MPI_Comm_size(MPI_COMM_WORLD, &g_ranks);
	const int rc = g_rank == 0 ? wb::runToolMain("wb_ensemble", run, argc, argv) : runQuiet(argc, argv);
	// a rank that failed while the others wait for it stops them
	if (rc != 0 && g_flying && g_ranks > 1) MPI_Abort(MPI_COMM_WORLD, rc);
	MPI_Finalize();
	return rc;
#else
	return wb::runToolMain("wb_ensemble", run, argc, argv);
#endif
}
