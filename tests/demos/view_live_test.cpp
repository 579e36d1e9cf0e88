// wb_view running a scene file live, headless with no display: its frame at a time equals the
// replay of wb_scene's output folder for the same file at the same time, and bad scene files are
// refused (exit 2, one line, no output folder).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "png_decode.h"
#include "scene_config.h"
#include "tool_runner.h"
#include "view_live.h"

namespace wb {
namespace {

using testing_tools::decodePng;
using testing_tools::DecodedPng;
using testing_tools::readText;
using testing_tools::runTool;
using testing_tools::TempDir;
using testing_tools::ToolRun;

// one building, two plates 1 m above its roof, power-law wind 35 m/s at 10 m, 0.6 s
const char* const kScene = R"(duration = 0.6
dt = 0.001
model = "qs3d"

[wind]
profile = "power"
speed = 35.0
reference_height = 10.0
exponent = 0.14

[output]
record_interval = 0.005

[[building]]
center = [0, 4, 0]
size = [10, 8, 10]

[[plate]]
position = [-3, 9, -3]
pitch = 10
roll = 0
yaw = 0

[[plate]]
position = [2, 9, 2]
pitch = -20
roll = 15
yaw = 30
)";

void writeText(const std::string& path, const std::string& text)
{
	std::ofstream(path, std::ios::binary) << text;
}

int largestChannelDifference(const DecodedPng& a, const DecodedPng& b, long& pixelsDiffering)
{
	int worst = 0;
	pixelsDiffering = 0;
	for (std::size_t k = 0; k < a.pixels.size(); ++k)
	{
		const int d = std::max({std::abs(int(a.pixels[k].r) - int(b.pixels[k].r)), std::abs(int(a.pixels[k].g) - int(b.pixels[k].g)),
		                        std::abs(int(a.pixels[k].b) - int(b.pixels[k].b))});
		worst = std::max(worst, d);
		pixelsDiffering += d > 0;
	}
	return worst;
}

TEST(ViewLiveScene, RowsAreTheSceneRecordedRowsThenTheBulletStateNow)
{
	TempDir dir("view_live");
	writeText(dir.file("scene.toml"), kScene);
	LiveScene live(dir.file("scene.toml"));
	ASSERT_EQ(live.replay().bodies.size(), 2u);
	EXPECT_EQ(live.replay().t_end, 0.6);
	EXPECT_DOUBLE_EQ(live.recordInterval(), 0.005);
	live.advanceTo(0.1);
	live.advanceTo(0.303);  // between two recorded rows
	live.advanceTo(0.2);    // never backwards
	EXPECT_NEAR(live.time(), 0.303, 1e-12);

	// the same scene stepped on its own
	Scene scene(readSceneConfig(dir.file("scene.toml")).def);
	scene.runUntil(0.303);
	for (int i = 0; i < 2; ++i)
	{
		const std::vector<FlightRow>& rows = live.replay().bodies[std::size_t(i)].rows;
		const std::vector<TrajectoryRow>& recorded = scene.trajectory(i);
		ASSERT_EQ(rows.size(), recorded.size() + 1) << i;
		for (std::size_t k = 0; k < recorded.size(); ++k)
		{
			EXPECT_EQ(rows[k].t, recorded[k].t);
			EXPECT_EQ(rows[k].x_WP, recorded[k].x_WP) << i << " row " << k;
			EXPECT_EQ(rows[k].q_WP, recorded[k].q_WP) << i << " row " << k;
		}
		const btTransform& X = scene.plate(i).body()->getCenterOfMassTransform();
		EXPECT_EQ(rows.back().t, scene.time());
		EXPECT_EQ(rows.back().x_WP, X.getOrigin());
		EXPECT_GT((rows.back().x_WP - rows.front().x_WP).length(), 0.1);  // it has flown
	}
}

TEST(ViewLiveScene, StopsAtTheFileDuration)
{
	TempDir dir("view_live");
	writeText(dir.file("scene.toml"), kScene);
	LiveScene live(dir.file("scene.toml"));
	live.advanceTo(5.0);
	EXPECT_NEAR(live.time(), 0.6, 1e-12);
}

class ViewLive : public ::testing::Test
{
protected:
	void SetUp() override { unsetenv("DISPLAY"); }
};

TEST_F(ViewLive, LiveFrameEqualsReplayOfSceneOutputAtTheSameTime)
{
	TempDir dir("view_live");
	writeText(dir.file("scene.toml"), kScene);
	// live: frames at t = 0, 0.2, 0.4, 0.6 s
	ToolRun r = runTool("wb_view", {"scene.toml", "--headless", "--out", "live", "--frames", "4", "--fps", "5", "--width", "320",
	                                "--height", "200"},
	                    dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	// recorded: rows every 5 ms up to 0.6 s (the row of a step is the state at its start), replayed at its last row
	std::filesystem::create_directory(dir.file("out"));
	r = runTool("wb_scene", {"--config", "scene.toml", "--duration", "0.605", "--out", "out"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	r = runTool("wb_view", {"out", "--headless", "--out", "replay", "--frames", "1", "--width", "320", "--height", "200"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;

	const DecodedPng live = decodePng(readText(dir.file("live/frame_0003.png")));
	const DecodedPng replay = decodePng(readText(dir.file("replay/frame_0000.png")));
	ASSERT_EQ(live.width, replay.width);
	ASSERT_EQ(live.height, replay.height);
	long differing = 0;
	EXPECT_LE(largestChannelDifference(live, replay, differing), 1) << differing << " pixels differ";

	// the frames are not all alike: the plates fly between t = 0 and 0.6 s
	const DecodedPng first = decodePng(readText(dir.file("live/frame_0000.png")));
	largestChannelDifference(first, live, differing);
	EXPECT_GT(differing, 200);
	EXPECT_TRUE(std::filesystem::exists(dir.file("live/animation.png")));
	EXPECT_FALSE(std::filesystem::exists(dir.file("live/frame_0004.png")));
}

TEST_F(ViewLive, BadSceneFileExitsTwoWithOneLineAndNoFolder)
{
	TempDir dir("view_live");
	writeText(dir.file("scene.toml"), kScene);
	writeText(dir.file("typo.toml"), std::string(kScene) + "\n[wnd]\nspeed = 3\n");
	std::string badDt = kScene;
	badDt.replace(badDt.find("dt = 0.001"), 10, "dt = -1");
	writeText(dir.file("dt.toml"), badDt);
	const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
	    {{"typo.toml", "--headless", "--out", "v"}, "wnd"},
	    {{"dt.toml", "--headless", "--out", "v"}, "dt"},
	    {{"missing.toml", "--headless", "--out", "v"}, "missing.toml"},
	    {{"scene.toml", "--headless", "--out", "v", "--frames", "20", "--fps", "10"}, "--frames"},  // 1.9 s > 0.6 s
	};
	for (const auto& c : cases)
	{
		const ToolRun r = runTool("wb_view", c.first, dir);
		EXPECT_EQ(r.exitCode, 2) << c.second << ": " << r.err;
		EXPECT_NE(r.err.find(c.second), std::string::npos) << r.err;
		EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
		EXPECT_FALSE(std::filesystem::exists(dir.file("v"))) << c.second;
	}
}

}  // namespace
}  // namespace wb
