// wb_fluid: validation and benchmark cases of the wind solver.
//
//   wb_fluid CASE [--n N] [--re RE] [--dt DT] [--steps K] [--threads T] --out DIR [--key value ...]
//   wb_fluid --list
//   wb_fluid --version
//
// Cases live in demos/fluid_cases/*.cpp and register themselves (fluid_case.h). Every case writes
// DIR/summary.json with cells, steps, wall_seconds, ns_per_cell_step, threads and its own figures,
// the version and the command line.
#include "atomic_file.h"
#include "fluid_case.h"
#include "process_clock.h"
#include "provenance.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

namespace wb::fluid_cases {

std::map<std::string, FluidCase>& fluidCaseRegistry()
{
	static std::map<std::string, FluidCase> registry;
	return registry;
}

}  // namespace wb::fluid_cases

namespace {

using wb::fluid_cases::FluidCaseOptions;
using wb::fluid_cases::FluidCaseResult;

void usage(std::FILE* f)
{
	std::fprintf(f,
		"usage: wb_fluid CASE [--n N] [--re RE] [--dt DT] [--steps K] [--threads T] --out DIR [--key value ...]\n"
		"       wb_fluid --list\n       wb_fluid --version\ncases:\n");
	for (const auto& kv : wb::fluid_cases::fluidCaseRegistry())
		std::fprintf(f, "  %-18s %s\n", kv.first.c_str(), kv.second.help.c_str());
}

double parseNumber(const std::string& key, const std::string& value)
{
	std::size_t used = 0;
	double v = 0.0;
	try
	{
		v = std::stod(value, &used);
	}
	catch (const std::exception&)
	{
		used = 0;
	}
	if (used != value.size() || !std::isfinite(v))
		throw std::invalid_argument("--" + key + " = '" + value + "' is not a finite number");
	return v;
}

long parseInteger(const std::string& key, const std::string& value, long lo, long hi)
{
	const double v = parseNumber(key, value);
	if (v != std::floor(v) || v < double(lo) || v > double(hi))
		throw std::invalid_argument("--" + key + " = " + value + " is out of range: must be an integer in [" + std::to_string(lo)
			+ ", " + std::to_string(hi) + "]");
	return long(v);
}

}  // namespace

int main(int argc, char** argv)
{
	wb::reexecWithPassiveOpenMpWait(argv);
	try
	{
		if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
		{
			usage(argc < 2 ? stderr : stdout);
			return argc < 2 ? 2 : 0;
		}
		if (std::string(argv[1]) == "--version")
		{
			std::printf("wb_fluid %s\n", wb::windborneVersion());
			return 0;
		}
		if (std::string(argv[1]) == "--list")
		{
			for (const auto& kv : wb::fluid_cases::fluidCaseRegistry())
				std::printf("%s\n", kv.first.c_str());
			return 0;
		}
		const std::string name = argv[1];
		auto& reg = wb::fluid_cases::fluidCaseRegistry();
		auto it = reg.find(name);
		if (it == reg.end())
		{
			std::fprintf(stderr, "wb_fluid: unknown case '%s'\n", name.c_str());
			usage(stderr);
			return 2;
		}
		FluidCaseOptions opts;
		opts.threads = 1;
		for (int a = 2; a < argc; ++a)
		{
			std::string key = argv[a];
			if (key.rfind("--", 0) != 0)
				throw std::invalid_argument("argument '" + key + "' is not an option: options look like --key value");
			key = key.substr(2);
			std::string value;
			const std::size_t eq = key.find('=');
			if (eq != std::string::npos)
			{
				value = key.substr(eq + 1);
				key = key.substr(0, eq);
			}
			else if (a + 1 < argc && std::string(argv[a + 1]).rfind("--", 0) != 0)
				value = argv[++a];
			else
				value = "1";  // a flag
			if (key == "n")
				opts.n = int(parseInteger(key, value, 2, 100000));
			else if (key == "re")
			{
				opts.re = parseNumber(key, value);
				if (!(opts.re > 0.0))
					throw std::invalid_argument("--re = " + value + " is out of range: must be > 0");
			}
			else if (key == "dt")
			{
				opts.dt = parseNumber(key, value);
				if (!(opts.dt > 0.0))
					throw std::invalid_argument("--dt = " + value + " s is out of range: must be > 0 s");
			}
			else if (key == "steps")
				opts.steps = parseInteger(key, value, 0, 1000000000L);
			else if (key == "threads")
				opts.threads = int(parseInteger(key, value, 1, 1024));
			else if (key == "out")
				opts.out = value;
			else
				opts.extra[key] = value;
		}
		if (opts.out.empty() || opts.out == "1")
			throw std::invalid_argument("--out DIR is required: the directory for summary.json and the case's files");
		std::filesystem::create_directories(opts.out);
		omp_set_num_threads(opts.threads);

		FluidCaseResult result;
		const auto t0 = std::chrono::steady_clock::now();
		it->second.run(opts, result);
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
		std::printf("%s", out.json().c_str());
		return 0;
	}
	catch (const std::invalid_argument& e)
	{
		// bad input (wb::fluid::InputError, wb::InputError, option parsing): exit 2, as every tool
		std::fprintf(stderr, "wb_fluid: %s\n", e.what());
		return 2;
	}
	catch (const std::exception& e)
	{
		// the run itself failed (divergence or NaN guard, I/O)
		std::fprintf(stderr, "wb_fluid: %s\n", e.what());
		return 1;
	}
}
