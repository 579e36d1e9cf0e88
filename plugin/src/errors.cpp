#include "windborne/errors.h"

#include <cmath>
#include <sstream>

namespace wb {
namespace {

std::string fmt(double v, const char* unit)
{
	std::ostringstream s;
	s.precision(10);
	s << v;
	if (unit && *unit) s << ' ' << unit;
	return s.str();
}

[[noreturn]] void fail(const char* name, double value, const char* unit, const std::string& range)
{
	throw InputError(std::string(name) + " = " + fmt(value, unit) + " is out of range: must be " + range);
}

}  // namespace

void requireFinite(const char* name, double value, const char* unit)
{
	if (!std::isfinite(value)) fail(name, value, unit, "a finite number");
}

void requirePositive(const char* name, double value, const char* unit)
{
	if (!std::isfinite(value) || !(value > 0)) fail(name, value, unit, "finite and > 0" + std::string(unit && *unit ? " " : "") + (unit ? unit : ""));
}

void requireOpen(const char* name, double value, double lo, double hi, const char* unit)
{
	if (!std::isfinite(value) || !(value > lo) || !(value < hi))
		fail(name, value, unit, "in (" + fmt(lo, "") + ", " + fmt(hi, "") + ")" + (unit && *unit ? std::string(" ") + unit : ""));
}

void requireClosed(const char* name, double value, double lo, double hi, const char* unit)
{
	if (!std::isfinite(value) || !(value >= lo) || !(value <= hi))
		fail(name, value, unit, "in [" + fmt(lo, "") + ", " + fmt(hi, "") + "]" + (unit && *unit ? std::string(" ") + unit : ""));
}

}  // namespace wb
