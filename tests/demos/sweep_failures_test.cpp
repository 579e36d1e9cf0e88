// SweepFailures (sweep_flights.h): the failures of flights flown in parallel, raised after the loop
// as the first in alpha0 order with wb_sweep's message for each kind of failure.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "sweep_flights.h"

namespace wb {
namespace {

std::vector<FlightConfig> configs(const std::vector<double>& alphas)
{
	std::vector<FlightConfig> cs;
	for (double a : alphas) {
		FlightConfig c;
		c.alpha0_deg = a;
		c.dt = 0.002;
		cs.push_back(c);
	}
	return cs;
}

TEST(SweepFailures, NoFailureThrowsNothing)
{
	SweepFailures failures(3);
	for (std::size_t i = 0; i < 3; ++i) failures.guard(i, [] {});
	EXPECT_NO_THROW(failures.throwFirst(configs({-30, 0, 30})));
}

TEST(SweepFailures, TheFirstFailureInFlightOrderIsRaisedWhateverOrderTheyHappened)
{
	const auto cs = configs({-30, 0, 30});
	SweepFailures failures(3);
	failures.guard(2, [] { throw InputError("late"); });
	failures.guard(1, [] { throw SimulationError("NaN in the state"); });
	try {
		failures.throwFirst(cs);
		FAIL() << "no exception";
	} catch (const InputError& e) {
		EXPECT_EQ(std::string(e.what()),
		          "--dt = 0.002 s: the simulation stopped in flight alpha0 = 0 deg: NaN in the state (use a smaller --dt)");
	}
}

TEST(SweepFailures, BadInputAndOtherErrorsKeepTheirKindAndNameTheFlight)
{
	const auto cs = configs({15, 45});
	SweepFailures input(2);
	input.guard(0, [] { throw InputError("mass = -1 kg is out of range"); });
	EXPECT_THROW(
	    {
		    try {
			    input.throwFirst(cs);
		    } catch (const InputError& e) {
			    EXPECT_EQ(std::string(e.what()), "flight alpha0 = 15 deg: mass = -1 kg is out of range");
			    throw;
		    }
	    },
	    InputError);
	SweepFailures other(2);
	other.guard(1, [] { throw std::runtime_error("disk full"); });
	try {
		other.throwFirst(cs);
		FAIL() << "no exception";
	} catch (const InputError&) {
		FAIL() << "an I/O failure is not bad input";
	} catch (const std::runtime_error& e) {
		EXPECT_EQ(std::string(e.what()), "flight alpha0 = 45 deg: disk full");
	}
}

}  // namespace
}  // namespace wb
