// wb_sweep: the seed's parametric study (Kakimpa et al. 2012, section 5 and Fig 5): 36 flights of
// one plate with alpha0 = -85, -80, ..., 90 deg, flown in parallel (OpenMP, one world per
// flight), summarised against the Lin et al. (2006) fit and the seed's Eq 24.
//
// Outputs in --out DIR (created if missing): flight_a<alpha0>.csv per flight (columns
// Kt_star,Kx_star,Ky_star,u_over_U,omega_star), sweep_summary.json and fig5.png. Every file is
// written through a temporary and renamed; nothing is written unless all 36 flights succeeded.
// Exit codes as wb_flight: 0 success, 2 bad input or a broken simulation guard, 1 unexpected.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <omp.h>

#include "atomic_file.h"
#include "canvas.h"
#include "cli.h"
#include "flight.h"
#include "json.h"
#include "plot.h"
#include "windborne/dimensionless.h"
#include "windborne/errors.h"

namespace {

using namespace wb;

const double kKtTargets[4] = {2.0, 4.0, 6.0, 8.0};

// rows of a flight up to and including the impact state (the post-contact row is dropped)
std::vector<const FlightRow*> flightRows(const FlightResult& r)
{
	std::vector<const FlightRow*> out;
	for (const FlightRow& row : r.all) {
		if (r.landed && row.t > r.flight_time) break;
		out.push_back(&row);
	}
	return out;
}

// Kx* at Kt* = T by linear interpolation along the flight; false if the flight ended before T
bool kxAt(const FlightResult& r, const FlightConfig& c, double T, double& kx)
{
	const std::vector<const FlightRow*> rows = flightRows(r);
	for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
		const double a = ktStar(rows[i]->t, r, c), b = ktStar(rows[i + 1]->t, r, c);
		if (a <= T && T <= b) {
			const double u = b > a ? (T - a) / (b - a) : 0.0;
			kx = kxStar(rows[i]->x_WP.x() + u * (rows[i + 1]->x_WP.x() - rows[i]->x_WP.x()), r, c);
			return true;
		}
	}
	return false;
}

double finalUOverU(const FlightResult& r, const FlightConfig& c)
{
	return (r.landed ? r.impact.v_WP.x() : r.all.back().v_WP.x()) / c.wind;
}

double finalKx(const FlightResult& r, const FlightConfig& c)
{
	return kxStar(r.landed ? r.impact.x_WP.x() : r.all.back().x_WP.x(), r, c);
}

// mean and sample standard deviation (n - 1); std 0 for one value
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

std::string sweepCsv(const FlightResult& r, const FlightConfig& c, long every)
{
	std::string out = "Kt_star,Kx_star,Ky_star,u_over_U,omega_star\n";
	const std::vector<const FlightRow*> rows = flightRows(r);
	for (std::size_t i = 0; i < rows.size(); ++i) {
		if (static_cast<long>(i) % every != 0 && i + 1 != rows.size()) continue;
		const FlightRow& row = *rows[i];
		const btVector3 Wv = btVector3(c.wind, 0, 0) - row.v_WP;
		const double V = std::max(Wv.length(), 1e-6);
		const double v[5] = {ktStar(row.t, r, c), kxStar(row.x_WP.x(), r, c), kxStar(row.x_WP.y() - c.height, r, c),
		                     row.v_WP.x() / c.wind, row.w_WP.z() * c.geometry.length / V};
		for (int k = 0; k < 5; ++k) {
			if (k) out += ',';
			out += jsonNumber(v[k]);
		}
		out += '\n';
	}
	return out;
}

Canvas fig5(const std::vector<FlightConfig>& cs, const std::vector<FlightResult>& rs)
{
	const int W = 1500, H = 640, top = 36;
	Canvas cv(W, H);
	const std::vector<Rgb> pal = palette(static_cast<int>(rs.size()));
	const Rgb kOrange{230, 120, 0}, kBlack{0, 0, 0}, kGreen{0, 130, 60};
	char head[200];
	std::snprintf(head, sizeof head, "wb_sweep: %zu flights, model %s, K = %.2f, alpha0 = -85..90 deg; line colour: alpha0 from -85 (blue) to 90 (red)",
	              rs.size(), cs[0].model.c_str(), rs[0].K);
	cv.text(12, 10, head, kBlack, 2);

	Plot a, b;
	a.title = "(a) Kx* against Kt*";
	a.xLabel = "Kt* = K g t / U";
	a.yLabel = "Kx* = K g x / U^2";
	b.title = "(b) u/U against Kx*";
	b.xLabel = "Kx* = K g x / U^2";
	b.yLabel = "u / U";
	double ktMax = 0, kxMax = 0, uMax = 1.1;
	for (std::size_t i = 0; i < rs.size(); ++i) {
		PlotSeries sa, sb;
		for (const FlightRow* row : flightRows(rs[i])) {
			sa.x.push_back(ktStar(row->t, rs[i], cs[i]));
			sa.y.push_back(kxStar(row->x_WP.x(), rs[i], cs[i]));
			sb.x.push_back(sa.y.back());
			sb.y.push_back(row->v_WP.x() / cs[i].wind);
		}
		if (!sa.x.empty()) ktMax = std::max(ktMax, sa.x.back());
		for (double v : sa.y) kxMax = std::max(kxMax, v);
		for (double v : sb.y) uMax = std::max(uMax, v + 0.05);
		sa.color = sb.color = pal[i];
		if (i == 0 || i + 1 == rs.size())
			sa.label = sb.label = "flight, alpha0 = " + formatNumber(cs[i].alpha0_deg) + " deg";
		a.series.push_back(sa);
		b.series.push_back(sb);
	}
	ktMax = std::max(ktMax, 1.0);
	kxMax = std::max(kxMax, 1.0);
	PlotSeries lin, eq24, uf;
	for (int i = 0; i <= 300; ++i) {
		const double T = ktMax * i / 300.0;
		eq24.x.push_back(T);
		eq24.y.push_back(eq24KxStar(T));
		if (T <= 8.0) {
			lin.x.push_back(T);
			lin.y.push_back(linKxStar(T));
			lin.band.push_back(kLinSigmaKx);
		}
		const double X = kxMax * i / 300.0;
		uf.x.push_back(X);
		uf.y.push_back(linUOverU(X));
		uf.band.push_back(kLinSigmaU);
	}
	lin.color = kOrange;
	lin.thickness = 3;
	lin.label = "Lin et al. (2006) +- 0.134, Kt* <= 8";
	eq24.color = kBlack;
	eq24.thickness = 2;
	eq24.dashed = true;
	eq24.label = "seed Eq 24 (CFD fit)";
	uf.color = kGreen;
	uf.thickness = 3;
	uf.dashed = true;
	uf.label = "1 - exp(-sqrt(1.8 Kx*)) +- 0.0814";
	// fits under the flights for the band, fit lines drawn again on top
	a.series.insert(a.series.begin(), lin);
	PlotSeries linTop = lin;
	linTop.band.clear();
	linTop.label.clear();
	a.series.push_back(linTop);
	a.series.push_back(eq24);
	b.series.insert(b.series.begin(), uf);
	PlotSeries ufTop = uf;
	ufTop.band.clear();
	ufTop.label.clear();
	b.series.push_back(ufTop);
	a.xMin = 0;
	a.xMax = ktMax;
	a.yMin = 0;
	b.xMin = 0;
	b.xMax = kxMax;
	b.yMin = 0;
	b.yMax = uMax;
	a.legend = LegendCorner::TopLeft;
	b.legend = LegendCorner::BottomRight;
	drawPlot(cv, 0, top, W / 2, H - top, a);
	drawPlot(cv, W / 2, top, W / 2, H - top, b);
	return cv;
}

int run(int argc, char** argv)
{
	CommandLine cl("wb_sweep", "Flies alpha0 = -85, -80, ..., 90 deg (36 flights, OpenMP) and compares Kx*(Kt*) and u/U(Kx*)\n"
	                           "with Lin et al. (2006) and the seed's Eq 24 (its Fig 5).");
	declareSharedFlightOptions(cl);
	cl.option("out", "DIR", "output directory, created if missing (default sweep)");
	cl.option("every", "N", "write every N-th step to the per-flight CSVs (default 1)");
	if (!cl.parse(argc, argv)) {
		std::cout << cl.usage();
		return 0;
	}
	FlightConfig base;
	readSharedFlightOptions(cl, base);
	const long every = cl.integer("every", 1, 1, 1000000000L);
	const std::string dir = cl.text("out", "sweep");
	if (dir.empty()) throw InputError("--out = '' is out of range: must be a directory path");

	// the 36 configurations; every one validated before any flight starts
	std::vector<FlightConfig> cs;
	for (int a = -85; a <= 90; a += 5) {
		FlightConfig c = base;
		c.alpha0_deg = a;
		validateFlightConfig(c);
		cs.push_back(c);
	}
	const auto t0 = std::chrono::steady_clock::now();
	std::vector<FlightResult> rs(cs.size());
	std::vector<std::string> errors(cs.size());
	std::vector<char> simErr(cs.size(), 0), inputErr(cs.size(), 0);
#pragma omp parallel for schedule(dynamic, 1)
	for (int i = 0; i < static_cast<int>(cs.size()); ++i) {
		try {
			rs[std::size_t(i)] = runFlight(cs[std::size_t(i)]);
		} catch (const SimulationError& e) {
			errors[std::size_t(i)] = e.what();
			simErr[std::size_t(i)] = 1;
		} catch (const InputError& e) {
			errors[std::size_t(i)] = e.what();
			inputErr[std::size_t(i)] = 1;
		} catch (const std::exception& e) {
			errors[std::size_t(i)] = e.what();
		}
	}
	const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
	for (std::size_t i = 0; i < cs.size(); ++i) {
		if (errors[i].empty()) continue;
		const std::string where = "flight alpha0 = " + formatNumber(cs[i].alpha0_deg) + " deg: ";
		if (simErr[i])
			throw InputError("--dt = " + formatNumber(base.dt) + " s: the simulation stopped in " + where + errors[i] +
			                 " (use a smaller --dt)");
		if (inputErr[i]) throw InputError(where + errors[i]);
		throw std::runtime_error(where + errors[i]);
	}

	// summary
	const FlightResult& r0 = rs[0];
	Json s = Json::object();
	s.set("model", Json(base.model));
	s.set("K", r0.K);
	s.set("Fr_L", r0.Fr_L);
	s.set("D", r0.D);
	s.set("n_flights", Json(static_cast<long>(cs.size())));
	Json at = Json::array();
	for (double T : kKtTargets) {
		std::vector<double> v;
		long landedBefore = 0, endedBefore = 0;
		for (std::size_t i = 0; i < rs.size(); ++i) {
			double kx = 0;
			if (kxAt(rs[i], cs[i], T, kx)) v.push_back(kx);
			else if (rs[i].landed) ++landedBefore;
			else ++endedBefore;
		}
		double mean, sd;
		meanStd(v, mean, sd);
		Json e = Json::object();
		e.set("Kt_star", T);
		e.set("n", Json(static_cast<long>(v.size())));
		e.set("landed_before", Json(landedBefore));
		e.set("ended_before", Json(endedBefore));
		e.set("Kx_star_mean", v.empty() ? Json() : Json(mean));
		e.set("Kx_star_std", v.empty() ? Json() : Json(sd));
		e.set("lin2006", linKxStar(T));
		e.set("lin2006_sigma", kLinSigmaKx);
		e.set("eq24", eq24KxStar(T));
		at.push(e);
	}
	s.set("Kx_star_at_Kt_star", at);
	std::vector<double> uf;
	double rmsFit = 0;
	for (std::size_t i = 0; i < rs.size(); ++i) {
		uf.push_back(finalUOverU(rs[i], cs[i]));
		const double d = uf.back() - linUOverU(finalKx(rs[i], cs[i]));
		rmsFit += d * d;
	}
	double umean, usd;
	meanStd(uf, umean, usd);
	s.set("sigma_u", usd);
	s.set("u_over_U_final_mean", umean);
	s.set("u_over_U_rms_vs_fit", std::sqrt(rmsFit / static_cast<double>(uf.size())));
	s.set("sigma_u_experiment_lin2006", kLinSigmaU);
	std::map<std::string, long> modes;
	for (const FlightResult& r : rs) ++modes[r.flight_mode];
	Json mj = Json::object();
	for (const auto& m : modes) mj.set(m.first, Json(m.second));
	s.set("modes", mj);
	Json fl = Json::array();
	for (std::size_t i = 0; i < rs.size(); ++i) {
		Json f = Json::object();
		f.set("alpha0", cs[i].alpha0_deg);
		f.set("flight_time", rs[i].flight_time);
		f.set("t_star", kGravity * rs[i].flight_time / cs[i].wind);
		f.set("Kt_star_end", ktStar(rs[i].flight_time, rs[i], cs[i]));
		f.set("Kx_star_end", finalKx(rs[i], cs[i]));
		f.set("mode", Json(rs[i].flight_mode));
		f.set("u_over_U_final", finalUOverU(rs[i], cs[i]));
		f.set("omega_star_mean", rs[i].omega_star_mean);
		f.set("landed", Json(rs[i].landed));
		f.set("csv", Json("flight_a" + formatNumber(cs[i].alpha0_deg) + ".csv"));
		fl.push(f);
	}
	s.set("flights", fl);
	Json co = Json::object();
	co.set("source", Json(r0.coefficients_source));
	co.set("estimate", Json(r0.coefficients_estimate));
	s.set("coefficients", co);
	Json in = flightSummary(cs[0], r0)["inputs"];
	in.set("alpha0_deg", Json("-85:5:90"));
	in.set("every", Json(every));
	s.set("inputs", in);
	s.set("wall_time_s", wall);
	s.set("threads", Json(omp_get_max_threads()));

	std::error_code ec;
	std::filesystem::create_directories(dir, ec);
	if (ec || !std::filesystem::is_directory(dir))
		throw InputError("--out = '" + dir + "' cannot be created as a directory: " + ec.message());
	// all contents first, then the files (removed again if a later write fails)
	std::vector<std::pair<std::string, std::string>> files;
	for (std::size_t i = 0; i < rs.size(); ++i)
		files.emplace_back(dir + "/flight_a" + formatNumber(cs[i].alpha0_deg) + ".csv", sweepCsv(rs[i], cs[i], every));
	files.emplace_back(dir + "/sweep_summary.json", s.dump(2));
	files.emplace_back(dir + "/fig5.png", fig5(cs, rs).encodePng());
	std::size_t written = 0;
	try {
		for (; written < files.size(); ++written) writeFileAtomically(files[written].first, files[written].second);
	} catch (...) {
		for (std::size_t k = 0; k < written; ++k) std::remove(files[k].first.c_str());
		throw;
	}
	std::cout << "wb_sweep: " << rs.size() << " flights in " << wall << " s wall; wrote " << dir << "/sweep_summary.json, "
	          << dir << "/fig5.png and " << rs.size() << " flight CSVs\n";
	return 0;
}

}  // namespace

int main(int argc, char** argv)
{
	return wb::runToolMain("wb_sweep", run, argc, argv);
}
