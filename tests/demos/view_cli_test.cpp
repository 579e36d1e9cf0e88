// wb_view run as a user would, with no display: headless frames of a wb_scene folder and of a
// wb_flight CSV, and the refusals (exit 2, one line, no output folder).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "tool_runner.h"

namespace wb {
namespace {

using testing_tools::readText;
using testing_tools::runTool;
using testing_tools::TempDir;
using testing_tools::ToolRun;

// width and height from a PNG's IHDR
std::pair<unsigned, unsigned> pngSize(const std::string& png)
{
	auto be32 = [&](std::size_t at) {
		unsigned v = 0;
		for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(png[at + k]);
		return v;
	};
	EXPECT_EQ(png.substr(12, 4), "IHDR");
	return {be32(16), be32(20)};
}

class ViewCli : public ::testing::Test
{
protected:
	void SetUp() override { unsetenv("DISPLAY"); }
};

TEST_F(ViewCli, HeadlessSceneFolderGivesFramesAndAnimationOfTheRequestedSize)
{
	TempDir dir("view_cli");
	std::filesystem::create_directory(dir.file("scene"));
	ToolRun r = runTool("wb_scene", {"--plates", "2", "--duration", "1", "--out", "scene"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	r = runTool("wb_view", {"scene", "--headless", "--out", "frames", "--frames", "3", "--width", "320", "--height", "200"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	for (const char* f : {"frame_0000.png", "frame_0001.png", "frame_0002.png"})
	{
		const auto size = pngSize(readText(dir.file(std::string("frames/") + f)));
		EXPECT_EQ(size.first, 320u) << f;
		EXPECT_EQ(size.second, 200u) << f;
	}
	EXPECT_FALSE(std::filesystem::exists(dir.file("frames/frame_0003.png")));
	const std::string apng = readText(dir.file("frames/animation.png"));
	EXPECT_EQ(pngSize(apng).first, 160u);  // the animation is at half size
	EXPECT_NE(apng.find("acTL"), std::string::npos);
}

TEST_F(ViewCli, HeadlessFlightCsvGivesOneFrame)
{
	TempDir dir("view_cli");
	ToolRun r = runTool("wb_flight", {"--duration", "0.5"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	r = runTool("wb_view", {"traj.csv", "--headless", "--out", "v", "--frames", "1", "--width", "64", "--height", "48"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	EXPECT_EQ(pngSize(readText(dir.file("v/frame_0000.png"))).first, 64u);
}

TEST_F(ViewCli, BadInputExitsTwoWithOneLineAndNoFolder)
{
	TempDir dir("view_cli");
	ToolRun r = runTool("wb_flight", {"--duration", "0.2"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
	    {{"traj.csv", "--headless", "--out", "v", "--frames", "0"}, "--frames"},
	    {{"traj.csv", "--headless"}, "--out"},
	    {{"missing.csv", "--headless", "--out", "v"}, "missing.csv"},
	    {{"traj.csv", "--headless", "--out", "v", "--plate", "1,1,0"}, "--plate"},
	    {{"summary.json", "--headless", "--out", "v"}, "summary.json"},
	    {{"traj.csv"}, "--headless"},  // no display: the window cannot open
	};
	for (const auto& c : cases)
	{
		r = runTool("wb_view", c.first, dir);
		EXPECT_EQ(r.exitCode, 2) << c.second << ": " << r.err;
		EXPECT_NE(r.err.find(c.second), std::string::npos) << r.err;
		EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
		EXPECT_FALSE(std::filesystem::exists(dir.file("v"))) << c.second;
	}
}

}  // namespace
}  // namespace wb
