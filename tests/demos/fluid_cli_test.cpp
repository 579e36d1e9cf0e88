// wb_fluid, run as a user would: summary.json figures, case files, and input errors.
#include "tool_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using wb::testing_tools::readCsv;
using wb::testing_tools::readText;
using wb::testing_tools::runTool;
using wb::testing_tools::TempDir;

namespace {

// the number after "key": in a flat JSON object (NaN when absent)
double jsonNumber(const std::string& json, const std::string& key)
{
	const std::size_t at = json.find("\"" + key + "\":");
	if (at == std::string::npos)
		return std::nan("");
	return std::strtod(json.c_str() + at + key.size() + 3, nullptr);
}

// the numbers of the array after "key": [ ... ] in a JSON object (elements one a line or not) (empty when absent; a
// test failure when an entry is not a number)
std::vector<double> jsonArray(const std::string& json, const std::string& key)
{
	std::vector<double> out;
	const std::size_t at = json.find("\"" + key + "\": [");
	if (at == std::string::npos)
		return out;
	const char* p = json.c_str() + json.find('[', at) + 1;
	while (std::isspace(static_cast<unsigned char>(*p)))
		++p;
	while (*p != ']')
	{
		char* end = nullptr;
		const double v = std::strtod(p, &end);
		if (end == p)
		{
			ADD_FAILURE() << "\"" << key << "\" holds a non-number at: " << std::string(p).substr(0, 20);
			break;
		}
		out.push_back(v);
		p = end;
		while (*p == ',' || std::isspace(static_cast<unsigned char>(*p)))
			++p;
	}
	return out;
}

// the figures of a 3D forced-rotation run the acceptance tests read
struct Rotation3dFigures
{
	double cd = 0.0, cl = 0.0, cm = 0.0, csRms = 0.0, cells = 0.0;
};

// a followed by b (command lines: the common options, then a run's own)
std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b)
{
	a.insert(a.end(), b.begin(), b.end());
	return a;
}

// the small rotating-plate run of the strip tests (add --dim and the span options): L/8 in a
// 5 L x 4 L box, omega* 0.8, K steps of 0.01 L/U, measured from t = 0
std::vector<std::string> smallRotation(const std::string& steps)
{
	return {"forced-rotation", "--n", "8", "--upstream", "2", "--length", "5", "--height", "4", "--omega-star", "0.8",
		"--retraction", "0.3", "--steps", steps, "--dt", "0.01", "--transient", "0", "--threads", "1", "--fft", "estimate"};
}

}  // namespace

TEST(FluidCli, TaylorGreen2dSummary)
{
	TempDir dir("wb_fluid_tg");
	const auto r = runTool("wb_fluid", {"taylor-green", "--n", "16", "--threads", "1", "--out", dir.file("out")}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const std::string js = readText(dir.file("out/summary.json"));
	EXPECT_EQ(jsonNumber(js, "cells"), 256.0);
	EXPECT_GT(jsonNumber(js, "steps"), 5.0);
	EXPECT_EQ(jsonNumber(js, "threads"), 1.0);
	EXPECT_GT(jsonNumber(js, "wall_seconds"), 0.0);
	EXPECT_NEAR(jsonNumber(js, "ns_per_cell_step"),
		1e9 * jsonNumber(js, "wall_seconds") / (256.0 * jsonNumber(js, "steps")), 1e-6 * jsonNumber(js, "ns_per_cell_step"));
	// 2nd-order error at 16^2 (TGV, t = 1, Re 100): 1.3e-4 measured in tests/fluid
	EXPECT_LT(jsonNumber(js, "error_l2"), 5e-4);
	EXPECT_GT(jsonNumber(js, "error_l2"), 0.0);
	EXPECT_NE(js.find("\"case\": \"taylor-green\""), std::string::npos);
	EXPECT_NE(js.find("\"advection\": \"central\""), std::string::npos) << js;  // the solver's default
	EXPECT_NE(js.find("\"command_line\": \"" + std::string(WB_BIN_DIR) + "/wb_fluid taylor-green --n 16"), std::string::npos) << js;
	EXPECT_NE(js.find("\"version\": \""), std::string::npos) << js;
}

TEST(FluidCli, TaylorGreen3dEnergyHistory)
{
	TempDir dir("wb_fluid_tg3");
	const auto r = runTool("wb_fluid", {"taylor-green", "--dim", "3", "--n", "8", "--steps", "3", "--out", dir.path()}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const auto csv = readCsv(dir.file("energy.csv"));
	EXPECT_EQ(csv.header, "t,kinetic_energy,dissipation_dEdt,dissipation_viscous");
	ASSERT_EQ(csv.rows.size(), 4u);
	EXPECT_NEAR(csv.rows[0][1], 0.125, 1e-12);  // E0 = 1/8 for the 3D TGV
	EXPECT_LT(csv.rows[3][1], csv.rows[0][1]);
	const std::string js = readText(dir.file("summary.json"));
	EXPECT_GT(jsonNumber(js, "peak_dissipation"), 0.0);
	EXPECT_EQ(jsonNumber(js, "steps"), 3.0);
}

TEST(FluidCli, CavityCentrelines)
{
	TempDir dir("wb_fluid_cav");
	const auto r = runTool("wb_fluid", {"cavity", "--n", "16", "--steps", "20", "--out", dir.path()}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const auto u = readCsv(dir.file("u_centerline.csv"));
	const auto v = readCsv(dir.file("v_centerline.csv"));
	EXPECT_EQ(u.header, "y,u");
	EXPECT_EQ(v.header, "x,v");
	ASSERT_EQ(u.rows.size(), 18u);
	ASSERT_EQ(v.rows.size(), 18u);
	EXPECT_EQ(u.rows.back()[0], 1.0);
	EXPECT_EQ(u.rows.back()[1], 1.0);  // the lid
	EXPECT_EQ(u.rows.front()[1], 0.0);
	EXPECT_GT(u.rows[16][1], 0.0);  // dragged by the lid
	const std::string js = readText(dir.file("summary.json"));
	EXPECT_EQ(jsonNumber(js, "steps"), 20.0);
	EXPECT_GT(jsonNumber(js, "ghia_max_du"), 0.0);
}

TEST(FluidCli, BadInputIsAClearError)
{
	TempDir dir("wb_fluid_bad");
	auto r = runTool("wb_fluid", {"cavity", "--n", "1", "--out", dir.path()}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--n = 1 is out of range: must be in [2, 100000]"), std::string::npos) << r.err;
	r = runTool("wb_fluid", {"no-such-case", "--out", dir.path()}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("unknown case 'no-such-case'"), std::string::npos) << r.err;
	r = runTool("wb_fluid", {"cavity", "--n", "8"}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--out DIR is required"), std::string::npos) << r.err;
	r = runTool("wb_fluid", {"taylor-green", "--dim", "4", "--out", dir.path()}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--dim = 4 is out of range"), std::string::npos) << r.err;
	r = runTool("wb_fluid", {"cavity", "--n", "16", "--dt", "1", "--steps", "2", "--out", dir.path()}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("dt = 1 s is above the stability limit"), std::string::npos) << r.err;
	// a sweep with no rate in its list, or a bad entry, runs nothing
	r = runTool("wb_fluid", {"forced-rotation", "--sweep", "1", "--omega-list", "", "--out", dir.path()}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--omega-list = '' is out of range: must list at least one rate > 0"), std::string::npos) << r.err;
	r = runTool("wb_fluid", {"forced-rotation", "--sweep", "1", "--omega-list", "0.4,x", "--out", dir.path()}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--omega-list entry 'x' is out of range: must be a number > 0"), std::string::npos) << r.err;
	EXPECT_TRUE(dir.entries().empty() || readText(dir.file("summary.json")).empty());
}

// every case is a subcommand: an option it does not take is refused before anything runs or is
// created, and --help prints the case's own options without running it
TEST(FluidCli, MisspeltOptionIsRefusedBeforeAnythingRuns)
{
	TempDir dir("wb_fluid_misspelt");
	auto r = runTool("wb_fluid", {"taylor-green", "--omgea-star", "0.4", "--out", dir.file("out")}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("unknown option --omgea-star: known options are --n, --re, --dt, --steps, --threads, --out, --dim"),
		std::string::npos) << r.err;
	EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
	// an option of another case is unknown here too
	r = runTool("wb_fluid", {"cavity", "--omega-star", "0.4", "--out", dir.file("out")}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("unknown option --omega-star"), std::string::npos) << r.err;
	r = runTool("wb_fluid", {"cavity", "--tol"}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("option --tol needs a value (T)"), std::string::npos) << r.err;
	r = runTool("wb_fluid", {"cavity", "--tol", "1", "--tol", "2", "--out", dir.file("out")}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("option --tol is given more than once"), std::string::npos) << r.err;
	r = runTool("wb_fluid", {"cavity", "extra", "--out", dir.file("out")}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("argument 'extra' is not an option"), std::string::npos) << r.err;
	r = runTool("wb_fluid", {}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("no case given: the first argument must be one of cavity, cylinder"), std::string::npos) << r.err;
	EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
}

TEST(FluidCli, HelpPrintsTheCaseOptionsAndRunsNothing)
{
	TempDir dir("wb_fluid_help");
	auto r = runTool("wb_fluid", {"taylor-green", "--n", "16", "--out", dir.file("out"), "--help"}, dir);
	EXPECT_EQ(r.exitCode, 0) << r.err;
	EXPECT_NE(r.out.find("Usage: wb_fluid taylor-green"), std::string::npos) << r.out;
	EXPECT_NE(r.out.find("--sample-every S"), std::string::npos) << r.out;
	EXPECT_NE(r.out.find("--threads T"), std::string::npos) << r.out;
	EXPECT_EQ(r.out.find("--omega-star"), std::string::npos) << r.out;  // forced-rotation's, not this case's
	EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
	// --help acts as soon as it is read, before a bad value is checked
	r = runTool("wb_fluid", {"forced-rotation", "--n", "1", "--help"}, dir);
	EXPECT_EQ(r.exitCode, 0) << r.err;
	EXPECT_NE(r.out.find("--omega-star W"), std::string::npos) << r.out;
	r = runTool("wb_fluid", {"--help"}, dir);
	EXPECT_EQ(r.exitCode, 0) << r.err;
	EXPECT_NE(r.out.find("settling-sphere"), std::string::npos) << r.out;
	r = runTool("wb_fluid", {"--list"}, dir);
	EXPECT_EQ(r.exitCode, 0) << r.err;
	EXPECT_NE(r.out.find("\ntaylor-green\n"), std::string::npos) << r.out;
	EXPECT_TRUE(dir.entries().empty());
}

// a value the case refuses after the folder was made leaves no folder behind
TEST(FluidCli, RefusedRunLeavesNoFolder)
{
	TempDir dir("wb_fluid_refused");
	auto r = runTool("wb_fluid", {"taylor-green", "--dim", "4", "--out", dir.file("a/b")}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--dim = 4 is out of range: must be 2 or 3"), std::string::npos) << r.err;
	r = runTool("wb_fluid", {"cavity", "--n", "8", "--tol", "1e999", "--out", dir.file("a/b")}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--tol = '1e999' is not a finite number"), std::string::npos) << r.err;
	EXPECT_FALSE(std::filesystem::exists(dir.file("a")));
	// 0 threads is every processor, as in wb_flight; the summary says how many ran
	r = runTool("wb_fluid", {"taylor-green", "--n", "8", "--steps", "1", "--threads", "0", "--out", dir.file("t")}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	EXPECT_GE(jsonNumber(readText(dir.file("t/summary.json")), "threads"), 1.0);
}

// a box size that is not a whole number of cells is refused by name, in every tunnel case, instead
// of being rounded to cells of another size in that direction (whole sizes run in the other tests)
TEST(FluidCli, BoxSizesMustBeWholeCells)
{
	TempDir dir("wb_fluid_cells");
	const struct
	{
		std::vector<std::string> args;
		std::string message;
	} cases[] = {
	    {{"forced-rotation", "--dim", "3", "--n", "12", "--width", "4.1"},
	     "--width = 4.1 is out of range at --n 12: must be a whole number of cells (4.1 x 12 = 49.2)"},
	    {{"forced-rotation", "--n", "8", "--height", "6.1"}, "--height = 6.1 is out of range at --n 8"},
	    {{"forced-rotation", "--n", "8", "--upstream", "2", "--length", "5.01"}, "--length = 5.01 is out of range at --n 8"},
	    {{"plate", "--dim", "3", "--n", "12", "--width", "5.95"}, "--width = 5.95 is out of range at --n 12"},
	    {{"cylinder", "--n", "16", "--length", "25.01"}, "--length = 25.01 is out of range at --n 16"},
	    {{"cylinder", "--confined", "1", "--n", "16"},
	     "--n = 16 is out of range for --confined 1: the 0.41 m channel must be a whole number of cells, 4.1 n (here 65.6)"},
	    // a hundredth of a cell is refused in a large count too (the bound is absolute, not relative)
	    {{"forced-rotation", "--n", "100000", "--height", "6.0000001"}, "--height = 6.0000001 is out of range at --n 100000"},
	    {{"cylinder", "--confined", "1", "--n", "99999"}, "--n = 99999 is out of range for --confined 1"},
	};
	for (const auto& c : cases)
	{
		std::vector<std::string> args = c.args;
		args.insert(args.end(), {"--out", dir.file("bad")});
		const auto r = runTool("wb_fluid", args, dir);
		EXPECT_EQ(r.exitCode, 2) << c.message;
		EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
	}
	EXPECT_FALSE(std::filesystem::exists(dir.file("bad") + "/summary.json"));
}

// forced rotation: the per-rotation moment means partition the averaging window (equal rotation
// lengths, so their mean is the window mean) and the standard error is their scatter / sqrt(n)
TEST(FluidCli, ForcedRotationPerRotationMoments)
{
	TempDir dir("wb_fluid_fr");
	const auto r = runTool("wb_fluid", {"forced-rotation", "--dim", "2", "--n", "6", "--omega-star", "2.5", "--cycles", "3",
		"--transient", "0.5", "--upstream", "3", "--length", "10", "--height", "6", "--threads", "1", "--out", dir.path()}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const std::string js = readText(dir.file("summary.json"));
	EXPECT_NEAR(jsonNumber(js, "cycles_averaged"), 3.0, 1e-9);
	const std::vector<double> cm = jsonArray(js, "cm_per_rotation");
	ASSERT_EQ(cm.size(), 3u);
	const double mean = (cm[0] + cm[1] + cm[2]) / 3.0;
	const double cmMean = jsonNumber(js, "cm_mean");
	// every number is printed with 17 significant digits: equal to round-off
	EXPECT_NEAR(mean, cmMean, 1e-12 * std::fabs(cmMean) + 1e-15);
	EXPECT_LT(cmMean, 0.0);  // damping at omega* = 2.5 (every sweep: -0.3 to -0.4)
	double v = 0.0;
	for (double c : cm)
		v += (c - mean) * (c - mean);
	EXPECT_NEAR(jsonNumber(js, "cm_mean_stderr"), std::sqrt(v / 2.0 / 3.0), 1e-4 * std::sqrt(v / 6.0) + 1e-9);
	// phase means: 12 bins of the angle of attack; the window is six half turns, so every bin has
	// the same weight and the bins average to the window means (to round-off)
	const auto phase = readCsv(dir.file("phase.csv"));
	EXPECT_EQ(phase.header, "alpha_deg,cd,cl,cm");
	ASSERT_EQ(phase.rows.size(), 12u);
	double sums[3] = {0.0, 0.0, 0.0};
	for (std::size_t k = 0; k < 12; ++k)
	{
		EXPECT_DOUBLE_EQ(phase.rows[k][0], 7.5 + 15.0 * double(k));
		for (int j = 0; j < 3; ++j)
			sums[j] += phase.rows[k][1 + j] / 12.0;
	}
	const char* keys[3] = {"cd_mean", "cl_mean", "cm_mean"};
	for (int j = 0; j < 3; ++j)
		EXPECT_NEAR(sums[j], jsonNumber(js, keys[j]), 1e-12 * std::fabs(jsonNumber(js, keys[j])) + 1e-14) << keys[j];
	// and they are not flat: the moment's phase swing is far larger than its mean (rms 0.6 here)
	double lo = 1e300, hi = -1e300;
	for (const auto& row : phase.rows)
	{
		lo = std::min(lo, row[3]);
		hi = std::max(hi, row[3]);
	}
	EXPECT_GT(hi - lo, 0.5);
	const auto bad = runTool("wb_fluid", {"forced-rotation", "--dim", "2", "--n", "6", "--phase-bins", "1", "--out", dir.file("bad")}, dir);
	EXPECT_EQ(bad.exitCode, 2);
	EXPECT_NE(bad.err.find("--phase-bins = 1 is out of range: must be in [2, 360]"), std::string::npos) << bad.err;
	// a negative transient is refused before it can reach the solver as a negative step
	const auto neg = runTool("wb_fluid", {"forced-rotation", "--dim", "2", "--n", "6", "--transient", "-1", "--out", dir.file("neg")}, dir);
	EXPECT_EQ(neg.exitCode, 2);
	EXPECT_NE(neg.err.find("--transient = -1 is out of range: must be >= 0 (rotations)"), std::string::npos) << neg.err;
}

// --span equal to --width: the plate spans the periodic Z period, the infinite strip. From a
// spanwise-uniform start the flow stays uniform along Z (the markers are evenly spaced across the
// period, so the spread force is uniform too), and the 3D loads per unit area are the 2D loads per
// unit length, step by step, to round-off. A sheet whose span edges were retracted or whose
// markers bunched at the period's ends would differ at the 1e-3 level.
TEST(FluidCli, SpanPeriodicPlateIsTheTwoDimensionalStrip)
{
	TempDir dir("wb_fluid_strip");
	const std::vector<std::string> common = smallRotation("40");
	const auto r2 = runTool("wb_fluid", concat(common, {"--dim", "2", "--out", dir.file("d2")}), dir);
	ASSERT_EQ(r2.exitCode, 0) << r2.err;
	const auto r3 = runTool("wb_fluid", concat(common, {"--dim", "3", "--width", "0.5", "--span", "0.5",
		"--out", dir.file("d3")}), dir);
	ASSERT_EQ(r3.exitCode, 0) << r3.err;
	const std::string js = readText(dir.file("d3/summary.json"));
	EXPECT_EQ(jsonNumber(js, "span"), 0.5);
	EXPECT_EQ(jsonNumber(js, "span_periodic"), 1.0);
	// no side force: the strip keeps its uniformity along Z (and the 2D case has none at all)
	EXPECT_LT(jsonNumber(js, "cs_rms"), 1e-14);
	EXPECT_EQ(jsonNumber(readText(dir.file("d2/summary.json")), "cs_rms"), 0.0);
	EXPECT_LT(std::fabs(jsonNumber(js, "cs_mean")), 1e-14);
	const auto f2 = readCsv(dir.file("d2/forces.csv")), f3 = readCsv(dir.file("d3/forces.csv"));
	ASSERT_EQ(f2.rows.size(), 40u);
	ASSERT_EQ(f3.rows.size(), 40u);
	EXPECT_EQ(f3.header, "t,cd,cl,cm,cs");
	double largest = 0.0;
	for (std::size_t k = 0; k < 40; ++k)
	{
		for (int j = 1; j < 4; ++j)
		{
			largest = std::max(largest, std::fabs(f2.rows[k][j]));
			EXPECT_NEAR(f3.rows[k][j], f2.rows[k][j], 1e-9) << "step " << k + 1 << " column " << j;
		}
		// the side force of each step: none in 2D, none on the uniform strip
		EXPECT_EQ(f2.rows[k][4], 0.0);
		EXPECT_LT(std::fabs(f3.rows[k][4]), 1e-14) << "step " << k + 1;
	}
	EXPECT_GT(largest, 0.1);  // the loads compared are not all near zero
	// a plate with tips (span below the period) is a different flow
	const auto r3t = runTool("wb_fluid", concat(common, {"--dim", "3", "--width", "1", "--span", "0.5",
		"--out", dir.file("tips")}), dir);
	ASSERT_EQ(r3t.exitCode, 0) << r3t.err;
	const auto ft = readCsv(dir.file("tips/forces.csv"));
	ASSERT_EQ(ft.rows.size(), 40u);
	EXPECT_GT(std::fabs(ft.rows[39][1] - f2.rows[39][1]), 1e-3);
	const auto wide = runTool("wb_fluid", {"forced-rotation", "--dim", "3", "--width", "2", "--span", "3", "--out", dir.file("bad")}, dir);
	EXPECT_EQ(wide.exitCode, 2);
	EXPECT_NE(wide.err.find("--span = 3 is out of range: must be <= --width = 2 (chords)"), std::string::npos) << wide.err;
	const auto zero = runTool("wb_fluid", {"forced-rotation", "--dim", "3", "--span", "0", "--out", dir.file("bad")}, dir);
	EXPECT_EQ(zero.exitCode, 2);
	EXPECT_NE(zero.err.find("--span = 0 is out of range: must be > 0"), std::string::npos) << zero.err;
	const auto flat = runTool("wb_fluid", {"forced-rotation", "--dim", "2", "--span", "1", "--out", dir.file("bad")}, dir);
	EXPECT_EQ(flat.exitCode, 2);
	EXPECT_NE(flat.err.find("--span applies to --dim 3 only"), std::string::npos) << flat.err;
}

// --z-shift: the plate moved along Z by a fraction of a cell. A tipless strip is uniform along Z and
// its markers are spaced one cell apart, so the kernel's partition of unity makes it the same strip
// at any shift: still the 2D loads, step by step. A plate with tips is not (the tips' sub-cell
// position is what the option varies): a no-slip one then gets a side force, a slip one never does.
// A restart must keep the shift.
TEST(FluidCli, ZShiftMovesOnlyThePlateWithTips)
{
	TempDir dir("wb_fluid_zshift");
	const std::vector<std::string> common = smallRotation("40");
	auto r = runTool("wb_fluid", concat(common, {"--dim", "2", "--out", dir.file("d2")}), dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	r = runTool("wb_fluid", concat(common, {"--dim", "3", "--width", "0.5", "--span", "0.5", "--z-shift", "0.5",
		"--out", dir.file("strip")}), dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	EXPECT_EQ(jsonNumber(readText(dir.file("strip/summary.json")), "z_shift_cells"), 0.5);
	const auto f2 = readCsv(dir.file("d2/forces.csv")), fs = readCsv(dir.file("strip/forces.csv"));
	ASSERT_EQ(f2.rows.size(), 40u);
	ASSERT_EQ(fs.rows.size(), 40u);
	for (std::size_t k = 0; k < 40; ++k)
		for (int j = 1; j < 4; ++j)
			EXPECT_NEAR(fs.rows[k][j], f2.rows[k][j], 1e-9) << "step " << k + 1 << " column " << j;
	// a no-slip plate with tips, unshifted and shifted by half a cell: the loads differ by percent
	const std::vector<std::string> tips = concat(common, {"--dim", "3", "--width", "1", "--span", "0.5", "--wall", "no-slip"});
	r = runTool("wb_fluid", concat(tips, {"--out", dir.file("t0")}), dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	r = runTool("wb_fluid", concat(tips, {"--z-shift", "0.5", "--checkpoint-every", "20", "--out", dir.file("t5")}), dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const auto t0 = readCsv(dir.file("t0/forces.csv")), t5 = readCsv(dir.file("t5/forces.csv"));
	ASSERT_EQ(t0.rows.size(), 40u);
	ASSERT_EQ(t5.rows.size(), 40u);
	EXPECT_GT(std::fabs(t5.rows[39][1] - t0.rows[39][1]), 1e-2 * std::fabs(t0.rows[39][1]));  // C_D
	EXPECT_GT(std::fabs(t5.rows[39][3] - t0.rows[39][3]), 1e-2 * std::fabs(t0.rows[39][3]));  // C_M
	// side force: none while plate and grid are mirror images about the plate's mid-span; the
	// shifted plate has lost that symmetry
	// (and the summary's cs_mean and cs_rms are those of the column: 40 equal steps, all in the window)
	double cs0 = 0.0, cs5 = 0.0, sum = 0.0, sq = 0.0;
	for (std::size_t k = 0; k < 40; ++k)
	{
		cs0 = std::max(cs0, std::fabs(t0.rows[k][4]));
		cs5 = std::max(cs5, std::fabs(t5.rows[k][4]));
		sum += t5.rows[k][4];
		sq += t5.rows[k][4] * t5.rows[k][4];
	}
	EXPECT_LT(cs0, 1e-10);
	EXPECT_GT(cs5, 1e-6);
	const std::string js5 = readText(dir.file("t5/summary.json"));
	EXPECT_NEAR(jsonNumber(js5, "cs_mean"), sum / 40.0, 1e-9 * cs5);
	EXPECT_NEAR(jsonNumber(js5, "cs_rms"), std::sqrt(sq / 40.0), 1e-9 * cs5);
	// a slip plate (the default) forces only its normal, which lies in the XY plane: no side force
	// at any placement, exactly
	r = runTool("wb_fluid", concat(common, {"--dim", "3", "--width", "1", "--span", "0.5", "--z-shift", "0.25",
		"--out", dir.file("s25")}), dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const auto s25 = readCsv(dir.file("s25/forces.csv"));
	ASSERT_EQ(s25.rows.size(), 40u);
	for (std::size_t k = 0; k < 40; ++k)
		EXPECT_EQ(s25.rows[k][4], 0.0) << "step " << k + 1;
	EXPECT_GT(std::fabs(s25.rows[39][1]), 0.1);  // while the drag is not
	r = runTool("wb_fluid", concat(tips, {"--z-shift", "0.25", "--restart", dir.file("t5/checkpoint.bin"),
		"--out", dir.file("t6")}), dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("was written with --z-shift 0.5, this run has 0.25"), std::string::npos) << r.err;
	for (const char* bad : {"1", "-0.1"})
	{
		r = runTool("wb_fluid", concat(tips, {"--z-shift", bad, "--out", dir.file("bad")}), dir);
		EXPECT_EQ(r.exitCode, 2);
		EXPECT_NE(r.err.find(std::string("--z-shift = ") + bad + " is out of range: must be in [0, 1) (cells)"),
		          std::string::npos) << r.err;
	}
	r = runTool("wb_fluid", concat(common, {"--dim", "2", "--z-shift", "0.5", "--out", dir.file("bad")}), dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--z-shift applies to --dim 3 only"), std::string::npos) << r.err;
}

// The rotation rig's numerics defaults (QUICK, 0.3-cell edge retraction, slip wall; 3D: L/12 in a
// 9 L x 6 L x 4 L box, docs/validation/forced-rotation.md) are what its summary reports; --advection
// and --wall reach the solver, and a restart with another advection, retraction or wall is refused
// by name.
TEST(FluidCli, ForcedRotationNumericsDefaultsAreRecorded)
{
	TempDir dir("wb_fluid_fr_num");
	std::vector<std::string> common = smallRotation("30");
	common.erase(common.begin() + 11, common.begin() + 13);  // drop "--retraction 0.3": the default
	ASSERT_EQ(std::count(common.begin(), common.end(), std::string("--retraction")), 0);
	const std::vector<std::string> d2 = concat(common, {"--dim", "2"});
	auto r = runTool("wb_fluid", concat(d2, {"--checkpoint-every", "20", "--out", dir.file("q")}), dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const std::string js = readText(dir.file("q/summary.json"));
	EXPECT_NE(js.find("\"advection\": \"quick\""), std::string::npos) << js;
	EXPECT_EQ(jsonNumber(js, "retraction_cells"), 0.3);
	r = runTool("wb_fluid", concat(d2, {"--advection", "central", "--out", dir.file("c")}), dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	EXPECT_NE(readText(dir.file("c/summary.json")).find("\"advection\": \"central\""), std::string::npos);
	// the scheme changes the flow: after 0.3 L/U the drag differs by far more than round-off
	const auto fq = readCsv(dir.file("q/forces.csv")), fc = readCsv(dir.file("c/forces.csv"));
	ASSERT_EQ(fq.rows.size(), 30u);
	ASSERT_EQ(fc.rows.size(), 30u);
	EXPECT_GT(std::fabs(fq.rows[29][1] - fc.rows[29][1]), 1e-6);
	r = runTool("wb_fluid", concat(d2, {"--advection", "central", "--restart", dir.file("q/checkpoint.bin"), "--out", dir.file("x")}), dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("was written with --advection (1 quick, 0 central) 1, this run has 0"), std::string::npos) << r.err;
	r = runTool("wb_fluid", concat(d2, {"--retraction", "0", "--restart", dir.file("q/checkpoint.bin"), "--out", dir.file("y")}), dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("was written with --retraction 0.3, this run has 0"), std::string::npos) << r.err;
	// the wall condition: slip by default, --wall no-slip reaches the plate and
	// changes the flow, a restart must keep it, and an unknown one is refused by name
	EXPECT_NE(js.find("\"wall\": \"slip\""), std::string::npos) << js;
	r = runTool("wb_fluid", concat(d2, {"--wall", "no-slip", "--out", dir.file("n")}), dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	EXPECT_NE(readText(dir.file("n/summary.json")).find("\"wall\": \"no-slip\""), std::string::npos);
	const auto fn = readCsv(dir.file("n/forces.csv"));
	ASSERT_EQ(fn.rows.size(), 30u);
	EXPECT_GT(std::fabs(fq.rows[29][1] - fn.rows[29][1]), 1e-6);
	r = runTool("wb_fluid", concat(d2, {"--wall", "no-slip", "--restart", dir.file("q/checkpoint.bin"), "--out", dir.file("z")}), dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("was written with --wall (1 slip, 0 no-slip) 1, this run has 0"), std::string::npos) << r.err;
	r = runTool("wb_fluid", concat(d2, {"--wall", "sticky", "--out", dir.file("w")}), dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--wall"), std::string::npos) << r.err;
	EXPECT_NE(r.err.find("sticky"), std::string::npos) << r.err;
	// 3D defaults: 108 x 72 x 48 cells (one step is enough to read the grid)
	r = runTool("wb_fluid", {"forced-rotation", "--dim", "3", "--steps", "1", "--dt", "0.01", "--transient", "0",
		"--threads", "1", "--fft", "estimate", "--out", dir.file("d3")}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	EXPECT_EQ(jsonNumber(readText(dir.file("d3/summary.json")), "cells"), 108.0 * 72.0 * 48.0);
}

// The 3D half of the forced-rotation sign test at a coarse grid: the square plate with the rig's defaults
// (QUICK, 0.3-cell retraction, slip wall, 9 L x 6 L x 4 L box) at L/10, 1 transient + 1 measured
// rotation, FFTW_ESTIMATE plans and one thread (deterministic for a build). Measured:
// C_M = +0.0334 at omega* 0.4 and -0.082 at 1.2, C_L -0.50 and -0.97, C_D 1.35 and 1.58; at L/12
// with two rotations +0.0356 and -0.081 (data/validation/forced-rotation/runs.md, "3D square plate, slip wall").
// A body-fitted OpenFOAM k-omega SST reference on the same plate at L/12 gives C_M +0.038 and
// -0.054, C_L -0.40 and -0.67, C_D 1.18 and 1.39. The no-slip plate (--wall no-slip) gives +0.0079 and
// -0.104 here, with C_D 0.82 and 0.97: the bounds below tell the two wall conditions apart.
static Rotation3dFigures run3dRotation(const std::string& omegaStar)
{
	TempDir dir("wb_fluid_fr3d");
	const auto r = runTool("wb_fluid", {"forced-rotation", "--dim", "3", "--n", "10", "--omega-star", omegaStar,
		"--cycles", "1", "--threads", "1", "--fft", "estimate", "--out", dir.path()}, dir);
	EXPECT_EQ(r.exitCode, 0) << r.err;
	const std::string js = readText(dir.file("summary.json"));
	return {jsonNumber(js, "cd_mean"), jsonNumber(js, "cl_mean"), jsonNumber(js, "cm_mean"), jsonNumber(js, "cs_rms"),
	        jsonNumber(js, "cells")};
}

TEST(FluidCli, ForcedRotation3dSquarePlateDrivesAtOmegaStar04)
{
	const Rotation3dFigures m = run3dRotation("0.4");
	EXPECT_EQ(m.cells, 90.0 * 60.0 * 40.0);
	EXPECT_GT(m.cm, 0.015);  // driving, of the reference's size (+0.038)
	EXPECT_LT(m.cm, 0.06);
	EXPECT_GT(m.cd, 1.0);
	EXPECT_LT(m.cd, 1.8);
	EXPECT_LT(m.cl, -0.2);  // Magnus-sense mean lift
	EXPECT_GT(m.cl, -0.9);
	// a slip sheet turning about Z is forced along its normal, in the XY plane: no side force
	EXPECT_EQ(m.csRms, 0.0);
}

TEST(FluidCli, ForcedRotation3dSquarePlateBrakesAtOmegaStar12)
{
	const Rotation3dFigures m = run3dRotation("1.2");
	EXPECT_LT(m.cm, -0.03);
	EXPECT_GT(m.cm, -0.15);
	EXPECT_LT(m.cl, -0.5);  // Magnus-sense mean lift for a counter-clockwise spin in a +X wind
	EXPECT_GT(m.cl, -1.5);
	EXPECT_GT(m.cd, 1.2);
	EXPECT_LT(m.cd, 2.0);
	EXPECT_EQ(m.csRms, 0.0);
}

// --ti: synthetic inflow turbulence in the rotation rig. It reaches the plate and breaks the
// strip's uniformity along Z (the loads leave the 2D ones), it is a pure function of (x, t), so a
// restart is still bit for bit, and a restart with another intensity is refused by name.
TEST(FluidCli, ForcedRotationInflowTurbulence)
{
	TempDir dir("wb_fluid_fr_ti");
	const std::vector<std::string> common = smallRotation("60");
	const auto r2 = runTool("wb_fluid", concat(common, {"--dim", "2", "--wall", "no-slip", "--out", dir.file("d2")}), dir);
	ASSERT_EQ(r2.exitCode, 0) << r2.err;
	// a no-slip strip: its side force shows that the gusts are 3D (a slip sheet's load is normal to
	// it, in the XY plane, whatever the flow); --ti must stay the last option (see "other" below)
	const std::vector<std::string> strip =
	    concat(common, {"--dim", "3", "--width", "0.5", "--span", "0.5", "--wall", "no-slip", "--ti", "0.05"});
	auto r = runTool("wb_fluid", concat(strip, {"--checkpoint-every", "40", "--out", dir.file("a")}), dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const std::string js = readText(dir.file("a/summary.json"));
	EXPECT_EQ(jsonNumber(js, "inflow_intensity"), 0.05);
	// the gusts are three-dimensional: a side force (6e-8 over these 0.6 L/U, while the gusts are
	// still upstream; the uniform strip's is 1e-31)
	EXPECT_GT(jsonNumber(js, "cs_rms"), 1e-9);
	const auto f2 = readCsv(dir.file("d2/forces.csv")), fa = readCsv(dir.file("a/forces.csv"));
	ASSERT_EQ(fa.rows.size(), 60u);
	ASSERT_EQ(f2.rows.size(), 60u);
	// the gusts are 5 % of U: the drag moves by far more than round-off, and by less than the gusts
	const double dCd = std::fabs(fa.rows[59][1] - f2.rows[59][1]);
	EXPECT_GT(dCd, 1e-4);
	EXPECT_LT(dCd, 0.5);
	// the checkpoint is from step 40; the restart runs steps 41-60 with the same gusts
	r = runTool("wb_fluid", concat(strip, {"--restart", dir.file("a/checkpoint.bin"), "--out", dir.file("b")}), dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	EXPECT_EQ(readText(dir.file("a/forces.csv")), readText(dir.file("b/forces.csv")));
	std::vector<std::string> other = strip;
	other[other.size() - 1] = "0.04";  // --ti 0.04
	r = runTool("wb_fluid", concat(other, {"--restart", dir.file("a/checkpoint.bin"), "--out", dir.file("c")}), dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("was written with --ti 0.05, this run has 0.04"), std::string::npos) << r.err;
	r = runTool("wb_fluid", concat(common, {"--dim", "2", "--ti", "-0.1", "--out", dir.file("c")}), dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--ti = -0.1 is out of range: must be in [0, 1]"), std::string::npos) << r.err;
}

// free rotation about the span axis (Iversen 1979), 2D L/12 in a 10 L x 6 L box with
// central advection, no edge retraction and a no-slip plate (--advection central --retraction 0 --wall no-slip), where the forced-rotation
// mean moment crosses zero at omega* = 0.66 (C_M +0.022 at 0.3, +0.007 at 0.6, -0.010 at 0.75,
// -0.031 at 0.9; measured with wb_fluid forced-rotation --sweep 1 in the same box): a heavy plate (I* = 2) started below the zero speeds up, one started above slows down,
// and both keep turning the same way. The summary's angular-momentum balance is exact by
// construction: I* d omega* / dt* = C_M / 2 per step.
TEST(FluidCli, FreeRotationMovesTowardsTheForcedZero)
{
	auto run = [](const std::string& w0, std::string& js)
	{
		TempDir dir("wb_fluid_free");
		const auto r = runTool("wb_fluid", {"free-rotation", "--dim", "2", "--n", "12", "--omega-star", w0, "--inertia", "2",
			"--t-end", "60", "--t-avg", "20", "--upstream", "3", "--length", "10", "--height", "6", "--advection", "central",
			"--retraction", "0", "--wall", "no-slip", "--threads", "1", "--out", dir.path()}, dir);
		ASSERT_EQ(r.exitCode, 0) << r.err;
		js = readText(dir.file("summary.json"));
		const auto csv = readCsv(dir.file("rotation.csv"));
		EXPECT_EQ(csv.header, "t,omega_star,cd,cl,cm");
		ASSERT_GT(csv.rows.size(), 100u);
		// every step: the rate of the next step follows from this step's torque (rho = U = L = 1,
		// the step length is the difference of the times)
		for (std::size_t i = 1; i + 1 < csv.rows.size(); ++i)
		{
			const double h = csv.rows[i][0] - csv.rows[i - 1][0];
			EXPECT_NEAR(csv.rows[i + 1][1] - csv.rows[i][1], csv.rows[i][4] * 0.5 * h / 2.0, 1e-9) << "row " << i;
		}
	};
	std::string slow, fast;
	run("0.3", slow);
	run("0.9", fast);
	// window t = 40-60 L/U (measured: mean 0.40 and 0.76, minima 0.33 and 0.70; the window is not
	// a whole number of rotations, so its mean C_M is not asserted)
	EXPECT_GT(jsonNumber(slow, "omega_star_mean"), 0.35);
	EXPECT_GT(jsonNumber(slow, "omega_star_min"), 0.25);
	EXPECT_LT(jsonNumber(fast, "omega_star_mean"), 0.85);
	EXPECT_GT(jsonNumber(fast, "omega_star_min"), 0.55);
	EXPECT_GT(jsonNumber(fast, "rotations_averaged"), 2.0);
	EXPECT_LT(jsonNumber(slow, "omega_star_mean"), jsonNumber(fast, "omega_star_mean"));
}

TEST(FluidCli, FreeRotationBadInput)
{
	TempDir dir("wb_fluid_free_bad");
	auto r = runTool("wb_fluid", {"free-rotation", "--inertia", "-1", "--out", dir.path()}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--inertia = -1"), std::string::npos) << r.err;
	EXPECT_NE(r.err.find("must be > 0"), std::string::npos) << r.err;
	r = runTool("wb_fluid", {"free-rotation", "--t-end", "10", "--t-avg", "20", "--out", dir.path()}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--t-avg = 20"), std::string::npos) << r.err;
	EXPECT_NE(r.err.find("must be below --t-end = 10"), std::string::npos) << r.err;
	r = runTool("wb_fluid", {"free-rotation", "--omega-star", "-0.5", "--out", dir.path()}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--omega-star = -0.5"), std::string::npos) << r.err;
}

// forced rotation, checkpoint and restart: a run restarted from its last checkpoint ends with the
// same forces.csv and figures, bit for bit, as the run itself; a restart with other options is an
// error naming the option
TEST(FluidCli, ForcedRotationRestartIsBitForBit)
{
	TempDir dir("wb_fluid_fr_restart");
	const std::vector<std::string> args = {"forced-rotation", "--dim", "2", "--n", "6", "--omega-star", "2.5", "--cycles",
		"3", "--transient", "0.5", "--upstream", "3", "--length", "10", "--height", "6", "--threads", "1"};
	auto with = [&](const std::vector<std::string>& extra) { return concat(args, extra); };
	auto r = runTool("wb_fluid", with({"--checkpoint-every", "200", "--out", dir.file("a")}), dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const std::string jsA = readText(dir.file("a/summary.json"));
	ASSERT_GT(jsonNumber(jsA, "steps"), 250.0);  // 331 measured: the checkpoint is from step 200
	r = runTool("wb_fluid", with({"--restart", dir.file("a/checkpoint.bin"), "--out", dir.file("b")}), dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const std::string jsB = readText(dir.file("b/summary.json"));
	EXPECT_EQ(readText(dir.file("a/forces.csv")), readText(dir.file("b/forces.csv")));
	EXPECT_EQ(readText(dir.file("a/phase.csv")), readText(dir.file("b/phase.csv")));
	for (const char* key : {"steps", "cd_mean", "cl_mean", "cm_mean", "cm_rms", "cycles_averaged", "cm_mean_stderr",
	                        "slip_after_projection_max", "slip_after_projection_mean"})
		EXPECT_EQ(jsonNumber(jsA, key), jsonNumber(jsB, key)) << key;
	EXPECT_EQ(jsonArray(jsA, "cm_per_rotation"), jsonArray(jsB, "cm_per_rotation"));
	EXPECT_EQ(jsonArray(jsA, "cm_per_rotation").size(), 3u);  // --cycles 3
	std::vector<std::string> other = with({"--restart", dir.file("a/checkpoint.bin"), "--out", dir.file("c")});
	*std::find(other.begin(), other.end(), "2.5") = "2.4";  // --omega-star 2.4 (an option is given once)
	r = runTool("wb_fluid", other, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("was written with --omega-star 2.5, this run has 2.4"), std::string::npos) << r.err;
	r = runTool("wb_fluid", with({"--sweep", "1", "--restart", dir.file("a/checkpoint.bin"), "--out", dir.file("c")}), dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("not with --sweep 1"), std::string::npos) << r.err;
	r = runTool("wb_fluid", with({"--checkpoint-every", "-3", "--out", dir.file("c")}), dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--checkpoint-every = -3 is out of range"), std::string::npos) << r.err;
}

// free rotation, checkpoint and restart: the run restarted from its last checkpoint (step 300 of
// 387, inside the averaging window) ends with the same rotation.csv and window figures, bit for
// bit; a restart with another --inertia is refused, naming it
TEST(FluidCli, FreeRotationRestartIsBitForBit)
{
	TempDir dir("wb_fluid_free_restart");
	const std::vector<std::string> args = {"free-rotation", "--dim", "2", "--n", "6", "--omega-star", "0.9", "--inertia",
		"1", "--t-end", "12", "--t-avg", "6", "--upstream", "3", "--length", "10", "--height", "6", "--threads", "1"};
	auto with = [&](const std::vector<std::string>& extra) { return concat(args, extra); };
	auto r = runTool("wb_fluid", with({"--checkpoint-every", "150", "--out", dir.file("a")}), dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const std::string jsA = readText(dir.file("a/summary.json"));
	ASSERT_GT(jsonNumber(jsA, "steps"), 310.0);  // 387 measured
	r = runTool("wb_fluid", with({"--restart", dir.file("a/checkpoint.bin"), "--out", dir.file("b")}), dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const std::string jsB = readText(dir.file("b/summary.json"));
	EXPECT_EQ(readText(dir.file("a/rotation.csv")), readText(dir.file("b/rotation.csv")));
	for (const char* key : {"steps", "omega_star_mean", "omega_star_std", "omega_star_min", "omega_star_max",
	                        "omega_star_end", "rotations_averaged", "cd_mean", "cl_mean", "cm_mean", "slip_after_forcing_max"})
		EXPECT_EQ(jsonNumber(jsA, key), jsonNumber(jsB, key)) << key;
	std::vector<std::string> other = with({"--restart", dir.file("a/checkpoint.bin"), "--out", dir.file("c")});
	other[8] = "1.5";  // --inertia
	r = runTool("wb_fluid", other, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("was written with --inertia 1, this run has 1.5"), std::string::npos) << r.err;
}

// --fft estimate: two fresh runs give the same numbers bit for bit (FFTW_MEASURE may not, as it
// picks its plans by timing); --fft takes only measure or estimate
TEST(FluidCli, FftEstimateMakesFreshRunsIdentical)
{
	TempDir dir("wb_fluid_fft");
	for (const char* out : {"a", "b"})
	{
		const auto r = runTool("wb_fluid", {"forced-rotation", "--dim", "2", "--n", "6", "--omega-star", "1.2", "--cycles", "1",
			"--transient", "0.5", "--upstream", "3", "--length", "10", "--height", "6", "--threads", "1", "--fft", "estimate",
			"--out", dir.file(out)}, dir);
		ASSERT_EQ(r.exitCode, 0) << r.err;
	}
	EXPECT_EQ(readText(dir.file("a/forces.csv")), readText(dir.file("b/forces.csv")));
	EXPECT_GT(readText(dir.file("a/forces.csv")).size(), 1000u);
	const auto r = runTool("wb_fluid", {"cavity", "--n", "8", "--steps", "2", "--fft", "patient", "--out", dir.file("c")}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--fft = 'patient' is out of range: must be one of measure, estimate"), std::string::npos) << r.err;
}
