// windborne demos: the wind of one flight (flight.h, makeFlightWind).
#include "flight.h"

#include <cstdint>

#include "cli.h"

#include "windborne/cfd/turbulent_wind.h"
#include "windborne/errors.h"
#include "windborne/wind_profile.h"

namespace wb {

std::unique_ptr<WindField> makeFlightWind(const FlightConfig& c)
{
	const WindFlightConfig& a = c.atmosphere;
	if (a.profile == "uniform" && a.intensity == 0) return std::make_unique<UniformWind>(btVector3(c.wind, 0, 0));
	// uniform with turbulence: the power law with exponent 0 (no wind in the ground)
	const TerrainCategory terrain = parseTerrainCategory(a.terrain, "--terrain");
	WindProfileDef mean = WindProfileDef::forTerrain(terrain, a.profile == "log" ? ProfileLaw::Log : ProfileLaw::Power,
	                                                 c.wind, a.reference_height);
	if (a.profile == "uniform") mean.exponent = 0.0;
	if (a.profile == "log" && !(a.reference_height > mean.z0))
		throw InputError("--wind-height = " + formatNumber(a.reference_height) + " m is out of range: must be > z0 = " +
		                 formatNumber(mean.z0) + " m of --terrain " + a.terrain + " for the log law");
	if (a.intensity == 0) return std::make_unique<ProfileWind>(mean);
	cfd::TurbulentWindDef t;
	t.mean = mean;
	t.intensity = a.intensity;
	t.length_scale = a.length_scale;
	t.vertical_ratio = a.vertical_ratio;
	t.lateral_ratio = a.lateral_ratio;
	t.seed = static_cast<std::uint64_t>(a.seed);
	return std::make_unique<cfd::TurbulentWind>(t);
}

}  // namespace wb
