// wb_sweep run as a user would: the 36 per-flight CSVs, the summary's structure, the reference
// fits against their closed forms (qs-models.md section 6), and statistics recomputed from the
// written files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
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

// Lin, Letchford & Holmes (2006), four-term form (qs-models.md section 6)
double lin(double T) { return 0.456 * T * T - 0.148 * T * T * T + 0.024 * std::pow(T, 4) - 0.0014 * std::pow(T, 5); }

// the seed's Eq 24 with its Table 1 coefficients (qs-models.md section 6)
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
	// qs-models.md section 6: Eq 24 gives 1.135 at T = 2, 3.192 at 4, 7.275 at 8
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
	};
	const std::vector<std::string> names = {"model", "--dt", "--mass", "--alpha0", "--duration"};
	for (std::size_t i = 0; i < cases.size(); ++i) {
		TempDir dir("wb_sweep_bad");
		const ToolRun r = runTool("wb_sweep", cases[i], dir);
		EXPECT_EQ(r.exitCode, 2) << names[i] << ": " << r.err;
		EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
		EXPECT_NE(r.err.find(names[i]), std::string::npos) << r.err;
		EXPECT_TRUE(dir.entries().empty()) << names[i];
	}
}

}  // namespace
}  // namespace wb
