// Tests of wb_ensemble, run as a user would: an ensemble of fixed values is wb_flight's flight bit
// for bit; the rows do not depend on the thread count; a resumed run keeps the finished flights
// and ends with the rows of an uninterrupted one; the summary and the impact-density grid agree
// with the rows; bad input exits 2 with one line naming the key and writes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tool_runner.h"

namespace wb {
namespace {

using testing_tools::Csv;
using testing_tools::readCsv;
using testing_tools::readJson;
using testing_tools::readText;
using testing_tools::runTool;
using testing_tools::TempDir;

void writeText(const std::string& path, const std::string& text)
{
	std::ofstream out(path, std::ios::binary);
	out << text;
}

// the reference plate, all orientations, wind 20 +- 2 m/s
const char* const kConfig = "model = \"qs3d\"\n"
                            "alpha0 = { uniform = [-180, 180] }\n"
                            "yaw = { uniform = [-180, 180] }\n"
                            "wind = { normal = [20, 2] }\n"
                            "seed = 5\n";

std::size_t column(const Csv& csv, const std::string& name)
{
	std::size_t k = 0, start = 0;
	while (true) {
		const std::size_t c = csv.header.find(',', start);
		if (csv.header.substr(start, c == std::string::npos ? std::string::npos : c - start) == name) return k;
		if (c == std::string::npos) break;
		start = c + 1;
		++k;
	}
	ADD_FAILURE() << "no column " << name << " in " << csv.header;
	return 0;
}

TEST(Ensemble, AllFixedEnsembleIsWbFlightsFlightBitForBit)
{
	TempDir dir("wb_ensemble_fixed");
	writeText(dir.file("fixed.toml"), "model = \"qs3d\"\nalpha0 = 30\nyaw = 20\nwind = 18\nmass = 2.5\n");
	const auto e = runTool("wb_ensemble", {"--config", "fixed.toml", "--flights", "1", "--out", "ens"}, dir);
	ASSERT_EQ(e.exitCode, 0) << e.err;
	const auto f = runTool("wb_flight", {"--model", "qs3d", "--alpha0", "30", "--yaw", "20", "--wind", "18", "--mass", "2.5"}, dir);
	ASSERT_EQ(f.exitCode, 0) << f.err;
	const Csv csv = readCsv(dir.file("ens/flights.csv"));
	ASSERT_EQ(csv.rows.size(), 1u);
	EXPECT_EQ(csv.header, "index,flight_time,landed,x,y,z,distance,impact_speed,kinetic_energy,momentum,flight_mode");
	const Json s = readJson(dir.file("summary.json"));
	ASSERT_TRUE(s["landed"].asBool());
	const std::vector<double>& r = csv.rows[0];
	EXPECT_EQ(r[column(csv, "flight_time")], s["flight_time"].asNumber());
	EXPECT_EQ(r[column(csv, "landed")], 1.0);
	EXPECT_EQ(r[column(csv, "x")], s["impact"]["x"].asNumber());
	EXPECT_EQ(r[column(csv, "y")], s["impact"]["y"].asNumber());
	EXPECT_EQ(r[column(csv, "z")], s["impact"]["z"].asNumber());
	EXPECT_EQ(r[column(csv, "impact_speed")], s["impact"]["speed"].asNumber());
	EXPECT_EQ(r[column(csv, "kinetic_energy")], s["impact"]["kinetic_energy"].asNumber());
	EXPECT_EQ(r[column(csv, "momentum")], s["impact"]["momentum"].asNumber());
	const std::string text = readText(dir.file("ens/flights.csv"));
	EXPECT_NE(text.find("," + s["flight_mode"].asString() + "\n"), std::string::npos);
}

TEST(Ensemble, RowsAreTheSameForOneAndTwoThreads)
{
	TempDir dir("wb_ensemble_threads");
	writeText(dir.file("e.toml"), kConfig);
	ASSERT_EQ(runTool("wb_ensemble", {"--config", "e.toml", "--flights", "24", "--threads", "1", "--out", "one"}, dir).exitCode, 0);
	ASSERT_EQ(runTool("wb_ensemble", {"--config", "e.toml", "--flights", "24", "--threads", "2", "--out", "two"}, dir).exitCode, 0);
	const std::string one = readText(dir.file("one/flights.csv"));
	EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 25);
	EXPECT_EQ(one, readText(dir.file("two/flights.csv")));
}

TEST(Ensemble, ResumedRunKeepsFinishedFlightsAndEndsWithTheUninterruptedRows)
{
	TempDir dir("wb_ensemble_resume");
	writeText(dir.file("e.toml"), kConfig);
	ASSERT_EQ(runTool("wb_ensemble", {"--config", "e.toml", "--flights", "20", "--out", "full"}, dir).exitCode, 0);
	ASSERT_EQ(runTool("wb_ensemble", {"--config", "e.toml", "--flights", "20", "--out", "cut"}, dir).exitCode, 0);
	// an interrupted run: the header, 8 finished flights and half a line; no outputs yet
	const std::string records = readText(dir.file("cut/flights.records"));
	std::size_t end = 0;
	for (int line = 0; line < 9; ++line) end = records.find('\n', end) + 1;
	const std::string partial = records.substr(end, 17);
	ASSERT_EQ(partial.find('\n'), std::string::npos);
	writeText(dir.file("cut/flights.records"), records.substr(0, end) + partial);
	for (const char* f : {"flights.csv", "ensemble_summary.json", "impact_density.csv", "footprint.png"})
		std::filesystem::remove(dir.file(std::string("cut/") + f));
	const auto r = runTool("wb_ensemble", {"--config", "e.toml", "--flights", "20", "--out", "cut"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	EXPECT_EQ(readText(dir.file("cut/flights.csv")), readText(dir.file("full/flights.csv")));
	EXPECT_EQ(readJson(dir.file("cut/ensemble_summary.json"))["kept_from_records"].asNumber(), 8.0);
	// every flight once in the records: 8 kept and 12 flown again
	const std::string again = readText(dir.file("cut/flights.records"));
	EXPECT_EQ(std::count(again.begin(), again.end(), '\n'), 21);
}

TEST(Ensemble, RecordsOfAnotherSeedAreRefused)
{
	TempDir dir("wb_ensemble_other");
	writeText(dir.file("e.toml"), kConfig);
	ASSERT_EQ(runTool("wb_ensemble", {"--config", "e.toml", "--flights", "4", "--out", "ens"}, dir).exitCode, 0);
	const std::string before = readText(dir.file("ens/flights.csv"));
	const auto r = runTool("wb_ensemble", {"--config", "e.toml", "--flights", "4", "--seed", "6", "--out", "ens"}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--out = 'ens' holds flights.records of another ensemble"), std::string::npos) << r.err;
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
	EXPECT_EQ(readText(dir.file("ens/flights.csv")), before);
}

TEST(Ensemble, SummaryAndImpactGridAgreeWithTheRows)
{
	TempDir dir("wb_ensemble_summary");
	writeText(dir.file("e.toml"), kConfig);
	ASSERT_EQ(runTool("wb_ensemble", {"--config", "e.toml", "--flights", "30", "--cell", "5", "--energy-threshold", "700", "--out", "ens"},
	                  dir).exitCode,
	          0);
	const Csv csv = readCsv(dir.file("ens/flights.csv"));
	ASSERT_EQ(csv.rows.size(), 30u);
	std::vector<double> d, alpha, wind;
	long above = 0;
	for (const auto& r : csv.rows) {
		EXPECT_EQ(r[column(csv, "landed")], 1.0);
		d.push_back(r[column(csv, "distance")]);
		alpha.push_back(r[column(csv, "alpha0")]);
		wind.push_back(r[column(csv, "wind")]);
		above += r[column(csv, "kinetic_energy")] > 700 ? 1 : 0;
		EXPECT_NEAR(r[column(csv, "distance")], std::hypot(r[column(csv, "x")], r[column(csv, "z")]), 1e-12);
	}
	std::sort(d.begin(), d.end());
	const Json s = readJson(dir.file("ens/ensemble_summary.json"));
	EXPECT_EQ(s["flights"].asNumber(), 30.0);
	EXPECT_EQ(s["landed"].asNumber(), 30.0);
	// type-7 median of 30 values: the mean of the 15th and 16th
	EXPECT_NEAR(s["statistics"]["distance"]["q50"].asNumber(), 0.5 * (d[14] + d[15]), 1e-12);
	EXPECT_EQ(s["statistics"]["distance"]["max"].asNumber(), d.back());
	for (double a : alpha) EXPECT_LE(std::fabs(a), 180.0);
	for (double w : wind) EXPECT_LE(std::fabs(w - 20.0), 8.58 * 2.0);
	// P_0(0) = the landed fraction
	EXPECT_EQ(s["exceedance"][0]["distance"].asNumber(), 0.0);
	EXPECT_EQ(s["exceedance"][0]["probability"][0].asNumber(), 1.0);
	// the grid's landings add up to the flights, per m^2 times the cell area to the counts
	const Csv grid = readCsv(dir.file("ens/impact_density.csv"));
	double n = 0, a = 0;
	for (const auto& r : grid.rows) {
		EXPECT_EQ(r[1] - r[0], 5.0);
		EXPECT_NEAR(r[5] * 25.0, r[4], 1e-12);
		n += r[4];
		a += r[6];
	}
	EXPECT_EQ(n, 30.0);
	EXPECT_EQ(a, double(above));
	EXPECT_EQ(s["impact_density"]["landings_above"].asNumber(), double(above));
}

TEST(Ensemble, BadInputExitsTwoWithOneLineNamingTheKeyAndWritesNothing)
{
	struct Case {
		std::string config, message;
	};
	const std::vector<Case> cases = {
		{"mass = { normal = [3, 1] }\n", "mass = {normal = [3, 1]} reaches -5.57"},
		{"mass = -1\n", "mass = -1 kg is out of range: must be > 0 kg"},
		{"alpha0 = { uniform = [90, -90] }\n", "lo = 90 is out of range: must be <= hi = -90"},
		{"wind = { normal = [20, -2] }\n", "sd = -2 is out of range: must be >= 0"},
		{"mass = { lognormal = [1, -0.3] }\n", "sigma = -0.3 is out of range"},
		{"model = { choice = [] }\n", "the list is out of range: must hold at least one value"},
		{"alpha00 = 3\n", "unknown key 'alpha00'"},
		{"every = 10\n", "unknown key 'every'"},
		{"density = 100\nmass = 3\n", "density and mass are both given"},
		{"yaw = { uniform = [-200, 0] }\n", "yaw = {uniform = [-200, 0]} reaches -200 deg, out of range: must be in [-180, 180] deg"},
		{"model = \"qs2\"\nyaw = { uniform = [-10, 10] }\n", "flight 0 (seed 1)"},
	};
	for (const Case& c : cases) {
		TempDir dir("wb_ensemble_bad");
		writeText(dir.file("bad.toml"), c.config);
		const auto r = runTool("wb_ensemble", {"--config", "bad.toml", "--flights", "3", "--out", "ens"}, dir);
		EXPECT_EQ(r.exitCode, 2) << c.config;
		EXPECT_NE(r.err.find(c.message), std::string::npos) << c.config << " -> " << r.err;
		EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
		EXPECT_FALSE(std::filesystem::exists(dir.file("ens"))) << c.config;
	}
}

TEST(Ensemble, VersionSaysWhetherMpiIsBuilt)
{
	TempDir dir("wb_ensemble_version");
	const auto r = runTool("wb_ensemble", {"--version"}, dir);
	EXPECT_EQ(r.exitCode, 0);
	EXPECT_NE(r.out.find("MPI: "), std::string::npos) << r.out;
}

}  // namespace
}  // namespace wb
