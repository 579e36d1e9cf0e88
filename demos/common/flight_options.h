// windborne demos: the options of one flight, listed once (option_table.h).
//
// Every option that sets a FlightConfig is visited here with its field, unit, accepted range and
// help line; the field's value in a default FlightConfig is the default. wb_flight and wb_sweep
// register this table on their command lines (Cli11Options), the summaries' `inputs` block is
// written from it (flightInputs), a resumed sweep compares recorded inputs with it
// (firstInputDifference), and validateFlightConfig() range-checks a configuration built in code
// with it (checkFlightOptionRanges). The two tools cannot drift apart.
//
// The table is a list of groups, each one function that opens its option group (a section of
// --help) and visits its options. A force model with options of its own (a coupled CFD model:
// --cfd-dim, --cells-per-length, --box LX,LY,LZ, --wall, --threads, ...) adds its struct to
// FlightConfig, one group function, and one line in flightOptionGroups(); vector values use
// OptionVisitor::vector (as --v0 does), and cross-option checks go to validateFlightConfig().
#ifndef WINDBORNE_DEMOS_FLIGHT_OPTIONS_H
#define WINDBORNE_DEMOS_FLIGHT_OPTIONS_H

#include <string>
#include <vector>

#include "flight.h"
#include "json.h"
#include "option_table.h"

namespace wb {

// One group of flight options: visits them on `v`, bound to the fields of `c`.
using FlightOptionGroup = void (*)(OptionVisitor& v, FlightConfig& c);

// The groups in --help order: force model, plate, release, air and gravity, atmospheric wind
// (profile and turbulence), time stepping, coupled CFD.
const std::vector<FlightOptionGroup>& flightOptionGroups();

// Visits every flight option, group by group.
void visitFlightOptions(OptionVisitor& v, FlightConfig& c);

// The summary's `inputs` block: every option by its key (numbers, strings, null for no
// coefficient file, [x, y, z] arrays for vectors).
Json flightInputs(const FlightConfig& c);

// Throws InputError for the first option whose value is outside its own range (cross-option
// checks are validateFlightConfig's).
void checkFlightOptionRanges(const FlightConfig& c);

// Compares a recorded inputs block with c's. Returns false and fills `d` with the first differing
// option (or a recorded key no option has).
bool sameFlightInputs(const Json& recorded, const FlightConfig& c, InputDifference& d);

// Throws InputError naming the first cfd option given to a flight of another model.
void requireCfdOptionsUnused(const FlightConfig& c);

// The help text on the time-step bound (flight.h, StepBound), for the tools' --help.
std::string stepBoundHelp();

}  // namespace wb

#endif
