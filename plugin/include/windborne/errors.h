// windborne: input validation and error types shared by every layer above fluid/.
#ifndef WINDBORNE_ERRORS_H
#define WINDBORNE_ERRORS_H

#include <stdexcept>
#include <string>

namespace wb {

// Bad user input: the message names the parameter, the value and the accepted range, e.g.
// "length = -1 m is out of range: must be > 0 m". Nothing is ever clamped silently.
class InputError : public std::invalid_argument {
public:
	explicit InputError(const std::string& what) : std::invalid_argument(what) {}
};

// A simulation that cannot continue honestly (NaN in a state, rotation guard violated).
class SimulationError : public std::runtime_error {
public:
	explicit SimulationError(const std::string& what) : std::runtime_error(what) {}
};

// Throws InputError unless lo < value < hi (open bounds; pass +-infinity for no bound) and value
// is finite. `unit` is appended to numbers in the message ("m", "kg", "" ...).
void requireOpen(const char* name, double value, double lo, double hi, const char* unit = "");
// Same with closed bounds lo <= value <= hi.
void requireClosed(const char* name, double value, double lo, double hi, const char* unit = "");
// Throws InputError unless value is finite and > 0.
void requirePositive(const char* name, double value, const char* unit = "");
// Throws InputError unless value is finite.
void requireFinite(const char* name, double value, const char* unit = "");

}  // namespace wb

#endif
