// Tests of demos/common/ensemble_run.cpp: a release moved by (x0, z0) lands moved by the same
// amount (the wind is uniform), a row read back is the same outcome bit for bit, and a cut row is
// not taken for a flight.
#include <gtest/gtest.h>

#include <string>

#include "config_file.h"
#include "ensemble_config.h"
#include "ensemble_run.h"

namespace wb {
namespace {

EnsembleConfig parse(const std::string& text) { return parseEnsembleConfig(config::parseConfigText(text, "e.toml")); }

TEST(EnsembleRun, MovedReleaseLandsMovedByTheSameAmount)
{
	const EnsembleOutcome a = flyEnsembleFlight(parse("alpha0 = 20\nyaw = 30\n"), 0);
	const EnsembleOutcome b = flyEnsembleFlight(parse("alpha0 = 20\nyaw = 30\nx0 = 100\nz0 = -7\n"), 0);
	ASSERT_TRUE(a.landed && b.landed);
	EXPECT_EQ(b.x, a.x + 100.0);
	EXPECT_EQ(b.z, a.z - 7.0);
	EXPECT_EQ(b.y, a.y);
	EXPECT_EQ(b.distance, a.distance);
	EXPECT_EQ(b.kinetic_energy, a.kinetic_energy);
	EXPECT_EQ(b.flight_time, a.flight_time);
	EXPECT_GT(a.distance, 10.0);  // it flew downwind
}

TEST(EnsembleRun, RowReadBackIsTheSameOutcome)
{
	const EnsembleConfig e = parse("alpha0 = { uniform = [-90, 90] }\nwind = { normal = [20, 2] }\n");
	const EnsembleOutcome o = flyEnsembleFlight(e, 3);
	const std::string row = outcomeRow(o);
	EnsembleOutcome r;
	ASSERT_TRUE(parseOutcomeRow(row, 2, r));
	EXPECT_EQ(r.index, 3);
	EXPECT_EQ(r.inputs, o.inputs);
	EXPECT_EQ(r.flight_time, o.flight_time);
	EXPECT_EQ(r.x, o.x);
	EXPECT_EQ(r.z, o.z);
	EXPECT_EQ(r.speed, o.speed);
	EXPECT_EQ(r.kinetic_energy, o.kinetic_energy);
	EXPECT_EQ(r.momentum, o.momentum);
	EXPECT_EQ(r.flight_mode, o.flight_mode);
	EXPECT_EQ(outcomeRow(r), row);
	// a row cut anywhere before its flight mode is not a flight
	for (std::size_t n : {std::size_t(1), row.size() / 2, row.rfind(',') + 1}) EXPECT_FALSE(parseOutcomeRow(row.substr(0, n), 2, r)) << n;
	EXPECT_EQ(outcomeHeader(e), "index,alpha0,wind,flight_time,landed,x,y,z,distance,impact_speed,kinetic_energy,momentum,flight_mode");
}

}  // namespace
}  // namespace wb
