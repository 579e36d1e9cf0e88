// wb_sweep: the seed's parametric study (Kakimpa et al. 2012, section 5 and Fig 5): 36 flights of
// one plate with alpha0 = -85, -80, ..., 90 deg, flown in parallel (OpenMP, one world per
// flight, --jobs at a time), summarised against the Lin et al. (2006) fit and the seed's Eq 24.
//
// Outputs in --out DIR (created if missing). Each flight's files are written as soon as it
// completes, each through a temporary and a rename, the summary last:
//   flight_a<alpha0>.csv           Kt_star,Kx_star,Ky_star,u_over_U,omega_star (every --every-th step)
//   flight_a<alpha0>_traj.csv      the whole trajectory in wb_flight's CSV format (every step)
//   flight_a<alpha0>_summary.json  wb_flight's summary of the flight (inputs, version, command line)
// then, once all 36 are there, sweep_summary.json and fig5.png. Started again on the same DIR, a
// sweep keeps every complete flight (its three files exist and its recorded inputs equal this
// run's) and flies only the others; a flight recorded with other inputs is an error naming the
// file and the option. The summary and the figure are computed from the same data either way (the
// files round-trip exactly), so a resumed sweep writes the summary of an uninterrupted one.
// Exit codes as wb_flight: 0 success, 2 bad input or a broken simulation guard, 1 unexpected.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <omp.h>

#include "atomic_file.h"
#include "canvas.h"
#include "cli.h"
#include "cli11_app.h"
#include "fig5_plot.h"
#include "flight.h"
#include "flight_options.h"
#include "json.h"
#include "plot.h"
#include "provenance.h"
#include "sweep_flights.h"
#include "trajectory_csv.h"
#include "windborne/dimensionless.h"
#include "windborne/errors.h"

namespace {

using namespace wb;

const double kKtTargets[4] = {2.0, 4.0, 6.0, 8.0};

std::string stem(const FlightConfig& c) { return sweepFlightStem(c.alpha0_deg); }

std::string sweepCsv(const SweepFlight& f, long every)
{
	const FlightConfig& c = f.config;
	std::string out = "Kt_star,Kx_star,Ky_star,u_over_U,omega_star\n";
	const std::vector<const FlightRow*> rows = flightRows(f);
	for (std::size_t i = 0; i < rows.size(); ++i) {
		if (static_cast<long>(i) % every != 0 && i + 1 != rows.size()) continue;
		const FlightRow& row = *rows[i];
		const btVector3 Wv = btVector3(c.wind, 0, 0) - row.v_WP;
		const double V = std::max(Wv.length(), 1e-6);
		const double v[5] = {ktStar(row.t, f.K(), c), kxStar(row.x_WP.x(), f.K(), c),
		                     kxStar(row.x_WP.y() - c.height, f.K(), c), row.v_WP.x() / c.wind,
		                     row.w_WP.z() * c.geometry.length / V};
		for (int k = 0; k < 5; ++k) {
			// a CSV has no spelling for NaN either; the flight's rows are finite, so is this
			if (!std::isfinite(v[k]))
				throw SimulationError("sweep CSV of " + stem(c) + ": a non-finite value at t = " + formatNumber(row.t));
			if (k) out += ',';
			out += jsonNumber(v[k]);
		}
		out += '\n';
	}
	return out;
}

Canvas fig5(const std::vector<SweepFlight>& fs)
{
	const int W = 1500, H = 640, top = 36;
	Canvas cv(W, H);
	const std::vector<Rgb> pal = palette(static_cast<int>(fs.size()));
	char head[200];
	std::snprintf(head, sizeof head, "wb_sweep: %zu flights, model %s, K = %.2f, alpha0 = -85..90 deg; line colour: alpha0 (bar at the right)",
	              fs.size(), fs[0].config.model.c_str(), fs[0].K());
	cv.text(12, 10, head, {0, 0, 0}, 2);
	Fig5Plot fig;
	for (std::size_t i = 0; i < fs.size(); ++i) {
		const std::string label =
		    i == 0 || i + 1 == fs.size() ? "flight, alpha0 = " + formatNumber(fs[i].config.alpha0_deg) + " deg" : "";
		fig.addFlight(fs[i], pal[i], label, label);
	}
	if (fs.size() > 1) {
		std::vector<double> alpha0;
		for (const SweepFlight& f : fs) alpha0.push_back(f.config.alpha0_deg);
		fig.setColourBar("alpha0 [deg]", alpha0, pal);
	}
	fig.draw(cv, 0, top, W, H - top);
	return cv;
}

// The sweep's summary, from the 36 flights' summaries and trajectories.
Json sweepSummary(const std::vector<SweepFlight>& fs, long every)
{
	const SweepFlight& f0 = fs[0];
	Json s = Json::object();
	s.set("model", Json(f0.config.model));
	s.set("K", f0.summary["K"]);
	s.set("Fr_L", f0.summary["Fr_L"]);
	s.set("D", f0.summary["D"]);
	s.set("n_flights", Json(static_cast<long>(fs.size())));
	Json at = Json::array();
	for (double T : kKtTargets) at.push(kxStatisticsJson(kxStatisticsAt(fs, T)));
	s.set("Kx_star_at_Kt_star", at);
	const FinalSpeedStatistics u = finalSpeedStatistics(fs);
	s.set("sigma_u", u.sigma_u);
	s.set("u_over_U_final_mean", u.mean);
	s.set("u_over_U_rms_vs_fit", u.rmsVsFit);
	s.set("sigma_u_experiment_lin2006", kLinSigmaU);
	std::map<std::string, long> modes;
	for (const SweepFlight& f : fs) ++modes[f.summary["flight_mode"].asString()];
	Json mj = Json::object();
	for (const auto& m : modes) mj.set(m.first, Json(m.second));
	s.set("modes", mj);
	Json fl = Json::array(), reused = Json::array();
	for (const SweepFlight& f : fs) {
		const std::string name = stem(f.config);
		Json e = Json::object();
		e.set("alpha0", f.config.alpha0_deg);
		e.set("flight_time", f.flightTime());
		e.set("t_star", f.summary["t_star"]);
		e.set("Kt_star_end", ktStar(f.flightTime(), f.K(), f.config));
		e.set("Kx_star_end", finalKx(f));
		e.set("mode", f.summary["flight_mode"]);
		e.set("u_over_U_final", finalUOverU(f));
		e.set("omega_star_mean", f.summary["omega_star_mean"]);
		e.set("landed", Json(f.landed()));
		e.set("csv", Json(name + ".csv"));
		e.set("trajectory", Json(name + "_traj.csv"));
		e.set("summary", Json(name + "_summary.json"));
		e.set("version", f.summary.has("version") ? f.summary["version"] : Json());
		e.set("reused", Json(f.reused));
		if (f.reused) reused.push(Json(f.config.alpha0_deg));
		fl.push(e);
	}
	s.set("flights", fl);
	s.set("reused_flights", reused);
	s.set("coefficients", f0.summary["coefficients"]);
	Json in = flightInputs(f0.config);
	in.set("alpha0_deg", Json(fs.size() == 36 ? std::string("-85:5:90") : std::string("list")));
	in.set("every", Json(every));
	s.set("inputs", in);
	return s;
}

std::string readFile(const std::string& path)
{
	std::ifstream in(path, std::ios::binary);
	std::ostringstream os;
	os << in.rdbuf();
	return os.str();
}

bool exists(const std::string& path)
{
	std::error_code ec;
	return std::filesystem::is_regular_file(path, ec);
}

// A complete flight recorded in DIR, or false if it has to be flown. A summary recorded with
// other inputs (or another content of the coefficient file, `fingerprint`), or one that cannot be
// read back, is an error naming the file.
bool readKeptFlight(const std::string& dir, const FlightConfig& c, const std::string& fingerprint, SweepFlight& f)
{
	const std::string base = dir + "/" + stem(c);
	const std::string sumPath = base + "_summary.json", trajPath = base + "_traj.csv";
	if (!exists(sumPath)) return false;
	const std::string where = "--out = '" + dir + "': " + stem(c) + "_summary.json";
	Json rec;
	try {
		rec = parseJson(readFile(sumPath));
	} catch (const InputError& e) {
		throw InputError(where + " cannot be read back (" + e.what() + "): delete it to fly the flight again");
	}
	if (!rec.isObject() || !rec.has("inputs") || !rec["inputs"].isObject())
		throw InputError(where + " has no inputs block: delete it to fly the flight again");
	InputDifference d;
	if (!sameFlightInputs(rec["inputs"], c, d))
		throw InputError(where + " was flown with " + d.option + " = " + d.recorded + ", this run has " + d.option +
		                 " = " + d.current + ": use the same options, another --out, or delete the flight's files");
	if (!fingerprint.empty()) {
		const Json& co = rec.has("coefficients") ? rec["coefficients"] : Json();
		const std::string was = co.isObject() && co.has("fnv1a64") && co["fnv1a64"].isString() ? co["fnv1a64"].asString() : "";
		if (was != fingerprint)
			throw InputError(where + " was flown with another content of --coefficients = '" + c.coefficients +
			                 "' (FNV-1a " + (was.empty() ? "none" : was) + ", now " + fingerprint +
			                 "): use the same table, another --out, or delete the flight's files");
	}
	if (!exists(trajPath) || !exists(base + ".csv")) return false;
	f.config = c;
	f.summary = rec;
	f.reused = true;
	try {
		f.rows = readTrajectoryCsv(trajPath);
		requireSweepSummaryValues(rec);
	} catch (const InputError& e) {
		throw InputError("--out = '" + dir + "': the kept flight " + stem(c) + " cannot be read back (" + e.what() +
		                 "): delete its files to fly it again");
	}
	return true;
}

int run(int argc, char** argv)
{
	CLI::App app("Flies alpha0 = -85, -80, ..., 90 deg (36 flights, OpenMP) and compares Kx*(Kt*) and u/U(Kx*)\n"
	             "with Lin et al. (2006) and the seed's Eq 24 (its Fig 5). Each flight's files are written as soon\n"
	             "as it completes; started again on the same --out, the sweep keeps the flights already complete\n"
	             "(same inputs) and flies only the others. --every thins the flight_a<alpha0>.csv tables; the\n"
	             "_traj.csv trajectories keep every step.",
	             "wb_sweep");
	setupToolApp(app, std::string("wb_sweep ") + windborneVersion());
	FlightConfig base;
	Cli11Options options(app);
	options.omit({"alpha0", "yaw"});  // alpha0 is swept; the sweep is planar-compatible (yaw 0)
	visitFlightOptions(options, base);
	std::string dir = "sweep";
	options.group("Sweep", "");
	options.text({"out", "", "DIR", "", "output directory, created if missing"}, dir);
	SweepRunOptions sweepOptions;
	sweepOptions.jobs = omp_get_max_threads();
	visitSweepRunOptions(options, sweepOptions);
	const long& jobs = sweepOptions.jobs;
	const std::string& alphaList = sweepOptions.alpha0_list;
	app.footer(stepBoundHelp());
	if (!parseToolCommandLine(app, argc, argv, std::cout)) return 0;
	if (dir.empty()) throw InputError("--out = '' is out of range: must be a directory path");
	if (!gravityScaled(base))
		throw InputError("--gravity = " + formatNumber(base.gravity) +
		                 " m/s^2 is out of range: must be > 0 m/s^2 for wb_sweep (its Kt*, Kx* and Fig 5 are scaled by g)");
	const std::string commandLine = commandLineText(argc, argv);
	// the trajectories keep every step (a resumed sweep reads them back); --every thins flight_a<alpha0>.csv
	const long every = base.every;
	base.every = 1;

	// the seed's 36 angles, or the subset asked for
	const std::vector<double> alphas = sweepAlphas(alphaList);
	// the configurations; every one validated before any flight starts. A coupled flight keeps its
	// outputs (VTK, snapshots, checkpoints) in a folder of its own, and continues its checkpoint
	// when one is there
	std::vector<FlightConfig> cs;
	for (double a : alphas) {
		FlightConfig c = base;
		c.alpha0_deg = a;
		if (c.model == "cfd") {
			c.cfd.out_dir = dir + "/" + stem(c) + "_cfd";
			const std::string ck = c.cfd.out_dir + "/checkpoint.bin";
			if (c.cfd.checkpoint_every > 0 && std::filesystem::exists(ck)) c.cfd.restart = ck;
		}
		validateFlightConfig(c);
		cs.push_back(c);
	}
	validateFlightModel(cs.front());

	// flights already complete in DIR (all checked before anything is flown or written)
	std::vector<SweepFlight> fs(cs.size());
	std::vector<int> toFly;
	const std::string fingerprint = coefficientsFingerprint(base);
	for (std::size_t i = 0; i < cs.size(); ++i)
		if (!readKeptFlight(dir, cs[i], fingerprint, fs[i])) toFly.push_back(static_cast<int>(i));

	std::error_code ec;
	std::filesystem::create_directories(dir, ec);
	if (ec || !std::filesystem::is_directory(dir))
		throw InputError("--out = '" + dir + "' cannot be created as a directory: " + ec.message());

	// fly the others, --jobs at a time; each flight's files as soon as it completes, summary last
	const auto t0 = std::chrono::steady_clock::now();
	SweepFailures failures(cs.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(static_cast<int>(jobs))
	for (int k = 0; k < static_cast<int>(toFly.size()); ++k) {
		const std::size_t i = static_cast<std::size_t>(toFly[std::size_t(k)]);
		failures.guard(i, [&] {
			FlightResult r = runFlight(cs[i]);
			SweepFlight& f = fs[i];
			f.config = cs[i];
			f.summary = flightSummary(cs[i], r);
			recordProvenance(f.summary, commandLine);
			f.rows = std::move(r.rows);
			const std::string path = dir + "/" + stem(cs[i]);
			writeFileAtomically(path + ".csv", sweepCsv(f, every));
			writeFileAtomically(path + "_traj.csv", trajectoryCsv(f.rows));
			writeFileAtomically(path + "_summary.json", f.summary.dump(2));
		});
	}
	const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
	failures.throwFirst(cs);
	// a kept flight's table follows this run's --every
	for (const SweepFlight& f : fs)
		if (f.reused) {
			const std::string path = dir + "/" + stem(f.config) + ".csv", csv = sweepCsv(f, every);
			if (readFile(path) != csv) writeFileAtomically(path, csv);
		}

	Json s = sweepSummary(fs, every);
	s.set("wall_time_s", wall);
	s.set("jobs", Json(jobs));
	recordProvenance(s, commandLine);
	const std::string png = fig5(fs).encodePng();
	writeFileAtomically(dir + "/sweep_summary.json", s.dump(2));
	try {
		writeFileAtomically(dir + "/fig5.png", png);
	} catch (...) {
		std::remove((dir + "/sweep_summary.json").c_str());
		throw;
	}
	std::cout << "wb_sweep: " << toFly.size() << " flights flown in " << wall << " s wall, "
	          << fs.size() - toFly.size() << " kept; wrote " << dir << "/sweep_summary.json, " << dir
	          << "/fig5.png and the flights' files\n";
	return 0;
}

}  // namespace

int main(int argc, char** argv)
{
	return wb::runToolMain("wb_sweep", run, argc, argv);
}
