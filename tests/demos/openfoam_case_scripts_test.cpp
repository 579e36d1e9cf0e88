// bench/openfoam/forced_rotation: the scripts that write and reduce the OpenFOAM forced-rotation
// reference (docs/validation/forced-rotation.md, "Method"). OpenFOAM itself is not
// needed: the tests check the case the generator writes (block structure, cell counts, the radius,
// the rotation rate) and the reduction on a synthetic force history with closed-form means.
#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tool_runner.h"

#include "windborne/coefficients.h"

#ifndef WB_SOURCE_DIR
#error "WB_SOURCE_DIR must name the source tree (tests/CMakeLists.txt)"
#endif

using namespace wb::testing_tools;

namespace {

const std::string kScripts = std::string(WB_SOURCE_DIR) + "/bench/openfoam/forced_rotation/";
constexpr double kPi = 3.14159265358979323846;

std::string caseValue(const std::string& caseTxt, const std::string& key)
{
	std::istringstream in(readText(caseTxt));
	std::string k, v;
	while (in >> k >> v)
		if (k == key)
			return v;
	return "";
}

// the (ni nj nk) cell counts of every hex line of a blockMeshDict
std::vector<std::array<long, 3>> blockCells(const std::string& text)
{
	std::vector<std::array<long, 3>> out;
	const std::regex hex(R"(hex \([0-9 ]+\) \((\d+) (\d+) (\d+)\))");
	for (auto it = std::sregex_iterator(text.begin(), text.end(), hex); it != std::sregex_iterator(); ++it)
		out.push_back({std::stol((*it)[1]), std::stol((*it)[2]), std::stol((*it)[3])});
	return out;
}

// writes postProcessing/loads/0/{force,moment}.dat as OpenFOAM v1912's forces function object does,
// loads F = q C with q = 0.5, C_D = 1 + 0.5 cos(2 w t), C_L = -0.3 + 0.4 sin(w t),
// C_M = 0.1 + 0.2 sin(w t), C_S = 0.05; steps of T/1000 from 0 to tEnd
void writeHistory(const std::string& dir, double w, double tEnd, bool withNan = false)
{
	std::filesystem::create_directories(dir + "/postProcessing/loads/0");
	std::ofstream f(dir + "/postProcessing/loads/0/force.dat"), m(dir + "/postProcessing/loads/0/moment.dat");
	f << "# Force\n# CofR : (0 0 0)\n#\n# Time\t(total_x total_y total_z)\t(pressure_x pressure_y pressure_z)\t(viscous_x viscous_y viscous_z)\n";
	m << "# Moment\n# CofR : (0 0 0)\n#\n# Time\t(total_x total_y total_z)\t(pressure_x pressure_y pressure_z)\t(viscous_x viscous_y viscous_z)\n";
	const double T = 2.0 * kPi / w, dt = T / 1000.0;
	char line[512];
	for (long i = 1; i * dt <= tEnd + 1e-12; ++i)
	{
		const double t = i * dt;
		const double cd = 1.0 + 0.5 * std::cos(2.0 * w * t), cl = -0.3 + 0.4 * std::sin(w * t);
		const double cm = withNan && i == 1500 ? std::nan("") : 0.1 + 0.2 * std::sin(w * t), cs = 0.05;
		std::snprintf(line, sizeof line, "%.15g\t(%.15g %.15g %.15g)\t(0 0 0)\t(0 0 0)\n", t, 0.5 * cd, 0.5 * cl, 0.5 * cs);
		f << line;
		std::snprintf(line, sizeof line, "%.15g\t(0 0 %.15g)\t(0 0 0)\t(0 0 0)\n", t, 0.5 * cm);
		m << line;
	}
}

}  // namespace

// The generator's mesh: an N x N inner square split on the plate's line, an O-grid of four sides
// out to the far-field radius, and (3D) three layers along the span; every count is whole and the
// outer vertices lie on the radius.
TEST(OpenFoamCaseScripts, MakeCaseWritesTheRotatingOGrid)
{
	TempDir dir("wb_of_case");
	const ToolRun r = runProgram(kScripts + "make_case.sh", {"c3", "--dim", "3", "--n", "8", "--omega-star", "0.6",
		"--radius", "6"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const std::string mesh = readText(dir.file("c3/system/blockMeshDict"));
	const auto blocks = blockCells(mesh);
	ASSERT_EQ(blocks.size(), 24u);  // 8 quads per layer, 3 layers (beyond, across and beyond the span)
	const long m = std::stol(caseValue(dir.file("c3/case.txt"), "radial_cells"));
	const long nz = std::stol(caseValue(dir.file("c3/case.txt"), "span_cells_outside"));
	EXPECT_GT(m, 8);
	EXPECT_GT(nz, 2);
	long cells = 0;
	for (const auto& b : blocks)
		cells += b[0] * b[1] * b[2];
	EXPECT_EQ(cells, (8L * 8 + 4L * 8 * m) * (8 + 2 * nz));
	// the 12 points of each of the 4 z levels: the outer six on the radius, the inner six on the square
	const std::regex vtx(R"(\n  \(([-0-9.e]+) ([-0-9.e]+) ([-0-9.e]+)\))");
	int outer = 0, inner = 0;
	for (auto it = std::sregex_iterator(mesh.begin(), mesh.end(), vtx); it != std::sregex_iterator(); ++it)
	{
		const double x = std::stod((*it)[1]), y = std::stod((*it)[2]);
		const double rad = std::hypot(x, y);
		if (std::fabs(rad - 6.0) < 1e-8)
			++outer;
		else if (std::max(std::fabs(x), std::fabs(y)) == 0.5)
			++inner;
	}
	EXPECT_EQ(outer, 24);
	EXPECT_EQ(inner, 24);
	EXPECT_NE(readText(dir.file("c3/constant/dynamicMeshDict")).find("omega 0.6;"), std::string::npos);
	// t_end: 3 rotations at omega* 0.6 (t in L/U)
	const std::string ctrl = readText(dir.file("c3/system/controlDict"));
	std::smatch em;
	ASSERT_TRUE(std::regex_search(ctrl, em, std::regex(R"(endTime ([0-9.e+]+);)")));
	EXPECT_NEAR(std::stod(em[1]), 3.0 * 2.0 * kPi / 0.6, 1e-6);
	// 2D: one layer with empty front and back
	const ToolRun r2 = runProgram(kScripts + "make_case.sh", {"c2", "--dim", "2", "--n", "12", "--omega-star", "1"}, dir);
	ASSERT_EQ(r2.exitCode, 0) << r2.err;
	const auto b2 = blockCells(readText(dir.file("c2/system/blockMeshDict")));
	ASSERT_EQ(b2.size(), 8u);
	for (const auto& b : b2)
		EXPECT_EQ(b[2], 1);
	EXPECT_NE(readText(dir.file("c2/0.orig/U")).find("frontAndBack { type empty; }"), std::string::npos);
}

TEST(OpenFoamCaseScripts, MakeCaseRefusesBadInputByName)
{
	TempDir dir("wb_of_bad");
	const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
		{{"--dim", "4", "--omega-star", "1"}, "--dim = 4 is out of range: must be 2 or 3"},
		{{"--n", "7", "--omega-star", "1"}, "--n = 7 is out of range: must be an even integer >= 4"},
		{{"--omega-star", "0"}, "--omega-star = '0' is out of range: must be in (0, 10]"},
		{{}, "--omega-star = '' is out of range"},
		{{"--omega-star", "1", "--rotations", "1"}, "--rotations = 1 is out of range: must be a whole number >= 2"},
		{{"--omega-star", "1", "--rotations", "2.5"}, "--rotations = 2.5 is out of range: must be a whole number >= 2"},
		{{"--omega-star", "1", "--radius", "2"}, "--radius = 2 is out of range: must be >= 3 (chords)"},
		{{"--omega-star", "1", "--bogus", "2"}, "unknown option '--bogus'"},
	};
	for (const auto& c : cases)
	{
		std::vector<std::string> args = {"bad"};
		args.insert(args.end(), c.first.begin(), c.first.end());
		const ToolRun r = runProgram(kScripts + "make_case.sh", args, dir);
		EXPECT_EQ(r.exitCode, 2) << c.second;
		EXPECT_NE(r.err.find(c.second), std::string::npos) << r.err;
		EXPECT_FALSE(std::filesystem::exists(dir.file("bad/system/blockMeshDict"))) << c.second;
	}
}

// The reduction on loads with closed-form answers over whole rotations after the first:
// means 1, -0.3, 0.1, 0.05; rms sqrt(1 + 0.5^2/2), sqrt(0.09 + 0.08), sqrt(0.01 + 0.02); the
// phase means of C_M are 0.1 in every bin (sin(wt) cancels between alpha and alpha + 180 deg) and
// those of C_D are 1 + 0.5 (sin 2a2 - sin 2a1) / (2 (a2 - a1)) over each 15-degree bin, to within
// the half-step lag of loads that belong to the end of their step (w dt / 2 = pi/1000 rad of a
// slope of at most 1: 3.2e-3).
TEST(OpenFoamCaseScripts, ReduceLoadsGivesTheClosedFormMeans)
{
	TempDir dir("wb_of_reduce");
	const double w = 0.5, T = 2.0 * kPi / w;
	ASSERT_EQ(runProgram(kScripts + "make_case.sh", {"c", "--dim", "3", "--n", "8", "--omega-star", "0.5"}, dir).exitCode, 0);
	writeHistory(dir.file("c"), w, 3.0 * T);
	const ToolRun r = runProgram(kScripts + "reduce_loads.sh", {"c"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const wb::Json js = readJson(dir.file("c/summary.json"));  // also: it parses
	EXPECT_NEAR(js["cycles_averaged"].asNumber(), 2.0, 1e-5);
	EXPECT_NEAR(js["cd_mean"].asNumber(), 1.0, 1e-9);
	EXPECT_NEAR(js["cl_mean"].asNumber(), -0.3, 1e-9);
	EXPECT_NEAR(js["cm_mean"].asNumber(), 0.1, 1e-9);
	EXPECT_NEAR(js["cs_mean"].asNumber(), 0.05, 1e-9);
	EXPECT_NEAR(js["cd_rms"].asNumber(), std::sqrt(1.0 + 0.125), 1e-9);
	EXPECT_NEAR(js["cl_rms"].asNumber(), std::sqrt(0.09 + 0.08), 1e-9);
	EXPECT_NEAR(js["cm_rms"].asNumber(), std::sqrt(0.01 + 0.02), 1e-9);
	EXPECT_NEAR(js["omega_star"].asNumber(), 0.5, 0.0);
	const Csv phase = readCsv(dir.file("c/phase.csv"));
	ASSERT_EQ(phase.rows.size(), 12u);
	for (int j = 0; j < 12; ++j)
	{
		const double a1 = 15.0 * j * kPi / 180.0, a2 = 15.0 * (j + 1) * kPi / 180.0;
		EXPECT_NEAR(phase.rows[j][0], 15.0 * j + 7.5, 1e-12);
		EXPECT_NEAR(phase.rows[j][1], 1.0 + 0.5 * (std::sin(2 * a2) - std::sin(2 * a1)) / (2 * (a2 - a1)), 4e-3) << j;
		EXPECT_NEAR(phase.rows[j][3], 0.1, 2e-3) << j;
	}
	EXPECT_EQ(readCsv(dir.file("c/loads.csv")).rows.size(), 3000u);
	// a history that stops before the window ends, or holds a NaN, is refused and writes nothing
	TempDir bad("wb_of_reduce_bad");
	ASSERT_EQ(runProgram(kScripts + "make_case.sh", {"s", "--dim", "2", "--n", "8", "--omega-star", "0.5"}, bad).exitCode, 0);
	writeHistory(bad.file("s"), w, 2.5 * T);
	const ToolRun rs = runProgram(kScripts + "reduce_loads.sh", {"s"}, bad);
	EXPECT_EQ(rs.exitCode, 1);
	EXPECT_NE(rs.err.find("before the window end"), std::string::npos) << rs.err;
	EXPECT_FALSE(std::filesystem::exists(bad.file("s/summary.json")));
	ASSERT_EQ(runProgram(kScripts + "make_case.sh", {"n", "--dim", "2", "--n", "8", "--omega-star", "0.5"}, bad).exitCode, 0);
	writeHistory(bad.file("n"), w, 3.0 * T, true);
	const ToolRun rn = runProgram(kScripts + "reduce_loads.sh", {"n"}, bad);
	EXPECT_EQ(rn.exitCode, 1);
	EXPECT_NE(rn.err.find("non-number"), std::string::npos) << rn.err;
	EXPECT_FALSE(std::filesystem::exists(bad.file("n/summary.json")));
}

// sweep.sh turns the reduced cases into the docs/models/static-coefficients.md table (the lift as its
// Magnus-sense magnitude), which the plugin's table reader accepts as it is.
TEST(OpenFoamCaseScripts, SweepWritesATableThePluginReads)
{
	TempDir dir("wb_of_sweep");
	// two reduced cases, as reduce_loads.sh leaves them (the sweep does not run a case it finds)
	const double w[2] = {0.4, 1.2}, cd[2] = {1.1, 1.4}, cl[2] = {-0.2, -0.7}, cm[2] = {0.03, -0.05};
	for (int k = 0; k < 2; ++k)
	{
		char name[32], text[512];
		std::snprintf(name, sizeof name, "out/w%g", w[k]);
		std::filesystem::create_directories(dir.file(name));
		std::snprintf(text, sizeof text,
		              "{\n  \"omega_star\": %g,\n  \"cd_mean\": %g,\n  \"cl_mean\": %g,\n  \"cm_mean\": %g,\n  \"cs_mean\": 0,\n"
		              "  \"cd_rms\": %g,\n  \"cl_rms\": %g,\n  \"cm_rms\": %g,\n  \"cs_rms\": 0,\n  \"cm_per_rotation\": []\n}\n",
		              w[k], cd[k], cl[k], cm[k], 2 * cd[k], 3 * std::fabs(cl[k]), 4 * std::fabs(cm[k]));
		std::ofstream(dir.file(std::string(name) + "/summary.json")) << text;
	}
	const ToolRun r = runProgram(kScripts + "sweep.sh", {"out", "--omega-list", "0.4,1.2"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const wb::RotatingCoefficients table = wb::RotatingCoefficients::fromCsv(dir.file("out/coefficients.csv"));
	ASSERT_EQ(table.rows().size(), 2u);
	for (int k = 0; k < 2; ++k)
	{
		const wb::RotatingValues v = table.at(w[k]);
		EXPECT_DOUBLE_EQ(v.cd_mean, cd[k]);
		EXPECT_DOUBLE_EQ(v.cl_mean, -cl[k]);  // Magnus-sense magnitude
		EXPECT_DOUBLE_EQ(v.cm_mean, cm[k]);
		EXPECT_DOUBLE_EQ(v.cd_rms, 2 * cd[k]);
		EXPECT_DOUBLE_EQ(v.cl_rms, 3 * std::fabs(cl[k]));
		EXPECT_DOUBLE_EQ(v.cm_rms, 4 * std::fabs(cm[k]));
	}
	EXPECT_EQ(readCsv(dir.file("out/sweep_signed.csv")).rows[1][2], -0.7);
	const ToolRun none = runProgram(kScripts + "sweep.sh", {"out2"}, dir);
	EXPECT_EQ(none.exitCode, 2);
	EXPECT_NE(none.err.find("--omega-list is required"), std::string::npos) << none.err;
}
