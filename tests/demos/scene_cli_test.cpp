// wb_scene run as a user would: bad input gives exit 2, one stderr line naming the option and no
// files; a short run writes the documented files with consistent contents.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "tool_runner.h"

namespace {

using namespace wb::testing_tools;
using wb::Json;

TEST(WbSceneCli, BadValuesExitTwoWithOneLineNamingTheOption)
{
	const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
		{{"--plates", "0"}, "--plates"},
		{{"--plates", "2.5"}, "--plates"},
		{{"--wind", "-3"}, "--wind"},
		{{"--wind", "nan"}, "--wind"},
		{{"--dt", "0.01"}, "--dt"},
		{{"--duration", "0"}, "--duration"},
		{{"--model", "qs9"}, "model"},
		{{"--out", "/nonexistent-wb-dir"}, "--out"},
		{{"--bogus", "1"}, "--bogus"},
	};
	for (const auto& c : cases)
	{
		TempDir dir("wb_scene_bad");
		std::vector<std::string> args = c.first;
		if (c.first[0] != "--out")
		{
			args.push_back("--out");
			args.push_back(dir.path());
		}
		const ToolRun r = runTool("wb_scene", args, dir);
		EXPECT_EQ(r.exitCode, 2) << c.first[0] << " " << c.first[1] << ": " << r.err;
		EXPECT_NE(r.err.find(c.second), std::string::npos) << r.err;
		EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
		EXPECT_TRUE(dir.entries().empty()) << "files written after bad input";
	}
}

TEST(WbSceneCli, ShortRunWritesConsistentFiles)
{
	TempDir dir("wb_scene_run");
	const ToolRun r = runTool("wb_scene", {"--plates", "3", "--duration", "1.0", "--out", dir.path()}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	std::set<std::string> names;
	for (const std::string& n : dir.entries()) names.insert(n);
	EXPECT_EQ(names, (std::set<std::string>{"scene_plate_00.csv", "scene_plate_01.csv", "scene_plate_02.csv",
	                                         "scene_impacts.csv", "scene_summary.json", "scene.png", "scene.json"}));
	// scene.json: the town's three buildings and each plate's file and size
	const Json desc = readJson(dir.file("scene.json"));
	ASSERT_EQ(desc["buildings"].size(), 3u);
	EXPECT_EQ(desc["buildings"][0]["size"][1].asNumber(), 8.0);
	ASSERT_EQ(desc["plates"].size(), 3u);
	EXPECT_EQ(desc["plates"][2]["trajectory"].asString(), "scene_plate_02.csv");
	EXPECT_EQ(desc["plates"][2]["length"].asNumber(), 1.0);
	EXPECT_EQ(desc["plates"][2]["thickness"].asNumber(), 0.0254);
	EXPECT_EQ(desc["sheets"].size(), 0u);
	const Json summary = readJson(dir.file("scene_summary.json"));
	EXPECT_EQ(summary["plates"]["count"].asNumber(), 3);
	EXPECT_EQ(summary["roof_sheets"]["count"].asNumber(), 0);
	EXPECT_TRUE(summary["config"].isNull());
	EXPECT_NE(summary["command_line"].asString().find("--plates 3"), std::string::npos);
	for (int i = 0; i < 3; ++i)
	{
		const Csv csv = readCsv(dir.file("scene_plate_0" + std::to_string(i) + ".csv"));
		EXPECT_EQ(csv.header, "t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,Fx,Fy,Fz,Mx,My,Mz");
		// rows every 5 ms from t = 0 (dt = 1 ms, every 5th step) over 1 s
		ASSERT_EQ(csv.rows.size(), 200u);
		for (std::size_t k = 0; k < csv.rows.size(); ++k)
		{
			ASSERT_EQ(csv.cellCounts[k], 20u);
			for (double v : csv.rows[k]) ASSERT_TRUE(std::isfinite(v));
			EXPECT_NEAR(csv.rows[k][0], 0.005 * k, 1e-9);
			// unit quaternion
			const auto& q = csv.rows[k];
			EXPECT_NEAR(q[4] * q[4] + q[5] * q[5] + q[6] * q[6] + q[7] * q[7], 1.0, 1e-9);
		}
		// released at rest above a roof (8 m or 6 m), 1 m clear
		EXPECT_GT(csv.rows[0][2], 6.9);
		EXPECT_NEAR(std::hypot(csv.rows[0][8], csv.rows[0][9]), 0.0, 1e-12);
		// in a 35 m/s wind the plates are blown downwind: the mean along-wind speed is positive
		EXPECT_GT(csv.rows.back()[1], csv.rows[0][1]);
	}
	const Csv imp = readCsv(dir.file("scene_impacts.csv"));
	EXPECT_EQ(imp.header, "plate,t,x,y,z,speed,kinetic_energy,momentum,hit");
	const std::string text = readText(dir.file("scene_impacts.csv"));
	for (std::size_t k = 0; k < imp.rows.size(); ++k)
	{
		const auto& row = imp.rows[k];
		EXPECT_GE(row[0], 0);
		EXPECT_LE(row[0], 2);
		EXPECT_GE(row[1], 0);
		EXPECT_LE(row[1], 1.0);
		// momentum = m |v| with the default 3 kg plate
		EXPECT_NEAR(row[7], 3.0 * row[5], 1e-9 * std::max(1.0, row[7]));
		// kinetic energy at least the translational part
		EXPECT_GE(row[6], 0.5 * 3.0 * row[5] * row[5] - 1e-9);
	}
	// every impact row ends with a hit kind
	std::size_t lines = 0, kinds = 0;
	for (std::size_t p = text.find('\n'); p != std::string::npos && p + 1 < text.size(); p = text.find('\n', p + 1))
	{
		++lines;
		const std::size_t e = text.find('\n', p + 1);
		const std::string line = text.substr(p + 1, e - p - 1);
		const std::string kind = line.substr(line.rfind(',') + 1);
		kinds += kind == "ground" || kind == "building" || kind == "plate";
	}
	EXPECT_EQ(lines, imp.rows.size());
	EXPECT_EQ(kinds, imp.rows.size());
	const std::string png = readText(dir.file("scene.png"));
	ASSERT_GT(png.size(), 33u);
	EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
	EXPECT_EQ(png.substr(12, 4), "IHDR");
	const auto be32 = [&](std::size_t at) {
		return (unsigned(std::uint8_t(png[at])) << 24) | (unsigned(std::uint8_t(png[at + 1])) << 16) |
		       (unsigned(std::uint8_t(png[at + 2])) << 8) | unsigned(std::uint8_t(png[at + 3]));
	};
	EXPECT_EQ(be32(16), 1500u);  // picture width [px]
	EXPECT_GT(be32(20), 800u);
}

}  // namespace
