#include "cli.h"

#include <iostream>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "json.h"
#include "windborne/errors.h"

namespace wb {

std::string formatNumber(double v)
{
	if (std::isnan(v)) return "nan";
	if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
	return jsonNumber(v);
}

Range Range::positive() { return above(0.0); }
Range Range::nonNegative()
{
	Range r;
	r.lo = 0.0;
	r.loClosed = true;
	return r;
}
Range Range::closed(double lo, double hi)
{
	Range r;
	r.lo = lo;
	r.hi = hi;
	r.loClosed = r.hiClosed = true;
	return r;
}
Range Range::open(double lo, double hi)
{
	Range r;
	r.lo = lo;
	r.hi = hi;
	return r;
}
Range Range::halfOpen(double lo, double hi)
{
	Range r;
	r.lo = lo;
	r.hi = hi;
	r.loClosed = true;
	return r;
}
Range Range::above(double lo)
{
	Range r;
	r.lo = lo;
	return r;
}
Range Range::below(double hi)
{
	Range r;
	r.hi = hi;
	return r;
}
Range Range::any() { return Range(); }

bool Range::contains(double v) const
{
	if (!std::isfinite(v)) return false;
	const bool okLo = std::isinf(lo) || (loClosed ? v >= lo : v > lo);
	const bool okHi = std::isinf(hi) || (hiClosed ? v <= hi : v < hi);
	return okLo && okHi;
}

std::string Range::text(const std::string& unit) const
{
	const std::string u = unit.empty() ? "" : " " + unit;
	const bool hasLo = !std::isinf(lo), hasHi = !std::isinf(hi);
	if (!hasLo && !hasHi) return "finite";
	if (hasLo && !hasHi) return std::string(loClosed ? ">= " : "> ") + formatNumber(lo) + u;
	if (!hasLo && hasHi) return std::string(hiClosed ? "<= " : "< ") + formatNumber(hi) + u;
	return std::string("in ") + (loClosed ? "[" : "(") + formatNumber(lo) + ", " + formatNumber(hi) + (hiClosed ? "]" : ")") + u;
}

std::string Range::describe(const std::string& unit) const
{
	if (std::isinf(lo) && std::isinf(hi)) return "must be a finite number";
	return "must be " + text(unit);
}

bool readFiniteNumber(const std::string& text, double& value)
{
	if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return false;
	// strtod also reads hexadecimal floats, nan and inf; accept only decimal notation
	for (char c : text)
		if (c == 'x' || c == 'X' || c == 'p' || c == 'P' || c == 'n' || c == 'N') return false;
	errno = 0;
	char* end = nullptr;
	const double v = std::strtod(text.c_str(), &end);
	if (end != text.c_str() + text.size()) return false;
	if (errno == ERANGE && std::fabs(v) > 1.0) return false;
	if (!std::isfinite(v)) return false;
	value = v;
	return true;
}

double parseNumber(const std::string& option, const std::string& text)
{
	double v = 0;
	if (!readFiniteNumber(text, v)) throw InputError("--" + option + " = '" + text + "' is not a finite number");
	return v;
}

long parseInteger(const std::string& option, const std::string& text)
{
	const std::string bad = "--" + option + " = '" + text + "' is not an integer";
	if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) throw InputError(bad);
	errno = 0;
	char* end = nullptr;
	const long v = std::strtol(text.c_str(), &end, 10);
	if (end != text.c_str() + text.size() || errno == ERANGE) throw InputError(bad);
	return v;
}

void requireInRange(const std::string& option, double value, const Range& r, const std::string& unit)
{
	if (r.contains(value)) return;
	throw InputError("--" + option + " = " + formatNumber(value) + (unit.empty() ? "" : " " + unit) +
	                 " is out of range: " + r.describe(unit));
}

namespace {

// one stderr line, whatever the message holds
std::string oneLine(std::string s)
{
	for (char& ch : s)
		if (ch == '\n' || ch == '\r') ch = ' ';
	return s;
}

}  // namespace

int runToolMain(const char* program, int (*fn)(int, char**), int argc, char** argv)
{
	try {
		return fn(argc, argv);
	} catch (const InputError& e) {
		std::cerr << program << ": " << oneLine(e.what()) << "\n";
		return 2;
	} catch (const SimulationError& e) {
		std::cerr << program << ": simulation stopped: " << oneLine(e.what()) << "\n";
		return 2;
	} catch (const std::exception& e) {
		std::cerr << program << ": unexpected error: " << oneLine(e.what()) << "\n";
		return 1;
	}
}

}  // namespace wb
