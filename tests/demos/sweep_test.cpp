// wb_sweep run as a user would: the 36 per-flight CSVs, the summary's structure, the reference
// fits against their closed forms (docs/validation/sweep.md), and statistics recomputed from the
// written files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "tool_runner.h"

namespace wb {
namespace {

using testing_tools::Csv;
using testing_tools::readCsv;
using testing_tools::readJson;
using testing_tools::runTool;
using testing_tools::TempDir;
using testing_tools::ToolRun;

constexpr double kG = 9.81;

// Lin, Letchford & Holmes (2006), four-term form (docs/validation/sweep.md)
double lin(double T) { return 0.456 * T * T - 0.148 * T * T * T + 0.024 * std::pow(T, 4) - 0.0014 * std::pow(T, 5); }

// the seed's Eq 24 with its Table 1 coefficients (docs/validation/sweep.md)
double eq24(double T)
{
	const double C[5] = {0.0174, 0.0666, 0.6404, 0.0861, 0.0030}, D[5] = {1.0, 0.9675, 0.5874, 0.0926, 0.0034};
	double num = 0, den = 0;
	for (int k = 0; k < 5; ++k) {
		num += C[k] * std::pow(T, k + 1);
		den += D[k] * std::pow(T, k);
	}
	return num / den;
}

TEST(Sweep, ReferenceFitsMatchPublishedValues)
{
	// docs/validation/sweep.md: Eq 24 gives 1.135 at T = 2, 3.192 at 4, 7.275 at 8
	EXPECT_NEAR(eq24(2), 1.135, 5e-4);
	EXPECT_NEAR(eq24(4), 3.192, 5e-4);
	EXPECT_NEAR(eq24(8), 7.275, 5e-4);
}

// One sweep with a shorter step (2e-3 s) and the default plate: structure and statistics.
TEST(Sweep, SummaryStructureAndStatisticsFromFiles)
{
	TempDir dir("wb_sweep");
	const ToolRun r = runTool("wb_sweep", {"--out", "out", "--dt", "2e-3"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	EXPECT_EQ(r.err, "");
	const Json s = readJson(dir.file("out/sweep_summary.json"));
	const double U = 20.0, H = 10.0;

	EXPECT_EQ(s["n_flights"].asNumber(), 36);
	EXPECT_NEAR(s["K"].asNumber(), 8.33, 0.01);
	const Json& flights = s["flights"];
	ASSERT_EQ(flights.size(), 36u);
	std::map<std::string, double> modeCount;
	std::vector<double> uFinal;
	std::map<int, Csv> csvs;
	for (std::size_t i = 0; i < 36; ++i) {
		const Json& f = flights[i];
		const int alpha0 = -85 + 5 * static_cast<int>(i);
		EXPECT_EQ(f["alpha0"].asNumber(), alpha0);
		EXPECT_GT(f["flight_time"].asNumber(), 0.0);
		EXPECT_NEAR(f["t_star"].asNumber(), kG * f["flight_time"].asNumber() / U, 1e-12);
		modeCount[f["mode"].asString()] += 1;
		uFinal.push_back(f["u_over_U_final"].asNumber());
		(void)f["landed"].asBool();
		const std::string name = "flight_a" + std::to_string(alpha0) + ".csv";
		EXPECT_EQ(f["csv"].asString(), name);
		Csv c = readCsv(dir.file("out/" + name));
		EXPECT_EQ(c.header, "Kt_star,Kx_star,Ky_star,u_over_U,omega_star");
		ASSERT_GT(c.rows.size(), 10u) << name;
		for (std::size_t k = 0; k < c.rows.size(); ++k) ASSERT_EQ(c.cellCounts[k], 5u) << name << " row " << k;
		// starts at rest at the release point
		EXPECT_EQ(c.rows[0], (std::vector<double>{0, 0, 0, 0, 0})) << name;
		// the last row is the end of the flight
		EXPECT_NEAR(c.rows.back()[0], s["K"].asNumber() * kG * f["flight_time"].asNumber() / U, 1e-9) << name;
		EXPECT_NEAR(c.rows.back()[1], f["Kx_star_end"].asNumber(), 1e-9) << name;
		if (f["landed"].asBool()) {
			EXPECT_LT(c.rows.back()[2], -s["K"].asNumber() * kG * (H - 0.6) / (U * U)) << name;
		}
		csvs[alpha0] = std::move(c);
	}
	// mode counts: one per flight
	double total = 0;
	for (const auto& m : s["modes"].members()) {
		EXPECT_EQ(m.second.asNumber(), modeCount[m.first]) << m.first;
		total += m.second.asNumber();
	}
	EXPECT_EQ(total, 36);

	// Kx* at Kt* = 2, 4, 6, 8: the closed-form fits, and mean/std recomputed from the CSVs
	// (linear interpolation in Kt*; flights that ended earlier are excluded and counted)
	const Json& at = s["Kx_star_at_Kt_star"];
	ASSERT_EQ(at.size(), 4u);
	for (std::size_t j = 0; j < 4; ++j) {
		const double T = 2.0 * (j + 1);
		const Json& e = at[j];
		EXPECT_EQ(e["Kt_star"].asNumber(), T);
		EXPECT_NEAR(e["lin2006"].asNumber(), lin(T), 1e-12);
		EXPECT_NEAR(e["eq24"].asNumber(), eq24(T), 1e-12);
		EXPECT_EQ(e["lin2006_sigma"].asNumber(), 0.134);
		std::vector<double> v;
		int ended = 0;
		for (const auto& kv : csvs) {
			const Csv& c = kv.second;
			bool found = false;
			for (std::size_t k = 0; k + 1 < c.rows.size() && !found; ++k) {
				const double a = c.rows[k][0], b = c.rows[k + 1][0];
				if (a <= T && T <= b) {
					const double u = (T - a) / (b - a);
					v.push_back(c.rows[k][1] + u * (c.rows[k + 1][1] - c.rows[k][1]));
					found = true;
				}
			}
			if (!found) ++ended;
		}
		EXPECT_EQ(e["n"].asNumber(), static_cast<double>(v.size())) << T;
		EXPECT_EQ(e["landed_before"].asNumber() + e["ended_before"].asNumber(), ended) << T;
		if (v.empty()) {
			EXPECT_TRUE(e["Kx_star_mean"].isNull());
			continue;
		}
		double mean = 0, var = 0;
		for (double x : v) mean += x;
		mean /= v.size();
		for (double x : v) var += (x - mean) * (x - mean);
		const double sd = v.size() > 1 ? std::sqrt(var / (v.size() - 1)) : 0.0;
		// the CSV Kx* values are interpolated the same way, up to the CSV round trip
		EXPECT_NEAR(e["Kx_star_mean"].asNumber(), mean, 1e-9) << T;
		EXPECT_NEAR(e["Kx_star_std"].asNumber(), sd, 1e-9) << T;
		EXPECT_GE(sd, 0.0);
	}
	// sigma_u = sample standard deviation of the final u/U over the flights
	double mean = 0, var = 0;
	for (double u : uFinal) mean += u;
	mean /= uFinal.size();
	for (double u : uFinal) var += (u - mean) * (u - mean);
	EXPECT_NEAR(s["sigma_u"].asNumber(), std::sqrt(var / (uFinal.size() - 1)), 1e-12);
	EXPECT_NEAR(s["u_over_U_final_mean"].asNumber(), mean, 1e-12);
	// the figure exists and is a PNG
	const std::string png = testing_tools::readText(dir.file("out/fig5.png"));
	ASSERT_GT(png.size(), 8u);
	EXPECT_EQ(png.substr(1, 3), "PNG");
	EXPECT_EQ(s["coefficients"]["estimate"].asBool(), true);
}

// Bad input: exit 2, one stderr line naming the option, and no output directory or files.
TEST(Sweep, BadInputWritesNothing)
{
	const std::vector<std::vector<std::string>> cases = {
	    {"--model", "qs9", "--out", "out"},
	    {"--dt", "0.02", "--out", "out"},
	    {"--mass", "-1", "--out", "out"},
	    {"--alpha0", "30", "--out", "out"},  // not an option of the sweep
	    {"--duration", "nan", "--out", "out"},
	    {"--yaw", "5", "--out", "out"},      // not an option of the sweep
	    {"--gravity", "0", "--out", "out"},  // Kt*, Kx* need g > 0
	    {"--jobs", "0", "--out", "out"},
	    {"--jobs", "2.5", "--out", "out"},
	    {"--v0", "0,0,1", "--out", "out"},   // qs2 is planar
	    {"--omega0", "1,2", "--out", "out"},
	    {"--out", "a", "--out", "b"},
	    {"--out", ""},
	};
	const std::vector<std::string> names = {"model",    "--dt",   "--mass", "--alpha0", "--duration", "--yaw", "--gravity",
	                                        "--jobs", "--jobs", "--v0",   "--omega0", "--out",      "--out"};
	for (std::size_t i = 0; i < cases.size(); ++i) {
		TempDir dir("wb_sweep_bad");
		const ToolRun r = runTool("wb_sweep", cases[i], dir);
		EXPECT_EQ(r.exitCode, 2) << names[i] << ": " << r.err;
		EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
		EXPECT_NE(r.err.find(names[i]), std::string::npos) << r.err;
		EXPECT_TRUE(dir.entries().empty()) << names[i];
	}
}

TEST(Sweep, VersionAndUnknownOption)
{
	TempDir dir("wb_sweep_version");
	const ToolRun v = runTool("wb_sweep", {"--version"}, dir);
	EXPECT_EQ(v.exitCode, 0);
	EXPECT_EQ(v.out.rfind("wb_sweep ", 0), 0u) << v.out;
	EXPECT_EQ(std::count(v.out.begin(), v.out.end(), '\n'), 1);
	const ToolRun f = runTool("wb_flight", {"--version"}, dir);
	EXPECT_EQ(v.out.substr(9), f.out.substr(10));  // one version for both tools
	const ToolRun u = runTool("wb_sweep", {"--bogus"}, dir);
	EXPECT_EQ(u.exitCode, 2);
	EXPECT_EQ(u.err.rfind("wb_sweep: unknown option --bogus: known options are --model,", 0), 0u) << u.err;
	EXPECT_NE(u.err.find("--jobs"), std::string::npos) << u.err;
	const ToolRun h = runTool("wb_sweep", {"--help"}, dir);
	EXPECT_EQ(h.exitCode, 0);
	for (const char* o : {"--out DIR", "--jobs N", "--v0", "--omega0", "--gravity", "--every"})
		EXPECT_NE(h.out.find(o), std::string::npos) << o;
	// the sweep sets alpha0 itself: no single --alpha0, only the subset list
	EXPECT_EQ(h.out.find("--alpha0 "), std::string::npos);
	EXPECT_NE(h.out.find("--alpha0-list"), std::string::npos);
	EXPECT_TRUE(dir.entries().empty());
}

// a short sweep that lands about half of its flights: 1.2 m high, 1 s, dt 4 ms
const std::vector<std::string> kShort = {"--height", "1.2", "--duration", "1", "--dt", "4e-3", "--out", "out"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b)
{
	a.insert(a.end(), b.begin(), b.end());
	return a;
}

void runOk(const std::string& tool, const std::vector<std::string>& args, const TempDir& dir)
{
	const ToolRun r = runTool(tool, args, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	ASSERT_EQ(r.err, "");
}

// an object without some keys (top level)
Json without(const Json& j, const std::set<std::string>& keys)
{
	Json out = Json::object();
	for (const auto& m : j.members())
		if (!keys.count(m.first)) out.set(m.first, m.second);
	return out;
}

// the summary with what differs between two runs of the same sweep left out: the run's wall
// time, jobs and command line, and which flights it reused
Json comparable(const Json& s)
{
	Json out = without(s, {"wall_time_s", "jobs", "command_line", "reused_flights", "flights"});
	Json fl = Json::array();
	for (const Json& f : s["flights"].elements()) fl.push(without(f, {"reused"}));
	out.set("flights", fl);
	return out;
}

using FileTimes = std::map<std::string, std::filesystem::file_time_type>;

FileTimes fileTimes(const std::string& dir)
{
	FileTimes t;
	for (const auto& e : std::filesystem::directory_iterator(dir)) t[e.path().filename().string()] = e.last_write_time();
	return t;
}

// An interrupted sweep (two flights' files and the summary missing) started again keeps the 34
// complete flights untouched, flies the two, and writes the summary and figure of an
// uninterrupted run.
TEST(Sweep, ResumedSweepKeepsCompleteFlightsAndWritesTheUninterruptedSummary)
{
	TempDir full("wb_sweep_full"), part("wb_sweep_resumed");
	runOk("wb_sweep", kShort, full);
	runOk("wb_sweep", kShort, part);
	const Json first = readJson(part.file("out/sweep_summary.json"));
	EXPECT_EQ(first["reused_flights"].size(), 0u);
	const std::string out = part.file("out");
	for (const char* gone : {"flight_a-40.csv", "flight_a-40_traj.csv", "flight_a-40_summary.json", "flight_a55.csv",
	                         "flight_a55_traj.csv", "flight_a55_summary.json", "sweep_summary.json", "fig5.png"})
		ASSERT_TRUE(std::filesystem::remove(out + "/" + gone)) << gone;
	const FileTimes before = fileTimes(out);
	ASSERT_EQ(before.size(), 34u * 3);

	const ToolRun r = runTool("wb_sweep", with(kShort, {"--jobs", "1"}), part);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	EXPECT_NE(r.out.find("2 flights flown"), std::string::npos) << r.out;
	// the kept flights' files were not written again
	const FileTimes after = fileTimes(out);
	for (const auto& f : before) {
		ASSERT_TRUE(after.count(f.first)) << f.first;
		EXPECT_EQ(after.at(f.first), f.second) << f.first << " was rewritten";
	}
	EXPECT_EQ(after.size(), 36u * 3 + 2);
	// the summary says which flights were kept
	const Json s = readJson(out + "/sweep_summary.json");
	std::vector<double> reused;
	for (const Json& a : s["reused_flights"].elements()) reused.push_back(a.asNumber());
	std::vector<double> expected;
	for (int a = -85; a <= 90; a += 5)
		if (a != -40 && a != 55) expected.push_back(a);
	EXPECT_EQ(reused, expected);
	for (const Json& f : s["flights"].elements()) {
		const double a = f["alpha0"].asNumber();
		EXPECT_EQ(f["reused"].asBool(), a != -40 && a != 55) << a;
	}
	EXPECT_EQ(s["jobs"].asNumber(), 1);
	// and equals the uninterrupted run's, figure included
	const Json u = readJson(full.file("out/sweep_summary.json"));
	EXPECT_GT(u["modes"].size(), 0u);
	EXPECT_EQ(comparable(s).dump(2), comparable(u).dump(2));
	EXPECT_EQ(testing_tools::readText(out + "/fig5.png"), testing_tools::readText(full.file("out/fig5.png")));
	// the two flights flown again are the uninterrupted run's
	for (const char* stem : {"flight_a-40", "flight_a55"}) {
		EXPECT_EQ(testing_tools::readText(out + "/" + stem + "_traj.csv"),
		          testing_tools::readText(full.file(std::string("out/") + stem + "_traj.csv")))
		    << stem;
		EXPECT_EQ(without(readJson(out + "/" + stem + "_summary.json"), {"command_line"}).dump(2),
		          without(readJson(full.file(std::string("out/") + stem + "_summary.json")), {"command_line"}).dump(2))
		    << stem;
	}
	// some flights landed, some did not: both kinds were read back
	int landed = 0;
	for (const Json& f : s["flights"].elements()) landed += f["landed"].asBool() ? 1 : 0;
	EXPECT_GT(landed, 0);
	EXPECT_LT(landed, 36);
}

// Each flight's trajectory and summary are wb_flight's for the same inputs (its recorded inputs
// block), byte for byte apart from the command line; --every thins only flight_a<alpha0>.csv.
TEST(Sweep, EachFlightIsTheWbFlightOfItsRecordedInputs)
{
	TempDir dir("wb_sweep_as_flight");
	runOk("wb_sweep", with(kShort, {"--mass", "2.5", "--v0", "1,-1,0", "--every", "4"}), dir);
	const Json rec = readJson(dir.file("out/flight_a-40_summary.json"));
	EXPECT_EQ(rec["inputs"]["alpha0_deg"].asNumber(), -40);
	EXPECT_EQ(rec["inputs"]["every"].asNumber(), 1);  // the trajectory keeps every step
	EXPECT_EQ(readJson(dir.file("out/sweep_summary.json"))["inputs"]["every"].asNumber(), 4);
	runOk("wb_flight",
	      {"--alpha0", "-40", "--height", "1.2", "--duration", "1", "--dt", "4e-3", "--mass", "2.5", "--v0", "1,-1,0"}, dir);
	EXPECT_EQ(testing_tools::readText(dir.file("traj.csv")), testing_tools::readText(dir.file("out/flight_a-40_traj.csv")));
	const Json mine = readJson(dir.file("summary.json"));
	EXPECT_EQ(without(mine, {"command_line"}).dump(2), without(rec, {"command_line"}).dump(2));
	EXPECT_EQ(rec["version"].asString(), mine["version"].asString());
	// flight_a-40.csv: every 4th row up to the impact state, and that state
	const Csv traj = readCsv(dir.file("out/flight_a-40_traj.csv"));
	const Csv table = readCsv(dir.file("out/flight_a-40.csv"));
	std::size_t n = 0;
	const double tEnd = rec["flight_time"].asNumber();
	for (const auto& row : traj.rows) n += row[0] <= tEnd ? 1 : 0;
	EXPECT_EQ(table.rows.size(), (n - 1) / 4 + 1 + ((n - 1) % 4 != 0 ? 1 : 0));
}

// A flight recorded with other inputs is an error naming the file and the option; nothing is
// written. A changed --every is not a flight input: the kept flights' tables follow it.
TEST(Sweep, RecordedInputsThatDifferAreAnError)
{
	TempDir dir("wb_sweep_mismatch");
	runOk("wb_sweep", kShort, dir);
	const std::string out = dir.file("out");
	const FileTimes before = fileTimes(out);

	const ToolRun r = runTool("wb_sweep", with(kShort, {"--mass", "2.5"}), dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	EXPECT_NE(r.err.find("flight_a-85_summary.json was flown with --mass = 3 kg, this run has --mass = 2.5 kg"),
	          std::string::npos)
	    << r.err;
	EXPECT_EQ(fileTimes(out), before);

	// one flight's record edited: that file and its option are named
	{
		const std::string path = out + "/flight_a10_summary.json";
		std::string text = testing_tools::readText(path);
		const std::string from = "\"dt\": 0.004", to = "\"dt\": 0.002";
		ASSERT_NE(text.find(from), std::string::npos);
		text.replace(text.find(from), from.size(), to);
		std::ofstream(path, std::ios::binary) << text;
	}
	const FileTimes edited = fileTimes(out);
	const ToolRun e = runTool("wb_sweep", kShort, dir);
	EXPECT_EQ(e.exitCode, 2);
	EXPECT_NE(e.err.find("flight_a10_summary.json was flown with --dt = 0.002 s, this run has --dt = 0.004 s"),
	          std::string::npos)
	    << e.err;
	EXPECT_EQ(fileTimes(out), edited);
	std::filesystem::remove(out + "/flight_a10_summary.json");

	// a kept trajectory that does not read back is an error naming the flight
	{
		std::ofstream(out + "/flight_a20_traj.csv", std::ios::binary | std::ios::app) << "1,2,3\n";
	}
	const ToolRun t = runTool("wb_sweep", kShort, dir);
	EXPECT_EQ(t.exitCode, 2);
	EXPECT_NE(t.err.find("flight_a20 cannot be read back"), std::string::npos) << t.err;
	EXPECT_NE(t.err.find("flight_a20_traj.csv, line"), std::string::npos) << t.err;
	std::filesystem::remove(out + "/flight_a20_summary.json");

	// --every 3: every flight is kept (a10 and a20 flown again), the tables are thinned, the
	// trajectories untouched
	const std::string traj0 = testing_tools::readText(out + "/flight_a0_traj.csv");
	const std::size_t rows1 = readCsv(out + "/flight_a0.csv").rows.size();
	const ToolRun k = runTool("wb_sweep", with(kShort, {"--every", "3"}), dir);
	ASSERT_EQ(k.exitCode, 0) << k.err;
	EXPECT_EQ(readJson(out + "/sweep_summary.json")["reused_flights"].size(), 34u);
	EXPECT_EQ(testing_tools::readText(out + "/flight_a0_traj.csv"), traj0);
	EXPECT_EQ(fileTimes(out).at("flight_a0_traj.csv"), before.at("flight_a0_traj.csv"));
	EXPECT_EQ(readCsv(out + "/flight_a0.csv").rows.size(), (rows1 - 1) / 3 + 1 + ((rows1 - 1) % 3 != 0 ? 1 : 0));
}

// The coefficient table's content is part of a flight: the same file name with other contents is
// an error naming --coefficients (its FNV-1a hash is in each flight's summary).
TEST(Sweep, ChangedCoefficientTableIsAnError)
{
	TempDir dir("wb_sweep_coefficients");
	const std::string table = "omega_star,CD_mean,CL_mean,CM_mean,CD_rms,CL_rms,CM_rms\n"
	                          "0,0.63,0,0.04,0.75,0.49,0.0745\n"
	                          "1,1.0,0.8,-0.03,1.1,0.9,0.08\n";
	std::ofstream(dir.file("table.csv"), std::ios::binary) << table;
	const std::vector<std::string> args = {"--coefficients", "table.csv", "--duration", "0.1", "--dt", "4e-3", "--out", "out"};
	runOk("wb_sweep", args, dir);
	const Json rec = readJson(dir.file("out/flight_a0_summary.json"));
	EXPECT_EQ(rec["coefficients"]["fnv1a64"].asString().size(), 16u);
	EXPECT_FALSE(rec["coefficients"]["estimate"].asBool());
	runOk("wb_sweep", args, dir);  // same table: every flight kept
	EXPECT_EQ(readJson(dir.file("out/sweep_summary.json"))["reused_flights"].size(), 36u);
	const FileTimes before = fileTimes(dir.file("out"));
	std::ofstream(dir.file("table.csv"), std::ios::binary) << table << "2,1.1,0.9,-0.05,1.2,1.0,0.09\n";
	const ToolRun r = runTool("wb_sweep", args, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	EXPECT_NE(r.err.find("flight_a-85_summary.json was flown with another content of --coefficients = 'table.csv'"),
	          std::string::npos)
	    << r.err;
	EXPECT_EQ(fileTimes(dir.file("out")), before);
}

}  // namespace
}  // namespace wb
