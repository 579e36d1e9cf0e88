// wb_fluid: validation and benchmark cases of the wind solver.
//
//   wb_fluid CASE [--n N] [--re RE] [--dt DT] [--steps K] [--threads T] --out DIR [case options]
//   wb_fluid CASE --help     the case's options
//   wb_fluid --list          the cases, one a line
//
// Cases live in demos/fluid_cases/*.cpp and register themselves with their options (fluid_case.h);
// each is a CLI11 subcommand (cli11_app.h), so an option the case does not take is refused before
// anything runs. Every case writes DIR/summary.json with cells, steps, wall_seconds,
// ns_per_cell_step, threads, the version and the command line, and its own figures.
#include "atomic_file.h"
#include "cli.h"
#include "cli11_app.h"
#include "fluid_case.h"
#include "process_clock.h"
#include "provenance.h"

#include "windborne/errors.h"
#include "windborne/fluid/errors.h"

#include <omp.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

namespace wb::fluid_cases {

std::map<std::string, FluidCase>& fluidCaseRegistry()
{
	static std::map<std::string, FluidCase> registry;
	return registry;
}

}  // namespace wb::fluid_cases

namespace {

using wb::fluid_cases::FluidCase;
using wb::fluid_cases::FluidCaseOptions;
using wb::fluid_cases::FluidCaseResult;

// the options every case takes, checked as they are read
void addCommonOptions(wb::Cli11Options& o, FluidCaseOptions& opts)
{
	o.group("Run", "Options of every case; 0 or absent: the case's own default.");
	o.custom({"n", "", "N", "", "cells along the reference length, in [2, 100000] (default: the case's)"},
	         [](const std::string& s) { wb::checkInteger({"n", "", "", "", ""}, wb::parseInteger("n", s), 2, 100000); },
	         [&opts](const std::string& s) { opts.n = int(wb::parseInteger("n", s)); });
	o.custom({"re", "", "RE", "", "Reynolds number, > 0 (default: the case's)"},
	         [](const std::string& s) { wb::requireInRange("re", wb::parseNumber("re", s), wb::Range::positive()); },
	         [&opts](const std::string& s) { opts.re = wb::parseNumber("re", s); });
	o.custom({"dt", "", "DT", "s", "time step [s], > 0 (default: adaptive, from the CFL number)"},
	         [](const std::string& s) { wb::requireInRange("dt", wb::parseNumber("dt", s), wb::Range::positive(), "s"); },
	         [&opts](const std::string& s) { opts.dt = wb::parseNumber("dt", s); });
	o.custom({"steps", "", "K", "", "time steps, in [0, 1000000000] (default: the case's end condition)"},
	         [](const std::string& s) { wb::checkInteger({"steps", "", "", "", ""}, wb::parseInteger("steps", s), 0, 1000000000L); },
	         [&opts](const std::string& s) { opts.steps = wb::parseInteger("steps", s); });
	o.custom({"threads", "", "T", "", "OpenMP threads, in [0, 1024] (default 1; 0: all)"},
	         [](const std::string& s) { wb::checkInteger({"threads", "", "", "", ""}, wb::parseInteger("threads", s), 0, 1024); },
	         [&opts](const std::string& s) { opts.threads = int(wb::parseInteger("threads", s)); });
	o.custom({"out", "", "DIR", "", "output folder for summary.json and the case's files, created if missing (required)"},
	         [](const std::string& s) {
		         if (s.empty()) throw wb::InputError("--out = '' is not accepted: must name a folder");
	         },
	         [&opts](const std::string& s) { opts.out = s; });
}

// the case's own options, kept as text for the case to read
void addCaseOptions(wb::Cli11Options& o, const FluidCase& c, FluidCaseOptions& opts)
{
	o.group("Case", "Options of this case.");
	for (const wb::fluid_cases::CaseOption& co : c.options)
		o.custom({co.name, "", co.metavar, "", co.help}, [](const std::string&) {},
		         [&opts, name = co.name](const std::string& s) { opts.extra[name] = s; });
}

// Creates `dir` and the missing folders above it; returns the ones it created, deepest first.
std::vector<std::filesystem::path> createFolder(const std::string& dir)
{
	std::vector<std::filesystem::path> created;
	std::error_code ec;
	for (std::filesystem::path p = std::filesystem::absolute(dir, ec); !p.empty() && !std::filesystem::exists(p, ec);
	     p = p.parent_path())
		created.push_back(p);
	if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
		throw wb::InputError("--out = '" + dir + "' is a file, not a folder");
	std::filesystem::create_directories(dir, ec);
	if (ec || !std::filesystem::is_directory(dir, ec))
		throw wb::InputError("--out = '" + dir + "' cannot be created as a folder: " + ec.message());
	return created;
}

// removes the folders a refused run created, if nothing was written into them
void removeCreated(const std::vector<std::filesystem::path>& created)
{
	std::error_code ec;
	for (const std::filesystem::path& p : created)
		if (std::filesystem::is_empty(p, ec)) std::filesystem::remove(p, ec);
}

int run(int argc, char** argv)
{
	CLI::App app("wb_fluid: validation and benchmark cases of the wind solver.", "wb_fluid");
	wb::setupToolApp(app, std::string("wb_fluid ") + wb::windborneVersion());
	bool list = false;
	app.add_flag("--list", list, "print the cases, one a line, and exit");
	app.require_subcommand(0, 1);
	app.footer("Run `wb_fluid CASE --help` for the options of a case.");

	auto& registry = wb::fluid_cases::fluidCaseRegistry();
	FluidCaseOptions opts;
	std::vector<CLI::App*> subs;
	for (auto& kv : registry)
	{
		CLI::App* sub = app.add_subcommand(kv.first, kv.second.help);
		sub->add_flag_callback("-h,--help", [] { throw CLI::CallForHelp(); }, "print this help and exit")->trigger_on_parse();
		sub->get_formatter()->column_width(30);
		sub->footer("");
		wb::Cli11Options o(*sub);
		addCommonOptions(o, opts);
		addCaseOptions(o, kv.second, opts);
		subs.push_back(sub);
	}
	std::string names;
	for (const auto& kv : registry)
		names += (names.empty() ? "" : ", ") + kv.first;
	if (argc > 1 && argv[1][0] != '-' && !registry.count(argv[1]))
		throw wb::InputError("unknown case '" + std::string(argv[1]) + "': must be one of " + names);
	if (!wb::parseToolCommandLine(app, argc, argv, std::cout))
		return 0;
	if (list)
	{
		for (const auto& kv : registry)
			std::cout << kv.first << "\n";
		return 0;
	}
	const CLI::App* chosen = nullptr;
	for (const CLI::App* sub : subs)
		if (sub->parsed())
			chosen = sub;
	if (!chosen)
		throw wb::InputError("no case given: the first argument must be one of " + names);
	const std::string name = chosen->get_name();
	const FluidCase& fluidCase = registry.at(name);
	if (opts.out.empty())
		throw wb::InputError("--out DIR is required: the folder for summary.json and the case's files");
	opts.declared = &fluidCase.options;
	if (opts.threads == 0)
		opts.threads = omp_get_num_procs();
	const std::vector<std::filesystem::path> created = createFolder(opts.out);
	omp_set_num_threads(opts.threads);

	FluidCaseResult result;
	const auto t0 = std::chrono::steady_clock::now();
	try
	{
		fluidCase.run(opts, result);
	}
	catch (const wb::InputError&)
	{
		// a refused value: no folder left behind
		removeCreated(created);
		throw;
	}
	catch (const std::invalid_argument& e)
	{
		// the solver's refusal of a value (wb::fluid::InputError) is bad input too: exit status 2
		removeCreated(created);
		throw wb::InputError(e.what());
	}
	catch (const wb::fluid::SolverError& e)
	{
		// the run itself failed (a divergence or NaN guard): exit status 1, the files so far kept
		std::cerr << "wb_fluid: the run failed: " << e.what() << "\n";
		return 1;
	}
	const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

	// the case's own figures, then the common ones the case may have left out
	FluidCaseResult out = result;
	out.set("case", name);
	out.set("threads", double(opts.threads));
	if (!out.has("wall_seconds"))
		out.set("wall_seconds", total);
	if (!out.has("ns_per_cell_step"))
	{
		const double cells = out.number("cells"), steps = out.number("steps"), wall = out.number("wall_seconds");
		if (cells > 0 && steps > 0)
			out.set("ns_per_cell_step", 1e9 * wall / (cells * steps));
	}
	out.set("total_seconds", total);
	const char* policy = std::getenv("OMP_WAIT_POLICY");
	out.set("omp_wait_policy", policy ? policy : "default");
	out.set("version", wb::windborneVersion());
	out.set("command_line", wb::commandLineText(argc, argv));
	wb::writeFileAtomically(opts.out + "/summary.json", out.json());
	std::cout << out.json();
	return 0;
}

}  // namespace

int main(int argc, char** argv)
{
	wb::reexecWithPassiveOpenMpWait(argv);
	return wb::runToolMain("wb_fluid", run, argc, argv);
}
