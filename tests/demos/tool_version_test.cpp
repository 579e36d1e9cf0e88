// Every tool answers --version with one line "<tool> <version>", the same build version for all,
// writes nothing; wb_fluid's summary records that version and the command line.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "json.h"
#include "tool_runner.h"

namespace wb {
namespace {

using testing_tools::readJson;
using testing_tools::runTool;
using testing_tools::TempDir;
using testing_tools::ToolRun;

// the version a tool prints, "" (with a test failure) if the line is not "<tool> <version>\n"
std::string versionOf(const std::string& tool, const TempDir& dir)
{
	const ToolRun v = runTool(tool, {"--version"}, dir);
	EXPECT_EQ(v.exitCode, 0) << tool << ": " << v.err;
	EXPECT_EQ(v.err, "") << tool;
	const std::string head = tool + " ";
	if (std::count(v.out.begin(), v.out.end(), '\n') != 1 || v.out.rfind(head, 0) != 0 || v.out.back() != '\n')
	{
		ADD_FAILURE() << tool << " --version printed '" << v.out << "'";
		return "";
	}
	return v.out.substr(head.size(), v.out.size() - head.size() - 1);
}

TEST(ToolVersion, EveryToolPrintsTheSameBuildVersionAndWritesNothing)
{
	TempDir dir("wb_tool_version");
	const std::string flight = versionOf("wb_flight", dir);
	ASSERT_FALSE(flight.empty());
	EXPECT_EQ(flight.find(' '), std::string::npos) << flight;
	for (const char* tool : {"wb_fluid", "wb_plotcsv", "wb_scene", "wb_seedfigs", "wb_sweep"})
		EXPECT_EQ(versionOf(tool, dir), flight) << tool;
	EXPECT_TRUE(dir.entries().empty());
}

TEST(ToolVersion, FluidSummaryRecordsTheVersionAndTheCommandLine)
{
	TempDir dir("wb_fluid_version");
	const std::string version = versionOf("wb_fluid", dir);
	const ToolRun r = runTool("wb_fluid", {"taylor-green", "--n", "8", "--steps", "2", "--threads", "1", "--out", "out dir"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const Json s = readJson(dir.file("out dir/summary.json"));
	EXPECT_EQ(s["version"].asString(), version);
	EXPECT_EQ(s["command_line"].asString(),
	          std::string(WB_BIN_DIR) + "/wb_fluid taylor-green --n 8 --steps 2 --threads 1 --out 'out dir'");
}

}  // namespace
}  // namespace wb
