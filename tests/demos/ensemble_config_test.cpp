// Tests of demos/common/ensemble_config.cpp: fixed values set the base flight, distributions become
// the sampled columns, density times each flight's volume gives its mass, a vector's components
// are sampled one by one, the fingerprint follows the inputs and the seed, and a normal whose
// largest sample leaves the option's range is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "config_file.h"
#include "ensemble_config.h"
#include "windborne/errors.h"

namespace wb {
namespace {

EnsembleConfig parse(const std::string& text) { return parseEnsembleConfig(config::parseConfigText(text, "e.toml")); }

TEST(EnsembleConfig, FixedValuesSetTheBaseAndDistributionsAreTheSampledColumns)
{
	const EnsembleConfig e = parse("alpha0 = 45\nwind = { uniform = [18, 22] }\nair_density = 1.2\nmodel = { choice = [\"qs3d\"] }\n");
	EXPECT_EQ(e.base.alpha0_deg, 45.0);
	EXPECT_EQ(e.base.air_density, 1.2);
	EXPECT_EQ(e.base.model, "qs3d");  // a choice of one is fixed
	ASSERT_EQ(e.sampled().size(), 1u);
	EXPECT_EQ(e.sampled()[0]->key, "wind");
	for (long i = 0; i < 50; ++i) {
		const EnsembleFlight f = sampleFlight(e, i);
		EXPECT_GE(f.config.wind, 18.0);
		EXPECT_LE(f.config.wind, 22.0);
		EXPECT_EQ(f.values.size(), 1u);
		EXPECT_EQ(std::stod(f.values[0]), f.config.wind);  // the column round-trips
	}
}

TEST(EnsembleConfig, FixedInputsBlockLeavesOutTheSampledOptions)
{
	const Json in = fixedFlightInputs(parse("alpha0 = { uniform = [-9, 9] }\nomega0 = [0, 0, { normal = [0, 1] }]\ndensity = 100\n"));
	EXPECT_FALSE(in.has("alpha0_deg"));
	EXPECT_FALSE(in.has("omega0"));
	EXPECT_FALSE(in.has("mass"));
	EXPECT_EQ(in["wind"].asNumber(), 20.0);
	EXPECT_EQ(in["model"].asString(), "qs3d");
}

TEST(EnsembleConfig, DensityTimesEachFlightsVolumeIsItsMass)
{
	const EnsembleConfig e = parse("density = 120\nthickness = { uniform = [0.01, 0.03] }\nlength = 2\n");
	for (long i = 0; i < 20; ++i) {
		const EnsembleFlight f = sampleFlight(e, i);
		EXPECT_DOUBLE_EQ(f.config.mass, 120.0 * 2.0 * 1.0 * f.config.geometry.thickness);
	}
}

TEST(EnsembleConfig, VectorComponentsAreSampledOneByOne)
{
	const EnsembleConfig e = parse("omega0 = [0, 0, { normal = [0, 2] }]\nx0 = { uniform = [-5, 5] }\n");
	ASSERT_EQ(e.sampled().size(), 2u);
	EXPECT_EQ(e.sampled()[0]->key, "omega0_wz");
	EXPECT_EQ(e.sampled()[1]->key, "x0");
	bool nonZero = false;
	for (long i = 0; i < 10; ++i) {
		const EnsembleFlight f = sampleFlight(e, i);
		EXPECT_EQ(f.config.w0_WP.x(), 0.0);
		EXPECT_EQ(f.config.w0_WP.y(), 0.0);
		nonZero = nonZero || f.config.w0_WP.z() != 0.0;
		EXPECT_LE(std::fabs(f.x0), 5.0);
	}
	EXPECT_TRUE(nonZero);
}

TEST(EnsembleConfig, FingerprintFollowsTheInputsAndTheSeedButNotTheFlightCount)
{
	const std::string a = parse("alpha0 = { uniform = [-90, 90] }\n").fingerprint();
	EXPECT_EQ(a.size(), 16u);
	EXPECT_EQ(a, parse("alpha0 = { uniform = [-90, 90] }\nflights = 7\n").fingerprint());
	EXPECT_NE(a, parse("alpha0 = { uniform = [-90, 80] }\n").fingerprint());
	EXPECT_NE(a, parse("alpha0 = { uniform = [-90, 90] }\nseed = 2\n").fingerprint());
	EXPECT_NE(a, parse("alpha0 = { uniform = [-90, 90] }\nmass = 2\n").fingerprint());
}

TEST(EnsembleConfig, NormalWhoseLargestSampleLeavesTheRangeIsRefused)
{
	// 8.5717 sd below the mean: 20 - 8.5717 * 2.3 = 0.285 > 0 is accepted, sd 2.4 reaches -0.57
	EXPECT_NO_THROW(parse("wind = { normal = [20, 2.3] }\n"));
	try {
		parse("wind = { normal = [20, 2.4] }\n");
		ADD_FAILURE() << "no error";
	} catch (const InputError& err) {
		EXPECT_EQ(std::string(err.what()).rfind("e.toml:1: wind = {normal = [20, 2.4]} reaches -0.57", 0), 0u) << err.what();
	}
}

}  // namespace
}  // namespace wb
