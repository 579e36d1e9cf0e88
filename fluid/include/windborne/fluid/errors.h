// windborne fluid: error types of the wind solver (fluid/ depends on nothing above it).
#ifndef WINDBORNE_FLUID_ERRORS_H
#define WINDBORNE_FLUID_ERRORS_H

#include <stdexcept>
#include <string>

namespace wb::fluid {

// Bad input to the solver (grid, boundary conditions, time step, sample point outside the box).
// The message names the parameter, its value and the accepted range, e.g.
// "grid.nx = 1 is out of range: must be >= 2". Nothing is ever clamped silently.
class InputError : public std::invalid_argument {
public:
	explicit InputError(const std::string& what) : std::invalid_argument(what) {}
};

// A run that cannot continue honestly: NaN/inf or a velocity blow-up found while stepping. The
// message says where (cell index and position) and when (step and time), and which checkpoint (if
// any) holds the last good state.
class SolverError : public std::runtime_error {
public:
	explicit SolverError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace wb::fluid

#endif
