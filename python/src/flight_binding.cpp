// windborne Python module: fly() and sweep(), wb_flight and wb_sweep as functions.
#include <atomic>
#include <string>
#include <vector>

#include <omp.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "cli.h"
#include "cli11_app.h"
#include "csv_columns.h"
#include "flight.h"
#include "flight_options.h"
#include "json_to_python.h"
#include "keyword_options.h"
#include "provenance.h"
#include "python_signals.h"
#include "sweep_flights.h"
#include "trajectory_csv.h"
#include "windborne/errors.h"

namespace py = pybind11;

namespace wb::python {

namespace {

// What wb_flight writes, as Python values.
struct Flight {
	py::dict trajectory;  // the trajectory CSV's columns
	py::dict summary;     // the summary JSON
};

// the summary records the tool's command line that flies the same flight
Flight flightOutput(const FlightConfig& c, const FlightResult& r, const std::string& tool, const std::vector<std::string>& args)
{
	std::vector<const char*> argv{tool.c_str()};
	for (const std::string& a : args) argv.push_back(a.c_str());
	Json summary = flightSummary(c, r);
	recordProvenance(summary, commandLineText(static_cast<int>(argv.size()), argv.data()));
	return {csvColumns(trajectoryCsv(r), "trajectory"), toPython(summary).cast<py::dict>()};
}

std::set<std::string> flightFlags()
{
	FlightConfig scratch;
	FlagNames flags;
	visitFlightOptions(flags, scratch);
	return flags.names();
}

// a broken guard of a quasi-steady flight is a step too large for it (wb_flight's message)
InputError dtError(const FlightConfig& c, const SimulationError& e)
{
	return InputError("--dt = " + formatNumber(c.dt) + " s: the simulation stopped: " + e.what() +
	                  " (use a smaller --dt)");
}

Flight fly(const py::kwargs& options)
{
	CLI::App app("", "wb_flight");
	app.set_help_flag();
	FlightConfig c;
	Cli11Options table(app);
	visitFlightOptions(table, c);
	const std::vector<std::string> args = keywordArguments(options, flightFlags());
	parseKeywordArguments(app, args);
	validateFlightConfig(c);
	validateFlightModel(c);
	// Ctrl-C, looked for every 0.2 s of wall time: a coupled flight stops as wb_flight does on
	// SIGINT (a checkpoint after the step in progress), any other at once
	std::atomic<bool> stop{false};
	FlightRunControl control;
	const bool coupled = c.model == "cfd";
	if (coupled) control.stop = &stop;
	double nextCheck = 0.2;
	control.progress = [&](const FlightProgress& p) {
		if (p.wall < nextCheck || stop.load()) return;
		nextCheck = p.wall + 0.2;
		if (!pythonSignalPending()) return;
		if (!coupled) throw PythonSignal();
		stop.store(true);
	};
	FlightResult r;
	std::string interrupted;
	{
		py::gil_scoped_release release;
		try {
			r = runFlight(c, control);
		} catch (const PythonSignal&) {
			interrupted = "the flight was interrupted";
		} catch (const FlightInterrupted& e) {
			interrupted = e.what();
		} catch (const SimulationError& e) {
			if (coupled) throw;
			throw dtError(c, e);
		}
	}
	if (!interrupted.empty()) {
		PyErr_Clear();
		PyErr_SetString(PyExc_KeyboardInterrupt, interrupted.c_str());
		throw py::error_already_set();
	}
	return flightOutput(c, r, "wb_flight", args);
}

std::vector<Flight> sweep(const py::kwargs& options)
{
	CLI::App app("", "wb_sweep");
	app.set_help_flag();
	FlightConfig base;
	Cli11Options table(app);
	table.omit({"alpha0", "yaw", "every"});  // alpha0 is swept, yaw 0; every flight keeps every step
	visitFlightOptions(table, base);
	SweepRunOptions run;
	run.jobs = omp_get_max_threads();
	table.group("Sweep", "");
	visitSweepRunOptions(table, run);
	const std::vector<std::string> args = keywordArguments(options, flightFlags());
	parseKeywordArguments(app, args);

	// the configurations, every one validated before any flight starts; a coupled flight's outputs
	// go to a folder of its own
	std::vector<FlightConfig> cs;
	for (double a : sweepAlphas(run.alpha0_list)) {
		FlightConfig c = base;
		c.alpha0_deg = a;
		if (c.model == "cfd") c.cfd.out_dir = base.cfd.out_dir + "/" + sweepFlightStem(a) + "_cfd";
		validateFlightConfig(c);
		cs.push_back(c);
	}
	validateFlightModel(cs.front());

	const int n = static_cast<int>(cs.size());
	std::vector<FlightResult> results(cs.size());
	SweepFailures failures(cs.size());
	{
		py::gil_scoped_release release;
#pragma omp parallel for schedule(dynamic, 1) num_threads(static_cast<int>(run.jobs))
		for (int i = 0; i < n; ++i) {
			const std::size_t f = std::size_t(i);
			failures.guard(f, [&] { results[f] = runFlight(cs[f]); });
		}
	}
	// the first failed flight in alpha0 order, with wb_sweep's message
	failures.throwFirst(cs);
	std::vector<Flight> out;
	for (std::size_t i = 0; i < cs.size(); ++i) out.push_back(flightOutput(cs[i], results[i], "wb_sweep", args));
	return out;
}

// the docstrings end with the keywords and their help lines, from the same tables
const char* flyDoc()
{
	static const std::string doc = [] {
		FlightConfig c;
		KeywordHelp help;
		visitFlightOptions(help, c);
		return "Flies one plate as wb_flight does. The keywords are wb_flight's options, dashes as underscores, with "
		       "the same defaults: numbers, sequences for vectors (v0=(1, 0, 0)), str, None for no coefficient file, "
		       "True for a flag (hinge=True). An unknown keyword or a bad value raises ValueError with wb_flight's "
		       "one-line message.\n" +
		       help.text() + "\n" + stepBoundHelp() + "\n";
	}();
	return doc.c_str();
}

const char* sweepDoc()
{
	static const std::string doc = [] {
		FlightConfig c;
		KeywordHelp help({"alpha0", "yaw", "every"});
		visitFlightOptions(help, c);
		SweepRunOptions run;
		run.jobs = omp_get_max_threads();
		help.group("Sweep", "");
		visitSweepRunOptions(help, run);
		return "Flies the flights of wb_sweep (alpha0 = -85, -80, ..., 90 deg, or alpha0_list=[...], a subset), jobs "
		       "at a time (OpenMP), with wb_sweep's flight options as keywords (not alpha0, yaw, every). Returns one "
		       "Flight per alpha0, ascending; each summary is wb_sweep's flight_a<alpha0>_summary.json.\n" +
		       help.text() + "\n" + stepBoundHelp() + "\n";
	}();
	return doc.c_str();
}

}  // namespace

void bindFlight(py::module_& m)
{
	py::class_<Flight>(m, "Flight", "One flight as wb_flight writes it: its trajectory and its summary.")
	    .def_readonly("trajectory", &Flight::trajectory,
	                  "dict of float64 arrays keyed by the trajectory CSV's header t, x, y, z, qw, qx, qy, qz, vx, vy, "
	                  "vz, wx, wy, wz, Fx, Fy, Fz, Mx, My, Mz: time [s], centroid [m], orientation quaternion, velocity "
	                  "[m/s], angular velocity [rad/s], aerodynamic force [N] and moment about the centroid [N m], world "
	                  "frame; one element per kept row")
	    .def_readonly("summary", &Flight::summary,
	                  "dict of the summary JSON (dimensionless groups, impact, flight mode, inputs, version); "
	                  "command_line is the wb_flight (or wb_sweep) command line of the same flight")
	    .def("__repr__", [](const Flight& f) {
		    const py::dict& s = f.summary;
		    return "Flight(model=" + std::string(py::repr(s["model"])) + ", landed=" + std::string(py::repr(s["landed"])) +
		           ", flight_time=" + std::string(py::repr(s["flight_time"])) +
		           " s, rows=" + std::to_string(py::len(f.trajectory["t"])) + ")";
	    });
	m.def("fly", &fly, flyDoc());
	m.def("sweep", &sweep, sweepDoc());
}

}  // namespace wb::python
