// windborne demos: the pieces every tool shares (Range, parseNumber, requireInRange, runToolMain),
// and CommandLine, the strict --name VALUE parser wb_scene still uses. The other tools and the
// benches parse with CLI11 through cli11_app.h and option tables.
//
// Every option takes exactly one value ("--mass 3.0"); "--name=VALUE" is accepted too. Numbers
// are parsed strictly: the whole string must be a finite decimal number ("3kg", "nan", "1e999",
// "" are rejected). Every error is a wb::InputError whose message names the option, the value
// and the accepted range or set, so the tools can print it as their one stderr line.
#ifndef WINDBORNE_DEMOS_CLI_H
#define WINDBORNE_DEMOS_CLI_H

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace wb {

// An interval for a numeric option; open or closed at each end (infinite ends mean no bound).
struct Range {
	double lo = -std::numeric_limits<double>::infinity();
	double hi = std::numeric_limits<double>::infinity();
	bool loClosed = false;
	bool hiClosed = false;

	static Range positive();                                 // (0, inf)
	static Range nonNegative();                              // [0, inf)
	static Range closed(double lo, double hi);               // [lo, hi]
	static Range open(double lo, double hi);                 // (lo, hi)
	static Range halfOpen(double lo, double hi);             // [lo, hi)
	static Range above(double lo);                           // (lo, inf)
	static Range below(double hi);                           // (-inf, hi)
	static Range any();                                      // (-inf, inf), finite values only

	bool contains(double v) const;
	std::string describe(const std::string& unit = "") const;  // e.g. "must be in (0, 0.0098) s"
	std::string text(const std::string& unit = "") const;      // e.g. "in (0, 0.0098) s", "> 0 kg", "finite"
};

// Reads `text` as a finite decimal double (the whole string; no spaces, hexadecimal, nan, inf or
// overflow). Returns false if it is not one.
bool readFiniteNumber(const std::string& text, double& value);
// Parses `text` as a finite double (readFiniteNumber). Throws wb::InputError naming `option`
// and the text.
double parseNumber(const std::string& option, const std::string& text);
// Parses `text` as a base-10 integer (no fraction, no exponent, fits in long).
long parseInteger(const std::string& option, const std::string& text);

// The main() of every windborne tool: returns fn(argc, argv). A wb::InputError, or a
// wb::SimulationError (a guard stopped the run), prints "<program>: <message>" as one stderr line
// and returns 2; any other exception prints "<program>: unexpected error: ..." and returns 1.
int runToolMain(const char* program, int (*fn)(int, char**), int argc, char** argv);

// Throws InputError "--<option> = <value> <unit> is out of range: <range>" unless r contains v.
void requireInRange(const std::string& option, double value, const Range& r, const std::string& unit = "");

class CommandLine {
public:
	// program: the executable name for usage(); summary: one line on what it does.
	CommandLine(std::string program, std::string summary);

	// Declares an option "--name" taking one value. metavar names the value in the usage text,
	// help says what it is, with its unit and default.
	void option(const std::string& name, const std::string& metavar, const std::string& help);

	// Parses argv[1..argc). Returns false if --help / -h was given (the caller prints usage()
	// and exits 0). Throws InputError for an unknown option (listing the known ones), a
	// missing value, a repeated option or a positional argument.
	bool parse(int argc, const char* const* argv);

	bool has(const std::string& name) const;
	// The raw value, or `fallback` if the option was not given.
	std::string text(const std::string& name, const std::string& fallback) const;
	// A number in `range` [unit]; the fallback is returned unchecked (defaults are trusted).
	double number(const std::string& name, double fallback, const Range& range,
	              const std::string& unit = "") const;
	// An integer in [lo, hi].
	long integer(const std::string& name, long fallback, long lo, long hi) const;
	// One of `allowed`.
	std::string choice(const std::string& name, const std::string& fallback,
	                   const std::vector<std::string>& allowed) const;

	std::string usage() const;
	const std::string& program() const { return m_program; }

private:
	struct Spec {
		std::string name, metavar, help;
	};
	const Spec* find(const std::string& name) const;
	void requireDeclared(const std::string& name) const;
	std::string knownList() const;

	std::string m_program, m_summary;
	std::vector<Spec> m_specs;
	std::map<std::string, std::string> m_values;
};

// Formats a double for messages: shortest text that reads back to the same value.
std::string formatNumber(double v);

}  // namespace wb

#endif
