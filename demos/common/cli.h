// windborne demos: the pieces every tool shares (Range, parseNumber, requireInRange, runToolMain).
// The tools and the benches parse their command lines with CLI11 through cli11_app.h and option
// tables, converting values with these functions. Numbers are parsed strictly: the whole string
// must be a finite decimal number ("3kg", "nan", "1e999", "" are rejected). Every error is a wb::InputError whose message names the option, the value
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

// Formats a double for messages: shortest text that reads back to the same value.
std::string formatNumber(double v);

}  // namespace wb

#endif
