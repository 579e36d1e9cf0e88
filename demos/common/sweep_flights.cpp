#include "sweep_flights.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli.h"
#include "flight_options.h"
#include "trajectory_csv.h"
#include "windborne/errors.h"

namespace wb {

void SweepFailures::throwFirst(const std::vector<FlightConfig>& cs) const
{
	for (std::size_t i = 0; i < m_kind.size(); ++i) {
		if (m_kind[i] == Kind::None) continue;
		const std::string where = "flight alpha0 = " + formatNumber(cs[i].alpha0_deg) + " deg: ";
		if (m_kind[i] == Kind::Simulation)
			throw InputError("--dt = " + formatNumber(cs[i].dt) + " s: the simulation stopped in " + where + m_what[i] +
			                 " (use a smaller --dt)");
		if (m_kind[i] == Kind::Input) throw InputError(where + m_what[i]);
		throw std::runtime_error(where + m_what[i]);
	}
}

void visitSweepRunOptions(OptionVisitor& v, SweepRunOptions& s)
{
	v.integer({"jobs", "", "N", "", "flights flown at the same time",
	           "OpenMP threads; the default is the OpenMP thread count (OMP_NUM_THREADS)"},
	          s.jobs, 1, 1024);
	v.text({"alpha0-list", "", "A,B,...", "deg", "fly only these alpha0",
	        "a subset of the seed's -85, -80, ..., 90 (default all 36)"},
	       s.alpha0_list);
}

std::vector<double> sweepAlphas(const std::string& list)
{
	std::vector<double> alphas;
	for (int a = -85; a <= 90; a += 5) alphas.push_back(a);
	if (list.empty()) return alphas;
	const OptionInfo info{"alpha0-list", "", "A,B,...", "deg", ""};
	std::vector<double> chosen;
	std::stringstream ss(list);
	std::string item;
	while (std::getline(ss, item, ',')) {
		const double a = parseOptionNumber(info, item);
		if (std::find(alphas.begin(), alphas.end(), a) == alphas.end() ||
		    std::find(chosen.begin(), chosen.end(), a) != chosen.end())
			throw InputError("--alpha0-list = '" + list + "' is out of range: each entry must be one of the seed's -85, -80, ..., 90 deg, once");
		chosen.push_back(a);
	}
	if (chosen.empty()) throw InputError("--alpha0-list = '' is out of range: must list at least one alpha0");
	std::sort(chosen.begin(), chosen.end());
	return chosen;
}

std::string sweepFlightStem(double alpha0_deg) { return "flight_a" + formatNumber(alpha0_deg); }

std::vector<const FlightRow*> flightRows(const SweepFlight& f)
{
	std::vector<const FlightRow*> out;
	for (const FlightRow& row : f.rows) {
		if (row.t < 0) continue;
		if (f.landed() && row.t > f.flightTime()) break;
		out.push_back(&row);
	}
	return out;
}

bool kxAt(const SweepFlight& f, double T, double& kx)
{
	const std::vector<const FlightRow*> rows = flightRows(f);
	for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
		const double a = ktStar(rows[i]->t, f.K(), f.config), b = ktStar(rows[i + 1]->t, f.K(), f.config);
		if (a <= T && T <= b) {
			const double u = b > a ? (T - a) / (b - a) : 0.0;
			kx = kxStar(rows[i]->x_WP.x() + u * (rows[i + 1]->x_WP.x() - rows[i]->x_WP.x()), f.K(), f.config);
			return true;
		}
	}
	return false;
}

double finalUOverU(const SweepFlight& f)
{
	return (f.landed() ? f.summary["impact"]["vx"].asNumber() : f.rows.back().v_WP.x()) / f.wind();
}

double finalKx(const SweepFlight& f)
{
	return kxStar(f.landed() ? f.summary["impact"]["x"].asNumber() : f.rows.back().x_WP.x(), f.K(), f.config);
}

void meanStd(const std::vector<double>& v, double& mean, double& sd)
{
	mean = 0;
	sd = 0;
	if (v.empty()) return;
	for (double x : v) mean += x;
	mean /= static_cast<double>(v.size());
	if (v.size() < 2) return;
	for (double x : v) sd += (x - mean) * (x - mean);
	sd = std::sqrt(sd / static_cast<double>(v.size() - 1));
}

KxStatistics kxStatisticsAt(const std::vector<SweepFlight>& fs, double T)
{
	KxStatistics s;
	s.Kt_star = T;
	std::vector<double> v;
	for (const SweepFlight& f : fs) {
		double kx = 0;
		if (kxAt(f, T, kx)) v.push_back(kx);
		else if (f.landed()) ++s.landedBefore;
		else ++s.endedBefore;
	}
	s.n = static_cast<long>(v.size());
	meanStd(v, s.mean, s.sd);
	return s;
}

Json kxStatisticsJson(const KxStatistics& s)
{
	Json e = Json::object();
	e.set("Kt_star", s.Kt_star);
	e.set("n", Json(s.n));
	e.set("landed_before", Json(s.landedBefore));
	e.set("ended_before", Json(s.endedBefore));
	e.set("Kx_star_mean", s.n == 0 ? Json() : Json(s.mean));
	e.set("Kx_star_std", s.n == 0 ? Json() : Json(s.sd));
	e.set("lin2006", linKxStar(s.Kt_star));
	e.set("lin2006_sigma", kLinSigmaKx);
	e.set("eq24", eq24KxStar(s.Kt_star));
	return e;
}

FinalSpeedStatistics finalSpeedStatistics(const std::vector<SweepFlight>& fs)
{
	FinalSpeedStatistics s;
	std::vector<double> uf;
	double rms = 0;
	for (const SweepFlight& f : fs) {
		uf.push_back(finalUOverU(f));
		const double d = uf.back() - linUOverU(finalKx(f));
		rms += d * d;
	}
	s.n = static_cast<long>(uf.size());
	meanStd(uf, s.mean, s.sigma_u);
	s.rmsVsFit = uf.empty() ? 0.0 : std::sqrt(rms / static_cast<double>(uf.size()));
	return s;
}

namespace {

// the value at a dotted path ("impact.vx") of the wanted type; InputError naming the path otherwise
void requireValue(const Json& root, const std::string& path, Json::Type want, const char* what)
{
	const Json* v = &root;
	std::size_t start = 0;
	while (true) {
		const std::size_t dot = path.find('.', start);
		const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
		if (!v->isObject() || !v->has(key)) throw InputError("the summary has no " + path);
		v = &(*v)[key];
		if (dot == std::string::npos) break;
		start = dot + 1;
	}
	if (v->type() != want) throw InputError("the summary's " + path + " = " + v->dump(0) + " is not " + what);
}

}  // namespace

void requireSweepSummaryValues(const Json& rec)
{
	const Json::Type num = Json::Type::Number, str = Json::Type::String;
	requireValue(rec, "K", num, "a number");
	requireValue(rec, "landed", Json::Type::Bool, "true or false");
	requireValue(rec, "flight_time", num, "a number");
	requireValue(rec, "flight_mode", str, "a string");
	requireValue(rec, "omega_star_mean", num, "a number");
	requireValue(rec, "t_star", num, "a number");
	requireValue(rec, "coefficients.source", str, "a string");
	if (rec["landed"].asBool()) {
		requireValue(rec, "impact.x", num, "a number");
		requireValue(rec, "impact.vx", num, "a number");
	}
}

namespace {

std::string readWholeFile(const std::string& path)
{
	std::ifstream in(path, std::ios::binary);
	if (!in) throw InputError(path + ": cannot open the file for reading");
	std::ostringstream os;
	os << in.rdbuf();
	return os.str();
}

}  // namespace

std::vector<double> sweepFolderAlphas(const std::string& dir, const std::string& option)
{
	std::error_code ec;
	if (!std::filesystem::is_directory(dir, ec))
		throw InputError(option + " = '" + dir + "' is not a directory");
	std::vector<double> out;
	const std::string head = "flight_a", tail = "_summary.json";
	std::filesystem::directory_iterator it(dir, ec), end;
	if (ec) throw InputError(option + " = '" + dir + "' cannot be read: " + ec.message());
	for (; it != end; it.increment(ec)) {
		if (ec) throw InputError(option + " = '" + dir + "' cannot be read: " + ec.message());
		const std::string n = it->path().filename().string();
		if (n.size() <= head.size() + tail.size() || n.compare(0, head.size(), head) != 0 ||
		    n.compare(n.size() - tail.size(), tail.size(), tail) != 0)
			continue;
		double a = 0;
		// only names wb_sweep writes: the shortest text of alpha0 (flight_a-85, flight_a2.5)
		if (!readFiniteNumber(n.substr(head.size(), n.size() - head.size() - tail.size()), a) ||
		    sweepFlightStem(a) + tail != n)
			continue;
		out.push_back(a);
	}
	std::sort(out.begin(), out.end());
	return out;
}

SweepFlight readSweepFlight(const std::string& dir, double alpha0_deg)
{
	const std::string stem = sweepFlightStem(alpha0_deg);
	const std::string sumPath = dir + "/" + stem + "_summary.json", trajPath = dir + "/" + stem + "_traj.csv";
	SweepFlight f;
	try {
		f.summary = parseJson(readWholeFile(sumPath));
		if (!f.summary.isObject()) throw InputError("not a JSON object");
		requireSweepSummaryValues(f.summary);
		if (!(f.K() > 0)) throw InputError("K = " + formatNumber(f.K()) + " is out of range: must be > 0 (a flight with g > 0)");
		if (!f.summary.has("inputs")) throw InputError("no inputs block");
		const Json& in = f.summary["inputs"];
		InputsReader reader(in);
		visitFlightOptions(reader, f.config);
		for (const char* key : {"wind", "gravity", "height", "length", "width", "air_density", "alpha0_deg", "model"})
			if (!in.has(key)) throw InputError("the inputs block has no " + std::string(key));
		if (f.config.alpha0_deg != alpha0_deg)
			throw InputError("inputs.alpha0_deg = " + formatNumber(f.config.alpha0_deg) + " is not the file name's " +
			                 formatNumber(alpha0_deg));
	} catch (const InputError& e) {
		throw InputError(sumPath + ": " + e.what());
	}
	f.rows = readTrajectoryCsv(trajPath);
	if (flightRows(f).size() < 2) throw InputError(trajPath + ": fewer than two rows from the release (t >= 0) to the impact");
	return f;
}

}  // namespace wb
