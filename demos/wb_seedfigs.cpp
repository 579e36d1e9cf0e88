// wb_seedfigs: the seed's comparison figures (Kakimpa, Hargreaves & Owen 2012, Figs 5, 8 and 9)
// and a flight-mode map from one or more labelled sweep folders (wb_sweep --out DIR; any subset of
// alpha0 each): `--sweep CFD=runs/cfd3d_n10 --sweep QS1=runs/qs1 --sweep QS2=runs/qs2`.
//
// Reads, per sweep folder, every flight_a<alpha0>_summary.json (wb_flight's summary; the flight's
// configuration is rebuilt from its inputs block) and flight_a<alpha0>_traj.csv (wb_flight's
// trajectory, world frame; rows with t < 0 are a hold before the release and are left out). Each
// flight is used from the release to the impact state. Writes into --out DIR:
//   fig5.png      (a) Kx* against Kt*, (b) u/U against Kx*, every flight of every sweep, with Lin
//                 et al. (2006) +-0.134, the seed's Eq 24, 1 - exp(-sqrt(1.8 Kx*)) +-0.0814 and
//                 each sweep's sigma_u (sample std of the final u/U) next to 0.0814 and 0.162
//   fig8.png      alpha0 = 90, 55, +30, -30 deg: omega*_z = w_z L / V and |v| / U against
//                 Kt* = K g t / U, and Ky* = K g (y - H) / U^2 against Kx* = K g x / U^2
//   fig9.png      phase-averaged C_D, C_L, C_M of the alpha0 = 30 deg flight against the
//                 effective angle of attack, and their cycle means
//   modes.png, modes.json   the flight mode and t* = g t / U of every flight against the seed's
//   figures.json  the numbers behind the figures
// Fig 9's definitions (docs/models/static-coefficients.md; demos/common/phase_average.h): relative wind
// W = U e_x - v (U from the summary's inputs), V = |W|, w = W / V, q = rho V^2 / 2, A = L W;
// C_D = F.w / (q A), C_L = F.(e_z x w) / (q A), C_M = M_z / (q A L), F and M the trajectory's
// aerodynamic force and moment about the centroid; alpha = wrap(beta - theta), beta = atan2(W_y,
// W_x), theta the chord's angle about +Z from the quaternion, folded into [0, 180) deg. A cycle is
// a half turn of the plate relative to the wind (the plate maps onto itself after a half turn, so
// its loads have period 180 deg in alpha): the unwrapped alpha crosses a multiple of 180 deg. The
// last --cycles cycles end at the last crossing before the impact; the rows' loads are binned in
// --bins bins of alpha, time-weighted. A flight with fewer cycles does not autorotate: the figure
// says so instead of plotting it.
//
// Every output is computed before the first is written; each is written through a temporary and
// a rename, and if one fails the ones written before it are removed (and --out if this run made
// it). Exit codes: 0 success, 2 bad input (one line naming the option), 1 unexpected.
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "atomic_file.h"
#include "cli.h"
#include "cli11_app.h"
#include "json.h"
#include "mode_map.h"
#include "provenance.h"
#include "seed_figures.h"
#include "sweep_flights.h"
#include "windborne/errors.h"

namespace {

using namespace wb;

// letters, digits and _ - + . (legends, JSON keys)
bool validLabel(const std::string& s)
{
	if (s.empty() || s.size() > 16) return false;
	for (char c : s)
		if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '+' || c == '.')) return false;
	return true;
}

bool sameFolder(const std::string& a, const std::string& b)
{
	std::error_code ec;
	return std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec) && std::filesystem::equivalent(a, b, ec);
}

// LABEL=DIR arguments, checked and read
std::vector<LabelledSweep> readSweeps(const std::vector<std::string>& args)
{
	if (args.empty()) throw InputError("--sweep is required: give one or more --sweep LABEL=DIR (a wb_sweep --out folder)");
	if (args.size() > static_cast<std::size_t>(kMaxSweeps))
		throw InputError("--sweep is given " + std::to_string(args.size()) + " times: at most " + std::to_string(kMaxSweeps) +
		                 " sweeps");
	std::vector<LabelledSweep> out;
	std::set<std::string> labels;
	for (const std::string& a : args) {
		const std::size_t eq = a.find('=');
		if (eq == std::string::npos || eq + 1 == a.size())
			throw InputError("--sweep = '" + a + "' is not LABEL=DIR (e.g. --sweep QS2=runs/qs2)");
		LabelledSweep s;
		s.label = a.substr(0, eq);
		s.dir = a.substr(eq + 1);
		if (!validLabel(s.label))
			throw InputError("--sweep = '" + a + "': the label '" + s.label +
			                 "' is out of range: must be 1 to 16 letters, digits or _ - + .");
		if (!labels.insert(s.label).second) throw InputError("--sweep = '" + a + "': the label '" + s.label + "' is given twice");
		const std::string where = "--sweep = '" + a + "'";
		for (const LabelledSweep& o : out)
			if (sameFolder(o.dir, s.dir)) throw InputError(where + ": the folder is also --sweep " + o.label + "'s");
		const std::vector<double> alphas = sweepFolderAlphas(s.dir, "--sweep " + s.label);
		if (alphas.empty())
			throw InputError(where + ": no flight in the folder (no flight_a<alpha0>_summary.json; is it a wb_sweep --out folder?)");
		for (double al : alphas) {
			try {
				s.flights.push_back(readSweepFlight(s.dir, al));
			} catch (const InputError& e) {
				throw InputError(where + ": " + e.what());
			}
		}
		s.colour = sweepColour(static_cast<int>(out.size()));
		out.push_back(std::move(s));
	}
	return out;
}

// writes every file or none: a failure removes the ones written before it
void writeAll(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files)
{
	std::error_code ec;
	const bool existed = std::filesystem::exists(dir, ec);
	if (existed && !std::filesystem::is_directory(dir, ec)) throw InputError("--out = '" + dir + "' is a file, not a directory");
	std::filesystem::create_directories(dir, ec);
	if (ec || !std::filesystem::is_directory(dir))
		throw InputError("--out = '" + dir + "' cannot be created as a directory: " + ec.message());
	std::vector<std::string> done;
	try {
		for (const auto& f : files) {
			const std::string path = dir + "/" + f.first;
			try {
				writeFileAtomically(path, f.second);
			} catch (const InputError& e) {
				throw InputError("--out = '" + dir + "': " + e.what());
			}
			done.push_back(path);
		}
	} catch (...) {
		for (const std::string& p : done) std::remove(p.c_str());
		if (!existed) std::filesystem::remove(dir, ec);
		throw;
	}
}

int run(int argc, char** argv)
{
	CLI::App app("Draws the seed's Figs 5, 8 and 9 (Kakimpa et al. 2012) and a flight-mode map from one or more labelled\n"
	             "sweep folders (wb_sweep --out DIR, any subset of alpha0), e.g.\n"
	             "  wb_seedfigs --sweep CFD=runs/cfd3d_n10 --sweep QS1=runs/qs1 --sweep QS2=runs/qs2 --out figs\n"
	             "and writes fig5.png, fig8.png, fig9.png, modes.png, modes.json and figures.json into --out\n"
	             "(docs/seed-figures.md).",
	             "wb_seedfigs");
	setupToolApp(app, std::string("wb_seedfigs ") + windborneVersion());
	Cli11Options options(app);
	std::vector<std::string> sweepArgs;
	std::string out = "seedfigs";
	long bins = 12, cycles = 3;
	options.group("Input", "");
	options.repeatedText({"sweep", "", "LABEL=DIR", "", "a sweep folder and its label in the legends",
	                      "LABEL: 1 to 16 letters, digits or _ - + .; up to 6 sweeps"},
	                     sweepArgs);
	options.group("Output", "");
	options.text({"out", "", "DIR", "", "output folder, created if missing"}, out);
	options.group("Fig 9", "the phase average of the alpha0 = 30 deg flight");
	options.integer({"bins", "", "N", "", "bins of the effective angle of attack over [0, 180) deg"}, bins, 2, 90);
	options.integer({"cycles", "", "N", "", "the last complete half-turn cycles before the impact that are averaged"}, cycles,
	                1, 100);
	if (!parseToolCommandLine(app, argc, argv, std::cout)) return 0;
	if (out.empty()) throw InputError("--out = '' is out of range: must be a directory path");
	const std::string commandLine = commandLineText(argc, argv);

	const std::vector<LabelledSweep> sweeps = readSweeps(sweepArgs);
	for (const LabelledSweep& s : sweeps)
		if (sameFolder(out, s.dir))
			throw InputError("--out = '" + out + "' is the folder of --sweep " + s.label + " (its fig5.png would be replaced): choose another");

	SeedFigureOptions o;
	o.bins = static_cast<int>(bins);
	o.cycles = static_cast<int>(cycles);
	const std::vector<PhaseAverage> averages = fig9Averages(sweeps, o);
	Json figures = figuresJson(sweeps, averages, o);
	Json modes = modeMapJson(sweeps);
	Json inputs = Json::object();
	Json sj = Json::array();
	for (const LabelledSweep& s : sweeps) {
		Json e = Json::object();
		e.set("label", Json(s.label));
		e.set("dir", Json(s.dir));
		sj.push(e);
	}
	inputs.set("sweeps", sj);
	inputs.set("bins", Json(bins));
	inputs.set("cycles", Json(cycles));
	figures.set("inputs", inputs);
	modes.set("inputs", inputs);
	recordProvenance(figures, commandLine);
	recordProvenance(modes, commandLine);
	// everything in memory first: a failure leaves nothing behind
	const std::vector<std::pair<std::string, std::string>> files = {
	    {"fig5.png", seedFig5(sweeps).encodePng()},     {"fig8.png", seedFig8(sweeps).encodePng()},
	    {"fig9.png", seedFig9(sweeps, averages, o).encodePng()}, {"modes.png", modeMapFigure(sweeps).encodePng()},
	    {"modes.json", modes.dump(2)},                  {"figures.json", figures.dump(2)}};
	writeAll(out, files);
	std::size_t n = 0;
	for (const LabelledSweep& s : sweeps) n += s.flights.size();
	std::cout << "wb_seedfigs: " << sweeps.size() << " sweeps, " << n << " flights; wrote " << out << "/fig5.png, fig8.png, fig9.png, "
	          << "modes.png, modes.json and figures.json\n";
	return 0;
}

}  // namespace

int main(int argc, char** argv)
{
	return wb::runToolMain("wb_seedfigs", run, argc, argv);
}
