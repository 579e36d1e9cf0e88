// wb_fluid case registry: each demos/fluid_cases/<case>.cpp registers itself with WB_FLUID_CASE
// and is linked straight into wb_fluid (demos/CMakeLists.txt).
//
//   WB_FLUID_CASE(runCavity, "cavity", "lid-driven cavity",
//                 join({numerics::options(), {{"tol", "T", "steady-state tolerance (default 1e-6)"}}}))
//   {
//       ... opts.n, opts.extraDouble("omega-star", 0.4) ...
//       result.set("cells", double(cells)); result.set("steps", double(steps));
//       result.set("wall_seconds", seconds);   // time of the stepping loop only
//       result.set("cd_mean", cd);
//   }
//
// wb_fluid gives every case a CLI11 subcommand with the common options and the case's own ones
// (an option the case does not declare is refused), parses the common options, sets the OpenMP
// thread count, creates --out DIR, runs the case and writes DIR/summary.json atomically: the
// case's figures plus "case", "threads" and "ns_per_cell_step" = 1e9 * wall_seconds / (cells *
// steps) (computed by the driver when the case set cells, steps and wall_seconds). A bad value
// found by the case (wb::InputError, wb::fluid::InputError) exits with 2 and removes the folder
// the run created; a failed run (solver guard, I/O) exits with 1.
#ifndef WINDBORNE_DEMOS_FLUID_CASE_H
#define WINDBORNE_DEMOS_FLUID_CASE_H

#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cli.h"
#include "json.h"
#include "windborne/fluid/errors.h"

namespace wb::fluid_cases {

// The comma-separated numbers of `text`, each finite and > 0, into `out`; false with `bad` set to
// the first entry that is not (the caller names the option in its error).
inline bool positiveList(const std::string& text, std::vector<double>& out, std::string& bad)
{
	out.clear();
	std::stringstream ss(text);
	std::string item;
	while (std::getline(ss, item, ','))
	{
		double v = 0.0;
		if (!wb::readFiniteNumber(item, v) || !(v > 0.0))
		{
			bad = item;
			return false;
		}
		out.push_back(v);
	}
	return true;
}

// One option of a case, as --help lists it: --name METAVAR, then what it is with its unit and
// default ("steady-state tolerance on max |du/dt| [1/s] (default 1e-6)").
struct CaseOption
{
	std::string name;     // without the dashes
	std::string metavar;  // the value in --help ("T")
	std::string help;
};
using CaseOptionList = std::vector<CaseOption>;

// the options of several lists, in order (a case's own and the shared sets it uses)
inline CaseOptionList join(std::initializer_list<CaseOptionList> lists)
{
	CaseOptionList all;
	for (const CaseOptionList& l : lists)
		all.insert(all.end(), l.begin(), l.end());
	return all;
}

// Common options of every case (0 / negative = "not given": the case picks its default) plus the
// case's own options as given on the command line (e.g. extra["dim"] = "3"). Only options the
// case declares reach `extra` (wb_fluid refuses the others); reading an option the case did not
// declare is a programming error (std::logic_error) once `declared` is set.
struct FluidCaseOptions
{
	int n = 0;            // --n N: cells along the reference length
	double re = 0.0;      // --re RE
	double dt = 0.0;      // --dt DT (s); 0 = adaptive
	long steps = -1;      // --steps K; -1 = the case's own end condition
	int threads = 1;      // --threads T (already applied with omp_set_num_threads)
	std::string out;      // --out DIR (created by the driver)
	std::map<std::string, std::string> extra;
	const CaseOptionList* declared = nullptr;  // the case's options (set by wb_fluid)

	bool has(const std::string& key) const
	{
		requireDeclared(key);
		return extra.count(key) != 0;
	}
	std::string extraString(const std::string& key, const std::string& fallback) const
	{
		requireDeclared(key);
		auto it = extra.find(key);
		return it == extra.end() ? fallback : it->second;
	}
	// a finite decimal number (wb::parseNumber); throws an InputError naming the option
	double extraDouble(const std::string& key, double fallback) const
	{
		requireDeclared(key);
		auto it = extra.find(key);
		return it == extra.end() ? fallback : wb::parseNumber(key, it->second);
	}
	// a base-10 integer (wb::parseInteger) that fits an int; throws an InputError naming the option
	int extraInt(const std::string& key, int fallback) const
	{
		requireDeclared(key);
		auto it = extra.find(key);
		if (it == extra.end())
			return fallback;
		const long v = wb::parseInteger(key, it->second);
		if (v < long(std::numeric_limits<int>::min()) || v > long(std::numeric_limits<int>::max()))
			throw wb::fluid::InputError("--" + key + " = '" + it->second + "' is not an integer of at most 10 digits");
		return int(v);
	}
	// one of `allowed`; throws an InputError naming the option, the value and the choices
	std::string extraChoice(const std::string& key, const std::string& fallback,
	                        const std::vector<std::string>& allowed) const
	{
		const std::string v = extraString(key, fallback);
		std::string list;
		for (const std::string& a : allowed)
		{
			if (a == v)
				return v;
			list += (list.empty() ? "" : ", ") + a;
		}
		throw wb::fluid::InputError("--" + key + " = '" + v + "' is out of range: must be one of " + list);
	}
	std::string path(const std::string& file) const { return out + "/" + file; }

private:
	void requireDeclared(const std::string& key) const
	{
		if (!declared)
			return;
		for (const CaseOption& o : *declared)
			if (o.name == key)
				return;
		throw std::logic_error("internal: the case reads --" + key + " but does not declare it");
	}
};

// The figures of summary.json, in insertion order (wb::Json: numbers round-trip, NaN and
// infinities are written as null, docs/output-formats.md).
class FluidCaseResult
{
public:
	void set(const std::string& key, double value) { m_json.set(key, value); }
	// a JSON array of numbers, each written as set() writes one
	void set(const std::string& key, const std::vector<double>& values)
	{
		wb::Json a = wb::Json::array();
		for (double v : values)
			a.push(wb::Json(v));
		m_json.set(key, std::move(a));
	}
	void set(const std::string& key, const std::string& text) { m_json.set(key, wb::Json(text)); }
	void set(const std::string& key, const char* text) { m_json.set(key, wb::Json(text)); }
	// an array or object
	void set(const std::string& key, wb::Json value) { m_json.set(key, std::move(value)); }
	void setBool(const std::string& key, bool b) { m_json.set(key, wb::Json(b)); }
	bool has(const std::string& key) const { return m_json.has(key); }
	double number(const std::string& key) const  // NaN when absent or not a number
	{
		return m_json.has(key) && m_json[key].isNumber() ? m_json[key].asNumber() : std::nan("");
	}
	std::string json() const { return m_json.dump(2); }

private:
	wb::Json m_json = wb::Json::object();
};

using FluidCaseFn = std::function<void(const FluidCaseOptions& opts, FluidCaseResult& result)>;

struct FluidCase
{
	std::string name, help;
	CaseOptionList options;  // the case's own options (the common ones are wb_fluid's)
	FluidCaseFn run;
};

// The registry (defined in demos/wb_fluid.cpp; function-local static, safe at static init).
std::map<std::string, FluidCase>& fluidCaseRegistry();

struct FluidCaseRegistrar
{
	FluidCaseRegistrar(const char* name, const char* help, FluidCaseFn fn, CaseOptionList options)
	{
		fluidCaseRegistry()[name] = FluidCase{name, help, std::move(options), std::move(fn)};
	}
};

}  // namespace wb::fluid_cases

// Defines `static void fn(const FluidCaseOptions&, FluidCaseResult&)` and registers it as `name`
// with its options (a CaseOptionList expression, the last argument).
#define WB_FLUID_CASE(fn, name, help, ...) \
	static void fn(const ::wb::fluid_cases::FluidCaseOptions& opts, ::wb::fluid_cases::FluidCaseResult& result); \
	static ::wb::fluid_cases::FluidCaseRegistrar fn##_registrar(name, help, fn, __VA_ARGS__); \
	static void fn(const ::wb::fluid_cases::FluidCaseOptions& opts, ::wb::fluid_cases::FluidCaseResult& result)

#endif
