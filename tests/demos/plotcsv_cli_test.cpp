// wb_plotcsv, run as a user would: the PNG of good input, exit status 2 and one line for bad input.
#include "tool_runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

using wb::testing_tools::readText;
using wb::testing_tools::runTool;
using wb::testing_tools::TempDir;

namespace {

void writeText(const std::string& path, const std::string& text)
{
	std::ofstream(path, std::ios::binary) << text;
}

}  // namespace

TEST(PlotCsvCli, WritesAPngOfTheSeries)
{
	TempDir dir("wb_plotcsv_ok");
	writeText(dir.file("a.csv"), "# a comment\nt,y,z\n0,1,2\n1,nan,3\n2,3,\n");
	const auto r = runTool("wb_plotcsv", {"--out", dir.file("p.png"), "--series", dir.file("a.csv") + ":t:y",
		"--series", dir.file("a.csv") + ":t:z:zed:points", "--width", "300", "--height", "200", "--legend", "br"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const std::string png = readText(dir.file("p.png"));
	ASSERT_GT(png.size(), 24u);
	EXPECT_EQ(png.substr(1, 3), "PNG");
	// IHDR width and height, big-endian at bytes 16..23
	auto be32 = [&png](std::size_t at) {
		return (unsigned(static_cast<unsigned char>(png[at])) << 24) | (unsigned(static_cast<unsigned char>(png[at + 1])) << 16) |
		       (unsigned(static_cast<unsigned char>(png[at + 2])) << 8) | unsigned(static_cast<unsigned char>(png[at + 3]));
	};
	EXPECT_EQ(be32(16), 300u);
	EXPECT_EQ(be32(20), 200u);
}

TEST(PlotCsvCli, BadInputExitsTwoWithOneLineAndWritesNothing)
{
	TempDir dir("wb_plotcsv_bad");
	writeText(dir.file("a.csv"), "t,y\n0,1\n1,x\n");
	writeText(dir.file("b.csv"), "t,y\n0,1\n");
	const struct
	{
		std::vector<std::string> args;
		std::string message;
	} cases[] = {
	    {{"--series", dir.file("b.csv") + ":t:y"}, "--out FILE.png is required"},
	    {{"--out", dir.file("p.png")}, "at least one --series is required"},
	    {{"--out", dir.file("p.png"), "--series", dir.file("a.csv") + ":t:y"}, "row 2 = 'x' is not a number"},
	    {{"--out", dir.file("p.png"), "--series", dir.file("b.csv") + ":t:q"}, "--series column 'q' is not in"},
	    {{"--out", dir.file("p.png"), "--series", dir.file("none.csv") + ":t:y"}, "cannot be read"},
	    {{"--out", dir.file("p.png"), "--series", dir.file("b.csv") + ":t"}, "must be CSV:XCOL:YCOL[:LABEL[:STYLE]]"},
	    {{"--out", dir.file("p.png"), "--series", dir.file("b.csv") + ":t:y", "--width", "100"},
	     "--width = 100 is out of range: must be in [200, 4000]"},
	    {{"--out", dir.file("p.png"), "--series", dir.file("b.csv") + ":t:y", "--ymax", "nan"},
	     "--ymax = 'nan' is not a finite number"},
	    {{"--out", dir.file("p.png"), "--series", dir.file("b.csv") + ":t:y", "--legend", "up"},
	     "--legend = 'up' is not accepted: must be one of tl, tr, bl, br, none"},
	    {{"--out", dir.file("p.png"), "--colour", "red"}, "unknown option --colour: known options are"},
	};
	for (const auto& c : cases)
	{
		const auto r = runTool("wb_plotcsv", c.args, dir);
		EXPECT_EQ(r.exitCode, 2) << c.message;
		EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
		EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // one line
	}
	EXPECT_FALSE(std::filesystem::exists(dir.file("p.png")));
}
