// The wind of a flight (demos/common/flight_wind.cpp): the defaults keep the uniform wind and the
// inputs block unchanged; a turbulent flight is reproducible from its seed and leaves the XY plane.
#include <gtest/gtest.h>

#include <string>

#include "flight.h"
#include "flight_options.h"
#include "windborne/errors.h"

namespace wb {
namespace {

TEST(FlightWind, DefaultIsTheUniformWindAndInputsBlockHasNoAtmosphereKeys)
{
	FlightConfig c;
	const auto w = makeFlightWind(c);
	ASSERT_NE(dynamic_cast<const UniformWind*>(w.get()), nullptr);
	EXPECT_EQ(w->velocityAt(0, btVector3(0, 10, 0)), btVector3(20, 0, 0));
	const std::string inputs = flightInputs(c).dump();
	EXPECT_EQ(inputs.find("turbulence"), std::string::npos) << inputs;
	EXPECT_EQ(inputs.find("wind_profile"), std::string::npos) << inputs;
	c.atmosphere.profile = "log";
	EXPECT_NE(flightInputs(c).dump().find("\"terrain\""), std::string::npos);
}

TEST(FlightWind, LogProfileOfTerrainGivesWindAtReferenceHeight)
{
	FlightConfig c;
	c.atmosphere.profile = "log";
	c.atmosphere.terrain = "III";
	c.atmosphere.reference_height = 15.0;
	const auto w = makeFlightWind(c);
	EXPECT_NEAR(w->velocityAt(0, btVector3(0, 15, 0)).x(), 20.0, 1e-12);
	EXPECT_NEAR(w->velocityAt(0, btVector3(0, 1.5, 0)).x(), 20.0 * std::log(1.5 / 0.3) / std::log(15 / 0.3), 1e-12);
	c.atmosphere.reference_height = 0.2;
	EXPECT_THROW(validateFlightConfig(c), InputError);
}

TEST(FlightWind, TurbulentQs3dFlightReproducibleFromSeedAndDeflectedAcrossWind)
{
	FlightConfig c;
	c.model = "qs3d";
	c.atmosphere.intensity = 0.15;
	c.atmosphere.length_scale = 30.0;
	const FlightResult a = runFlight(c), b = runFlight(c);
	ASSERT_TRUE(a.landed);
	EXPECT_EQ(a.impact.x_WP, b.impact.x_WP);
	EXPECT_EQ(a.flight_time, b.flight_time);
	EXPECT_GT(std::fabs(a.impact.x_WP.z()), 0.1);  // the steady wind keeps this flight at z = 0
	c.atmosphere.seed = 2;
	const FlightResult other = runFlight(c);
	EXPECT_GT((other.impact.x_WP - a.impact.x_WP).length(), 0.1);
}

}  // namespace
}  // namespace wb
