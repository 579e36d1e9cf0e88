// windborne demos (private): what flight.cpp and flight_run.cpp share.
#ifndef WINDBORNE_DEMOS_FLIGHT_INTERNAL_H
#define WINDBORNE_DEMOS_FLIGHT_INTERNAL_H

#include <memory>
#include <string>

#include "flight.h"
#include "windborne/force_model.h"

namespace wb {

constexpr double kMaxSteps = 1e7;  // memory bound on the steps of a flight

struct CoefficientInfo {
	std::string source;
	bool estimate = true;
};
// the rotating-plate table in use (windborne/coefficients.h); a file is parsed here, so its
// errors (with the line number) come before the flight
CoefficientInfo coefficientInfo(const FlightConfig& c);

struct Dimensionless {
	double K, Fr_L, D;
};
// docs/models/conventions.md: K = rho U^2 A / (2 m g), Fr_L = U / sqrt(g L), D = m L^2 / Izz; K and
// Fr_L are left 0 when g = 0 (undefined)
Dimensionless dimensionlessGroups(const FlightConfig& c, double Izz);

// the force model of a configuration (coefficient-file errors name --coefficients; a planar
// model's start is checked; the cfd model gets its options)
std::unique_ptr<ForceModel> makeModel(const FlightConfig& c);

}  // namespace wb

#endif
