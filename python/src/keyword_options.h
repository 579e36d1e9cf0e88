// windborne Python module: keyword arguments read by a tool's own command-line table.
//
// windborne.fly(**options) and windborne.sweep(**options) take the options of wb_flight and
// wb_sweep as keywords named after the option, dashes as underscores (air_density=1.2 is
// --air-density 1.2). The keywords become the tool's argument list, which the tool's CLI11 table
// (cli11_app.h, over the option tables of flight_options.h) parses: names, defaults, ranges and
// error messages are the tool's, and an option added to the table is a keyword at once.
// Values: a float as its shortest round-trip text (Python's repr), an int as its digits, a
// sequence of numbers as "a,b,c" (vector options such as v0=(1, 0, 0)), a str as it is, None as
// "" (no file), a bool as "True" or "False"; a flag takes True (given) or False (left out).
#ifndef WINDBORNE_PYTHON_KEYWORD_OPTIONS_H
#define WINDBORNE_PYTHON_KEYWORD_OPTIONS_H

#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <pybind11/pybind11.h>

#include "option_table.h"

namespace wb::python {

// The names (without dashes) of the flags among the visited options.
class FlagNames : public OptionVisitor {
public:
	void number(const OptionInfo&, double&, const Range&) override {}
	void integer(const OptionInfo&, long&, long, long) override {}
	void choice(const OptionInfo&, std::string&, const std::vector<std::string>&) override {}
	void inputFile(const OptionInfo&, std::string&) override {}
	void text(const OptionInfo&, std::string&) override {}
	void flag(const OptionInfo& o, bool&) override { m_names.insert(o.name); }
	void vector(const OptionInfo&, double*, int, const Range&) override {}
	const std::set<std::string>& names() const { return m_names; }

private:
	std::set<std::string> m_names;
};

// The keyword list of a docstring: per visited option, its keyword (dashes as underscores) and
// the tool's help line ("    air_density: air density [kg/m^3], > 0 (default 1.225)"), under each
// group's title.
class KeywordHelp : public OptionVisitor {
public:
	explicit KeywordHelp(std::set<std::string> omit = {}) : m_omit(std::move(omit)) {}
	void group(const std::string& title, const std::string& description) override;
	void number(const OptionInfo& o, double& value, const Range& range) override;
	void integer(const OptionInfo& o, long& value, long lo, long hi) override;
	void choice(const OptionInfo& o, std::string& value, const std::vector<std::string>& allowed) override;
	void inputFile(const OptionInfo& o, std::string& path) override;
	void text(const OptionInfo& o, std::string& value) override;
	void flag(const OptionInfo& o, bool& value) override;
	void vector(const OptionInfo& o, double* values, int n, const Range& component) override;
	const std::string& text() const { return m_text; }

private:
	void line(const OptionInfo& o, const std::string& help);
	std::set<std::string> m_omit;
	std::string m_text;
};

// The command-line arguments of the keywords, in their order ("--air-density", "1.2", ...).
// Throws wb::InputError for a flag given something other than True or False, or a value that is
// neither a number, a sequence of numbers, a str nor None.
std::vector<std::string> keywordArguments(const pybind11::kwargs& options, const std::set<std::string>& flags);

// Parses `args` with `app` (its options registered, no --help or --version): throws
// wb::InputError with the tool's one-line message for an unknown keyword or a bad value.
void parseKeywordArguments(CLI::App& app, const std::vector<std::string>& args);

}  // namespace wb::python

#endif
