// wb_flight: one plate, one flight in a uniform wind, written as a trajectory CSV, a summary JSON
// and a plot PNG (see demos/common/flight.h for the scene, demos/common/flight_options.h for the
// options and docs/validation/sweep.md).
//
// Exit codes: 0 success (also --help, --version), 2 bad input or a simulation guard broken (one
// line on stderr naming the option, its value and the accepted range), 1 anything unexpected.
// Outputs are written to temporaries and renamed only when all three are complete: after a
// failure no output exists.
#include <atomic>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "atomic_file.h"
#include "canvas.h"
#include "cli.h"
#include "cli11_app.h"
#include "flight.h"
#include "flight_options.h"
#include "json.h"
#include "paraview_output.h"
#include "plot.h"
#include "provenance.h"
#include "trajectory_csv.h"
#include "windborne/errors.h"

namespace {

using namespace wb;

const Rgb kBlue{31, 90, 180}, kRed{200, 40, 40}, kGreen{20, 140, 60}, kGrey{110, 110, 110}, kOrange{230, 120, 0};

Canvas flightPlot(const FlightConfig& c, const FlightResult& r)
{
	const int W = 1200, H = 900;
	Canvas cv(W, H);
	// the flight up to the impact (the final row after the contact step is left out)
	const bool scaled = gravityScaled(c);
	std::vector<double> t, x, y, z, ws, u, v, w, kt, kx;
	bool crosswind = false;  // a 3D flight that leaves the plane z = 0
	for (const FlightRow& row : r.all) {
		if (r.landed && row.t > r.flight_time) break;
		t.push_back(row.t);
		x.push_back(row.x_WP.x());
		y.push_back(row.x_WP.y());
		z.push_back(row.x_WP.z());
		ws.push_back(omegaStar(row, c));
		u.push_back(row.v_WP.x() / c.wind);
		v.push_back(row.v_WP.y() / c.wind);
		w.push_back(row.v_WP.z() / c.wind);
		crosswind = crosswind || row.x_WP.z() != 0 || row.v_WP.z() != 0;
		if (scaled) {
			kt.push_back(ktStar(row.t, r, c));
			kx.push_back(kxStar(row.x_WP.x(), r, c));
		}
	}
	const int top = 50;
	char head[256];
	std::snprintf(head, sizeof head, "wb_flight: model %s, alpha0 = %g deg, yaw = %g deg, U = %g m/s, G = %g m/s^2, mode: %s",
	              c.model.c_str(), c.alpha0_deg, c.yaw_deg, c.wind, c.gravity, r.flight_mode.c_str());
	cv.text(12, 8, head, {0, 0, 0}, 2);
	char groups[96];
	if (scaled)
		std::snprintf(groups, sizeof groups, "K = %.3f, Fr_L = %.3f, D = %.3f", r.K, r.Fr_L, r.D);
	else
		std::snprintf(groups, sizeof groups, "G = 0: K, Fr_L undefined, D = %.3f", r.D);
	std::snprintf(head, sizeof head, "%s, flight time %.3f s (%s); coefficients: %s%s", groups, r.flight_time,
	              r.landed ? "landed" : "still flying", r.coefficients_source.c_str(),
	              r.coefficients_estimate && r.coefficients_source.find("ESTIMATE") == std::string::npos ? " (ESTIMATE)" : "");
	cv.text(12, 32, head, {60, 60, 60}, 1);
	const int pw = W / 2, ph = (H - top) / 2;

	Plot p1;
	p1.title = "trajectory";
	p1.xLabel = "x [m]";
	p1.yLabel = crosswind ? "y, z [m]" : "y [m]";
	if (!crosswind) p1.yMin = 0;
	p1.series.push_back({x, y, kBlue, 2, false, crosswind ? "height y" : "centroid", {}});
	if (crosswind) p1.series.push_back({x, z, kOrange, 2, true, "crosswind drift z", {}});
	p1.legend = LegendCorner::TopRight;
	drawPlot(cv, 0, top, pw, ph, p1);

	Plot p2;
	p2.title = "rotation rate";
	p2.xLabel = "t [s]";
	p2.yLabel = "|omega*| = |w| L / V";
	p2.yMin = 0;
	p2.series.push_back({t, ws, kRed, 1, false, "|omega*|", {}});
	std::vector<double> ax{0, t.empty() ? 1.0 : t.back()}, ay{0.75, 0.75};
	p2.series.push_back({ax, ay, kGrey, 1, true, "autorotation 0.75 (Iversen 1979)", {}});
	p2.legend = LegendCorner::TopRight;
	drawPlot(cv, pw, top, pw, ph, p2);

	Plot p3;
	p3.title = "velocity";
	p3.xLabel = "t [s]";
	p3.yLabel = "velocity / U";
	p3.series.push_back({t, u, kBlue, 2, false, "u/U", {}});
	p3.series.push_back({t, v, kGreen, 2, false, "v/U", {}});
	if (crosswind) p3.series.push_back({t, w, kOrange, 2, true, "w/U (crosswind)", {}});
	p3.legend = LegendCorner::BottomLeft;
	drawPlot(cv, 0, top + ph, pw, ph, p3);

	if (!scaled) {
		// Kt* and Kx* are undefined without gravity: the downwind distance against time instead
		Plot p4;
		p4.title = "downwind distance (G = 0: no Kx*, Kt*)";
		p4.xLabel = "t [s]";
		p4.yLabel = "x [m]";
		p4.xMin = 0;
		p4.series.push_back({t, x, kBlue, 2, false, "this flight", {}});
		p4.legend = LegendCorner::TopLeft;
		drawPlot(cv, pw, top + ph, pw, ph, p4);
		return cv;
	}
	Plot p4;
	p4.title = "dimensionless distance";
	p4.xLabel = "Kt* = K g t / U";
	p4.yLabel = "Kx* = K g x / U^2";
	p4.xMin = 0;
	const double ktEnd = kt.empty() ? 1.0 : std::max(kt.back(), 1e-3);
	p4.xMax = ktEnd;
	std::vector<double> ft, fl, fb, fe;
	for (int i = 0; i <= 200; ++i) {
		const double T = ktEnd * i / 200.0;
		fe.push_back(eq24KxStar(T));
		if (T <= 8.0) {
			ft.push_back(T);
			fl.push_back(linKxStar(T));
			fb.push_back(kLinSigmaKx);
		}
	}
	std::vector<double> te;
	for (int i = 0; i <= 200; ++i) te.push_back(ktEnd * i / 200.0);
	p4.series.push_back({ft, fl, kOrange, 2, false, "Lin et al. 2006 +- 0.134 (T <= 8)", fb});
	p4.series.push_back({te, fe, kGrey, 2, true, "seed Eq 24 (CFD fit)", {}});
	p4.series.push_back({kt, kx, kBlue, 2, false, "this flight", {}});
	p4.legend = LegendCorner::TopLeft;
	drawPlot(cv, pw, top + ph, pw, ph, p4);
	return cv;
}

std::atomic<bool> g_interrupt{false};
extern "C" void onInterrupt(int) { g_interrupt.store(true); }

// The progress line on stderr of a flight that lasts more than a few seconds: simulated time,
// steps, wall time and an estimate of the time left (to --duration, or sooner if the body keeps
// falling at its current rate), every 5 s of wall time.
struct ProgressLine {
	double nextPrint = 3.0;
	void operator()(const FlightProgress& p)
	{
		if (p.wall < nextPrint) return;
		nextPrint = p.wall + 5.0;
		double tLeft = p.t_end - p.t;
		if (p.vy < -1e-3 && p.t > 0) tLeft = std::min(tLeft, p.height / -p.vy);
		const double rate = p.t > 0 ? p.wall / p.t : 0.0;
		char line[200];
		if (p.t < 0)
			std::snprintf(line, sizeof line, "wb_flight: holding, %.3f s to the release, %ld steps, %.0f s wall", -p.t, p.steps, p.wall);
		else
			std::snprintf(line, sizeof line, "wb_flight: t = %.3f s (at most %.3g s), %ld steps, %.0f s wall, about %.0f s left", p.t,
			              p.t_end, p.steps, p.wall, rate * std::max(0.0, tLeft));
		std::cerr << line << std::endl;
	}
};

int run(int argc, char** argv)
{
	CLI::App app("Flies one plate released in a uniform wind along +X until it first touches the ground y = 0\n"
	             "(or --duration); writes the trajectory CSV, a summary JSON and a plot PNG. SI units, world axes\n"
	             "X along-wind, Y up, Z crosswind. Bad input exits with status 2 and one line on stderr.",
	             "wb_flight");
	setupToolApp(app, std::string("wb_flight ") + windborneVersion());
	FlightConfig c;
	Cli11Options options(app);
	visitFlightOptions(options, c);
	std::string outPath = "traj.csv", sumPath = "summary.json", plotPath = "plot.png";
	options.group("Output", "");
	options.text({"out", "", "FILE", "", "trajectory CSV", "header t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,Fx,Fy,Fz,Mx,My,Mz"},
	             outPath);
	options.text({"summary", "", "FILE", "", "summary JSON", "groups, impact, flight mode, inputs, version, command line"},
	             sumPath);
	options.text({"plot", "", "FILE", "", "plot PNG"}, plotPath);
	std::string pvdDir;
	double pvdEvery = 0.05;
	options.text({"pvd", "", "DIR", "", "ParaView folder (created; its parent must exist)",
	              "bodies.pvd + bodies_NNNNNN.vtp (the plate's box with velocity, spin, load) and trajectories.vtp; "
	              "\"\": none"},
	             pvdDir);
	options.number({"pvd-every", "", "S", "s", "simulated time between the --pvd body files", "0: every trajectory row"},
	               pvdEvery, Range::nonNegative());
	app.footer(stepBoundHelp());
	if (!parseToolCommandLine(app, argc, argv, std::cout)) return 0;
	validateFlightConfig(c);
	validateFlightModel(c);
	const std::string commandLine = commandLineText(argc, argv);

	for (const auto& p : {std::make_pair("out", &outPath), std::make_pair("summary", &sumPath), std::make_pair("plot", &plotPath)})
		if (p.second->empty()) throw InputError(std::string("--") + p.first + " = '' is out of range: must be a file path");
	if (sumPath == outPath) throw InputError("--summary = '" + sumPath + "' is out of range: must differ from --out");
	if (plotPath == outPath || plotPath == sumPath)
		throw InputError("--plot = '" + plotPath + "' is out of range: must differ from --out and --summary");

	if (!pvdDir.empty()) checkParaViewFolder(pvdDir);
	// open the three temporaries first: an unwritable path fails before the flight
	auto open = [](const char* option, const std::string& path) {
		try {
			return std::make_unique<AtomicFile>(path);
		} catch (const InputError& e) {
			throw InputError(std::string("--") + option + " = '" + path + "': " + e.what());
		}
	};
	const std::unique_ptr<AtomicFile> csvFile = open("out", outPath), sumFile = open("summary", sumPath),
	                                  pngFile = open("plot", plotPath);
	// a coupled flight: SIGINT writes a checkpoint after the step in progress and stops
	FlightRunControl control;
	if (c.model == "cfd") {
		std::signal(SIGINT, onInterrupt);
		control.stop = &g_interrupt;
	}
	control.progress = ProgressLine();
	FlightResult r;
	try {
		r = runFlight(c, control);
	} catch (const FlightInterrupted& e) {
		std::cerr << "wb_flight: " << e.what() << "\n";
		return 130;
	} catch (const SimulationError& e) {
		if (c.model == "cfd") throw;
		throw InputError("--dt = " + formatNumber(c.dt) + " s: the simulation stopped: " + e.what() +
		                 " (use a smaller --dt)");
	}
	const std::string csv = trajectoryCsv(r);
	Json summary = flightSummary(c, r);
	recordProvenance(summary, commandLine);
	const std::string json = summary.dump(2);
	const std::string png = flightPlot(c, r).encodePng();
	csvFile->stream() << csv;
	sumFile->stream() << json;
	pngFile->stream().write(png.data(), static_cast<std::streamsize>(png.size()));
	// commit all three; if a later one fails, remove the earlier ones (never a partial set)
	csvFile->commit();
	try {
		sumFile->commit();
	} catch (...) {
		std::remove(outPath.c_str());
		throw;
	}
	try {
		pngFile->commit();
	} catch (...) {
		std::remove(outPath.c_str());
		std::remove(sumPath.c_str());
		throw;
	}
	long pvdFiles = 0;
	if (!pvdDir.empty())
	{
		std::vector<FlightRow> rows = r.hold_rows;
		rows.insert(rows.end(), r.rows.begin(), r.rows.end());
		try {
			pvdFiles = writeParaViewFlights(pvdDir, {RecordedBody{c.geometry, &rows, c.shape == "sphere"}}, pvdEvery);
		} catch (...) {
			for (const std::string* p : {&outPath, &sumPath, &plotPath}) std::remove(p->c_str());
			throw;
		}
	}
	if (pvdFiles > 0) std::cout << "wb_flight: " << pvdFiles << " body files and trajectories.vtp in " << pvdDir << "\n";
	std::cout << "wb_flight: " << (r.landed ? "landed" : "still flying") << " at t = " << r.flight_time << " s, x = "
	          << (r.landed ? r.impact.x_WP.x() : r.all.back().x_WP.x()) << " m, mode " << r.flight_mode << "; wrote "
	          << outPath << ", " << sumPath << ", " << plotPath << "\n";
	return 0;
}

}  // namespace

int main(int argc, char** argv)
{
	return wb::runToolMain("wb_flight", run, argc, argv);
}
