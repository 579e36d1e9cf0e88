// wb_flight run as a user would: output formats, initial state, physical consistency of the
// summary, the ballistic closed form, and bad input (exit 2, one stderr line, no files).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "png_decode.h"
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
constexpr double kPi = 3.14159265358979323846;
const char* kHeader = "t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,Fx,Fy,Fz,Mx,My,Mz";
enum Col { T, X, Y, Z, QW, QX, QY, QZ, VX, VY, VZ, WX, WY, WZ, FX, FY, FZ, MX, MY, MZ };

// quaternion (w, x, y, z) product a * b
void qmul(const double a[4], const double b[4], double out[4])
{
	out[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
	out[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
	out[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
	out[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

// rotates v by the unit quaternion q (w, x, y, z): q v q*
void qrot(const double q[4], const double v[3], double out[3])
{
	const double p[4] = {0, v[0], v[1], v[2]}, qc[4] = {q[0], -q[1], -q[2], -q[3]};
	double t[4], r[4];
	qmul(q, p, t);
	qmul(t, qc, r);
	out[0] = r[1];
	out[1] = r[2];
	out[2] = r[3];
}

// one run that must succeed; returns the trajectory and summary
struct Flight {
	Csv csv;
	Json summary;
};

Flight fly(const TempDir& dir, std::vector<std::string> args)
{
	const ToolRun r = runTool("wb_flight", args, dir);
	EXPECT_EQ(r.exitCode, 0) << r.err;
	EXPECT_EQ(r.err, "");
	Flight f;
	f.csv = readCsv(dir.file("traj.csv"));
	f.summary = readJson(dir.file("summary.json"));
	return f;
}

// The default run writes the three default files; the CSV has the exact header, 20 cells per
// row, and starts at t = 0 with the initial state: centroid (0, H, 0), at rest, q0 = q(+Z, -alpha0).
TEST(FlightCli, DefaultRunCsvHeaderAndInitialState)
{
	TempDir dir("wb_flight_default");
	const Flight f = fly(dir, {});
	std::vector<std::string> e = dir.entries();
	std::sort(e.begin(), e.end());
	EXPECT_EQ(e, (std::vector<std::string>{"plot.png", "summary.json", "traj.csv"}));
	EXPECT_EQ(f.csv.header, kHeader);
	ASSERT_GT(f.csv.rows.size(), 100u);
	for (std::size_t i = 0; i < f.csv.rows.size(); ++i) {
		ASSERT_EQ(f.csv.cellCounts[i], 20u) << "row " << i;
		for (double v : f.csv.rows[i]) ASSERT_TRUE(std::isfinite(v)) << "row " << i;
	}
	const std::vector<double>& r0 = f.csv.rows[0];
	EXPECT_EQ(r0[T], 0.0);
	EXPECT_EQ(r0[X], 0.0);
	EXPECT_EQ(r0[Y], 10.0);
	EXPECT_EQ(r0[Z], 0.0);
	for (int k : {VX, VY, VZ, WX, WY, WZ}) EXPECT_EQ(r0[k], 0.0) << k;
	// theta0 = -alpha0 = -30 deg about +Z: q = (cos(-15 deg), 0, 0, sin(-15 deg))
	EXPECT_NEAR(r0[QW], std::cos(15 * kPi / 180), 1e-15);
	EXPECT_NEAR(r0[QX], 0.0, 1e-15);
	EXPECT_NEAR(r0[QY], 0.0, 1e-15);
	EXPECT_NEAR(r0[QZ], -std::sin(15 * kPi / 180), 1e-15);
	// rows one step apart, strictly increasing time
	for (std::size_t i = 1; i + 1 < f.csv.rows.size(); ++i) EXPECT_NEAR(f.csv.rows[i][T], i * 1e-3, 1e-9);
	// the PNG exists and has its signature and the documented size (1200 x 900)
	const std::string png = testing_tools::readText(dir.file("plot.png"));
	ASSERT_GT(png.size(), 24u);
	EXPECT_EQ(png.substr(1, 3), "PNG");
	auto be32 = [&](std::size_t o) {
		return (unsigned(std::uint8_t(png[o])) << 24) | (unsigned(std::uint8_t(png[o + 1])) << 16) |
		       (unsigned(std::uint8_t(png[o + 2])) << 8) | unsigned(std::uint8_t(png[o + 3]));
	};
	EXPECT_EQ(be32(16), 1200u);
	EXPECT_EQ(be32(20), 900u);
}

// The load of the t = 0 row is the QS2 load of the plate at rest (docs/models/qs2.md, Eqs 26-28
// with the section-4 ESTIMATE defaults at omega* = 0): alpha = alpha0 = +30 deg (theta0 = -30 deg,
// beta = 0), q = rho U^2 / 2 = 245 Pa,
// C_D = 0.63 - sqrt(2) 0.41 cos(2 alpha), C_L = sqrt(2) 0.49 sin(2 alpha), C_M = -sqrt(2) 0.0625 sin(2 alpha).
// Drag along +X, lift along Z x w = +Y: upward for alpha0 > 0.
TEST(FlightCli, FirstRowLoadIsTheQs2LoadOfTheInitialState)
{
	TempDir dir("wb_flight_load");
	const Flight f = fly(dir, {"--duration", "0.01"});
	ASSERT_GE(f.csv.rows.size(), 2u);
	const std::vector<double>& r0 = f.csv.rows[0];
	const double a = 30 * kPi / 180, qA = 0.5 * 1.225 * 400 * 1.0;
	const double cd = 0.63 - std::sqrt(2.0) * 0.41 * std::cos(2 * a);
	const double cl = std::sqrt(2.0) * 0.49 * std::sin(2 * a);
	const double cm = -std::sqrt(2.0) * 0.0625 * std::sin(2 * a);
	EXPECT_NEAR(r0[FX], qA * cd, 1e-9 * qA);
	EXPECT_NEAR(r0[FY], qA * cl, 1e-9 * qA);
	EXPECT_NEAR(r0[MZ], qA * 1.0 * cm, 1e-9 * qA);
	EXPECT_GT(r0[FY], 0.0);  // upward lift
	EXPECT_EQ(r0[FZ], 0.0);
	// the velocity after the first step is (F + m g) dt / m (one symplectic Euler step)
	const std::vector<double>& r1 = f.csv.rows[1];
	EXPECT_NEAR(r1[VX], r0[FX] * 1e-3 / 3.0, 1e-12);
	EXPECT_NEAR(r1[VY], (r0[FY] - 3.0 * kG) * 1e-3 / 3.0, 1e-12);
	// the run stopped by duration: not landed, impact null, flight_time = duration
	EXPECT_FALSE(f.summary["landed"].asBool());
	EXPECT_TRUE(f.summary["impact"].isNull());
	EXPECT_NEAR(f.summary["flight_time"].asNumber(), 0.01, 1e-12);
	EXPECT_NEAR(f.csv.rows.back()[T], 0.01, 1e-12);
}

// Summary keys and values: the reference plate's groups (docs/models/conventions.md: K = 8.33,
// Fr_L = 6.39, D = 11.99), flight_time = impact t, and the impact energy and momentum equal
// m |v|^2 / 2 + w.I w / 2 and m |v| of the CSV row at the impact time.
TEST(FlightCli, SummaryIsPhysicallyConsistent)
{
	TempDir dir("wb_flight_summary");
	const Flight f = fly(dir, {"--alpha0", "60"});
	const Json& s = f.summary;
	for (const char* k : {"K", "Fr_L", "D", "flight_time", "landed", "impact", "flight_mode", "omega_star_mean", "model",
	                      "coefficients", "inputs"})
		EXPECT_TRUE(s.has(k)) << k;
	EXPECT_NEAR(s["K"].asNumber(), 8.33, 0.01);
	EXPECT_NEAR(s["Fr_L"].asNumber(), 6.39, 0.005);
	EXPECT_NEAR(s["D"].asNumber(), 11.99, 0.005);
	EXPECT_EQ(s["model"].asString(), "qs2");
	EXPECT_TRUE(s["coefficients"]["estimate"].asBool());
	ASSERT_TRUE(s["landed"].asBool());
	const Json& im = s["impact"];
	for (const char* k : {"t", "x", "y", "z", "speed", "kinetic_energy", "momentum"}) EXPECT_TRUE(im.has(k)) << k;
	EXPECT_EQ(s["flight_time"].asNumber(), im["t"].asNumber());
	const std::string mode = s["flight_mode"].asString();
	EXPECT_TRUE(mode == "flutter" || mode == "transition" || mode == "autorotation" || mode == "spin3d" ||
	            mode == "undetermined")
	    << mode;
	EXPECT_GE(s["omega_star_mean"].asNumber(), 0.0);

	// the row at the impact time holds the impact state
	const std::vector<double>* row = nullptr;
	for (const auto& r : f.csv.rows)
		if (r[T] == im["t"].asNumber()) row = &r;
	ASSERT_NE(row, nullptr);
	const std::vector<double>& r = *row;
	EXPECT_EQ(im["x"].asNumber(), r[X]);
	EXPECT_EQ(im["y"].asNumber(), r[Y]);
	const double m = 3.0, L = 1.0, W = 1.0, th = 0.0254;
	const double speed = std::sqrt(r[VX] * r[VX] + r[VY] * r[VY] + r[VZ] * r[VZ]);
	EXPECT_NEAR(im["speed"].asNumber(), speed, 1e-12 * speed);
	EXPECT_NEAR(im["momentum"].asNumber(), m * speed, 1e-12 * m * speed);
	// rotational energy in the body frame: w_P = R^T w_W, I = m/12 (t^2+W^2, L^2+W^2, L^2+t^2)
	const double q[4] = {r[QW], r[QX], r[QY], r[QZ]}, qc[4] = {r[QW], -r[QX], -r[QY], -r[QZ]};
	const double w[3] = {r[WX], r[WY], r[WZ]};
	double wP[3];
	qrot(qc, w, wP);
	const double I[3] = {m * (th * th + W * W) / 12, m * (L * L + W * W) / 12, m * (L * L + th * th) / 12};
	const double ke = 0.5 * m * speed * speed + 0.5 * (I[0] * wP[0] * wP[0] + I[1] * wP[1] * wP[1] + I[2] * wP[2] * wP[2]);
	EXPECT_NEAR(im["kinetic_energy"].asNumber(), ke, 1e-9 * ke);
	// it landed: the lowest corner is within a step's travel of the ground
	(void)q;
	EXPECT_LT(im["y"].asNumber(), 10.0);
	EXPECT_GT(im["x"].asNumber(), 0.0);  // carried downwind
}

// --every N keeps steps 0, N, 2N, ... and the final state; the kept rows equal those of --every 1.
TEST(FlightCli, EveryNthStepAndFinalRow)
{
	TempDir d1("wb_flight_every1"), d7("wb_flight_every7");
	const Flight a = fly(d1, {"--duration", "0.5"});
	const Flight b = fly(d7, {"--duration", "0.5", "--every", "7"});
	const long steps = static_cast<long>(a.summary["steps"].asNumber());
	ASSERT_EQ(a.csv.rows.size(), static_cast<std::size_t>(steps + 1));
	const std::size_t expected = static_cast<std::size_t>(steps / 7 + 1 + (steps % 7 != 0 ? 1 : 0));
	ASSERT_EQ(b.csv.rows.size(), expected);
	for (std::size_t i = 0; i + 1 < b.csv.rows.size(); ++i) EXPECT_EQ(b.csv.rows[i], a.csv.rows[7 * i]) << i;
	EXPECT_EQ(b.csv.rows.back(), a.csv.rows.back());
}

// --model none is ballistic: no aerodynamic load, no rotation, no drift, and the first contact
// comes when the lowest point, (L/2)|sin alpha0| + (t/2)|cos alpha0| below the centroid, reaches
// the ground: t_fall = sqrt(2 (H - d) / g), within 2 dt (symplectic Euler and contact detection).
TEST(FlightCli, BallisticFallTimeMatchesClosedForm)
{
	for (double alpha0 : {0.0, 30.0, 90.0}) {
		TempDir dir("wb_flight_ballistic");
		const double H = 5.0, dt = 1e-3;
		const Flight f = fly(dir, {"--model", "none", "--alpha0", std::to_string(alpha0), "--height", "5"});
		const double a = alpha0 * kPi / 180;
		const double d = 0.5 * std::fabs(std::sin(a)) + 0.5 * 0.0254 * std::fabs(std::cos(a));
		const double tFall = std::sqrt(2 * (H - d) / kG);
		ASSERT_TRUE(f.summary["landed"].asBool()) << alpha0;
		EXPECT_NEAR(f.summary["flight_time"].asNumber(), tFall, 2 * dt) << alpha0;
		EXPECT_EQ(f.summary["impact"]["x"].asNumber(), 0.0);
		EXPECT_NEAR(f.summary["impact"]["speed"].asNumber(), kG * tFall, 2 * kG * dt);
		EXPECT_EQ(f.summary["omega_star_mean"].asNumber(), 0.0);
		for (std::size_t i = 0; i + 1 < f.csv.rows.size(); ++i) {
			const std::vector<double>& r = f.csv.rows[i];
			for (int k : {FX, FY, FZ, MX, MY, MZ, WX, WY, WZ, VX, VZ}) ASSERT_EQ(r[k], 0.0) << "row " << i << " col " << k;
		}
	}
}

// Tachikawa similarity through the tool (docs/models/conventions.md): a plate 4 times larger in every
// length, in a wind 2 times faster (same Fr_L), 64 times heavier (same K and D), released 4 times
// higher with a step 2 times longer, flies the same dimensionless flight: the summary's groups,
// t*, Kx* and Kt* at landing and omega* agree to rounding.
TEST(FlightCli, DimensionlessSummaryIsScaleInvariant)
{
	TempDir d1("wb_flight_sim1"), d4("wb_flight_sim4");
	const Flight a = fly(d1, {"--alpha0", "40"});
	const Flight b = fly(d4, {"--alpha0", "40", "--length", "4", "--width", "4", "--thickness", "0.1016", "--mass", "192",
	                          "--wind", "40", "--height", "40", "--dt", "2e-3"});
	for (const char* k : {"K", "Fr_L", "D", "t_star", "Kt_star_end", "Kx_star_end", "omega_star_mean"})
		EXPECT_NEAR(b.summary[k].asNumber(), a.summary[k].asNumber(), 1e-6 * std::fabs(a.summary[k].asNumber()) + 1e-9) << k;
	EXPECT_EQ(a.summary["steps"].asNumber(), b.summary["steps"].asNumber());
	EXPECT_EQ(a.summary["flight_mode"].asString(), b.summary["flight_mode"].asString());
	// the trajectories in x / L against t U / L, row by row
	ASSERT_EQ(a.csv.rows.size(), b.csv.rows.size());
	for (std::size_t i = 0; i < a.csv.rows.size(); i += 97) {
		EXPECT_NEAR(b.csv.rows[i][T] * 40 / 4, a.csv.rows[i][T] * 20 / 1, 1e-9) << i;
		EXPECT_NEAR(b.csv.rows[i][X] / 4, a.csv.rows[i][X], 1e-6 * (1 + std::fabs(a.csv.rows[i][X]))) << i;
		EXPECT_NEAR(b.csv.rows[i][Y] / 4, a.csv.rows[i][Y], 1e-6 * (1 + std::fabs(a.csv.rows[i][Y]))) << i;
	}
}

// In 3D the yaw turns the pitched plate about world +Y: q0 = q(+Y, yaw) q(+Z, -alpha0).
TEST(FlightCli, YawedInitialOrientationForQs3d)
{
	TempDir dir("wb_flight_yaw");
	const Flight f = fly(dir, {"--model", "qs3d", "--alpha0", "20", "--yaw", "35", "--duration", "0.05"});
	const double h1 = -10 * kPi / 180, h2 = 17.5 * kPi / 180;
	const double qz[4] = {std::cos(h1), 0, 0, std::sin(h1)}, qy[4] = {std::cos(h2), 0, std::sin(h2), 0};
	double q[4];
	qmul(qy, qz, q);
	const std::vector<double>& r0 = f.csv.rows.at(0);
	for (int k = 0; k < 4; ++k) EXPECT_NEAR(r0[QW + k], q[k], 1e-15) << k;
	// the plate normal (body y) is in world the image of +Y: check one consequence, it leans downwind
	const double ey[3] = {0, 1, 0};
	double n[3];
	qrot(q, ey, n);
	EXPECT_GT(n[0], 0.0);
}

// Each bad input: exit 2, exactly one line on stderr naming the option, and no files at all.
TEST(FlightCli, BadInputExitsTwoWithOneLineAndNoFiles)
{
	const std::string badCoeffPath = "bad_coefficients.txt";
	struct Case {
		std::vector<std::string> args;
		std::string mustName;
	};
	const std::vector<Case> cases = {
	    {{"--length", "0"}, "--length"},
	    {{"--width", "-1"}, "--width"},
	    {{"--thickness", "0"}, "--thickness"},
	    {{"--mass", "-3"}, "--mass"},
	    {{"--mass", "nan"}, "--mass"},
	    {{"--mass", "3kg"}, "--mass"},
	    {{"--wind", "0"}, "--wind"},
	    {{"--air-density", "inf"}, "--air-density"},
	    {{"--model", "qs9"}, "model"},
	    {{"--coefficients", "does_not_exist.csv"}, "--coefficients"},
	    {{"--dt", "0.01"}, "--dt"},         // (pi/4) / (4 * 20 / 1) = 9.8e-3 s
	    {{"--dt", "0"}, "--dt"},
	    // passes the a-priori bound, but a 10 g plate spins past pi/4 per step at once: the
	    // plugin's rotation guard (wb::SimulationError) is reported as a --dt error
	    {{"--mass", "0.01", "--dt", "9.5e-3"}, "--dt"},
	    {{"--every", "0"}, "--every"},
	    {{"--every", "1.5"}, "--every"},
	    {{"--duration", "0"}, "--duration"},
	    {{"--duration", "-1"}, "--duration"},
	    {{"--height", "0.02"}, "--height"},  // below the thickness
	    {{"--height", "0.3", "--alpha0", "90"}, "--height"},  // broadside plate would start in the ground
	    {{"--alpha0", "181"}, "--alpha0"},
	    {{"--alpha0", "-180.5"}, "--alpha0"},
	    {{"--yaw", "10"}, "--yaw"},          // qs2 is planar
	    {{"--yaw", "10", "--model", "qs1"}, "--yaw"},
	    {{"--bogus", "1"}, "--bogus"},
	    {{"--mass"}, "--mass"},
	    {{"positional"}, "positional"},
	    {{"--out", "no_such_dir/traj.csv"}, "--out"},
	    {{"--plot", "no_such_dir/plot.png"}, "--plot"},
	    {{"--summary", "traj.csv"}, "--summary"},
	    {{"--mass", "1", "--mass", "2"}, "--mass"},
	    {{"--mass", "1e999"}, "--mass"},
	    {{"--v0", "1,2"}, "--v0"},
	    {{"--v0", "1,2,3,4"}, "--v0"},
	    {{"--v0", "a,b,c"}, "--v0"},
	    {{"--v0", "1,nan,0"}, "--v0"},
	    {{"--v0", "0,0,1"}, "--v0"},                     // qs2 is planar
	    {{"--v0", "0,0,1", "--model", "qs1"}, "--v0"},
	    {{"--v0"}, "--v0"},
	    {{"--omega0", ""}, "--omega0"},
	    {{"--omega0", "1,0,0"}, "--omega0"},             // qs2 turns about Z only
	    {{"--omega0", "0,2,0", "--model", "qs1"}, "--omega0"},
	    {{"--omega0", "0,0,1e999"}, "--omega0"},
	    {{"--gravity", "-1"}, "--gravity"},
	    {{"--gravity", "nan"}, "--gravity"},
	    {{"--gravity", "9.81m/s2"}, "--gravity"},
	    // a spin of 1000 rad/s needs dt < (pi/4) / 1000 s
	    {{"--omega0", "0,0,1000"}, "--dt"},
	};
	for (const Case& c : cases) {
		TempDir dir("wb_flight_bad");
		const ToolRun r = runTool("wb_flight", c.args, dir);
		std::string argText;
		for (const std::string& a : c.args) argText += a + " ";
		EXPECT_EQ(r.exitCode, 2) << argText << "\n" << r.err;
		ASSERT_FALSE(r.err.empty()) << argText;
		EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << argText << "\n" << r.err;
		EXPECT_EQ(r.err.back(), '\n') << argText;
		EXPECT_NE(r.err.find(c.mustName), std::string::npos) << argText << "\n" << r.err;
		EXPECT_TRUE(dir.entries().empty()) << argText << ": left " << dir.entries().size() << " file(s)";
	}
}

// An unparsable coefficient table is rejected naming the option and the line, and nothing is written.
TEST(FlightCli, UnparsableCoefficientFileNamesTheLine)
{
	TempDir dir("wb_flight_badcoef");
	{
		std::ofstream out(dir.file("coef.csv"));
		out << "omega_star,CD_mean,CL_mean,CM_mean,CD_rms,CL_rms,CM_rms\n"
		    << "0,0.63,0,0.04,0.75,0.49,0.0745\n"
		    << "0.5,0.9,zero,0.03,1.0,0.7,0.07\n";
	}
	const ToolRun r = runTool("wb_flight", {"--coefficients", "coef.csv"}, dir);
	EXPECT_EQ(r.exitCode, 2) << r.err;
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	EXPECT_NE(r.err.find("--coefficients"), std::string::npos) << r.err;
	EXPECT_NE(r.err.find("line 3"), std::string::npos) << r.err;  // the bad line
	EXPECT_EQ(dir.entries(), std::vector<std::string>{"coef.csv"});
}

TEST(FlightCli, HelpPrintsUsageAndWritesNothing)
{
	TempDir dir("wb_flight_help");
	const ToolRun r = runTool("wb_flight", {"--help"}, dir);
	EXPECT_EQ(r.exitCode, 0);
	EXPECT_EQ(r.err, "");
	for (const char* o : {"--model", "--alpha0", "--yaw", "--wind", "--length", "--width", "--thickness", "--mass",
	                      "--air-density", "--height", "--dt", "--duration", "--every", "--coefficients", "--out",
	                      "--summary", "--plot", "--v0", "--omega0", "--gravity", "--version", "--help"})
		EXPECT_NE(r.out.find(o), std::string::npos) << o;
	// each option with its value, unit, range and default; the step bound and its derivation
	for (const char* part : {"--mass M", "mass [kg], > 0 (default 3)", "--v0 VX,VY,VZ",
	                         "initial centroid velocity [m/s], each component finite (default 0,0,0)",
	                         "--omega0 WX,WY,WZ", "[rad/s]", "--gravity G", "[m/s^2], >= 0 (default 9.81)",
	                         "in [-180, 180] (default 30)", "one of none, qs1, qs2, qs3d, cfd (default qs2)",
	                         "dt < (pi/4) / omega_max", "V_t = sqrt(2 m G / (rho A", "Option Group: Release",
	                         "Option Group: Coupled CFD", "--cells-per-length N", "--box LX,LY,LZ", "--hold S"})
		EXPECT_NE(r.out.find(part), std::string::npos) << part << "\n" << r.out;
	EXPECT_TRUE(dir.entries().empty());
	// help acts as soon as it is read: a bad value beside it is not reported
	const ToolRun r2 = runTool("wb_flight", {"--mass", "-1", "--help"}, dir);
	EXPECT_EQ(r2.exitCode, 0) << r2.err;
	EXPECT_EQ(r2.out, r.out);
	EXPECT_TRUE(dir.entries().empty());
}

// --version prints one line and exits; the summary records the same version and the command line
TEST(FlightCli, VersionAndCommandLineAreRecorded)
{
	TempDir dir("wb_flight_version");
	const ToolRun v = runTool("wb_flight", {"--version"}, dir);
	EXPECT_EQ(v.exitCode, 0);
	EXPECT_EQ(v.err, "");
	ASSERT_EQ(std::count(v.out.begin(), v.out.end(), '\n'), 1) << v.out;
	ASSERT_EQ(v.out.rfind("wb_flight ", 0), 0u) << v.out;
	const std::string version = v.out.substr(10, v.out.size() - 11);
	EXPECT_FALSE(version.empty());
	EXPECT_EQ(version.find(' '), std::string::npos) << version;
	EXPECT_TRUE(dir.entries().empty());
	const ToolRun r = runTool("wb_flight", {"--duration", "0.01", "--summary", "my summary.json", "--mass=2.5"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const Json s = readJson(dir.file("my summary.json"));
	EXPECT_EQ(s["version"].asString(), version);
	EXPECT_EQ(s["command_line"].asString(),
	          std::string(WB_BIN_DIR) + "/wb_flight --duration 0.01 --summary 'my summary.json' --mass=2.5");
	EXPECT_EQ(s["inputs"]["mass"].asNumber(), 2.5);
}

TEST(FlightCli, UnknownOptionListsTheKnownOnes)
{
	TempDir dir("wb_flight_unknown");
	const ToolRun r = runTool("wb_flight", {"--mas", "3"}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	EXPECT_EQ(r.err.rfind("wb_flight: unknown option --mas: known options are --model, --coefficients,", 0), 0u) << r.err;
	for (const char* o : {"--mass", "--v0", "--omega0", "--gravity", "--out", "--help", "--version"})
		EXPECT_NE(r.err.find(o), std::string::npos) << o;
	EXPECT_TRUE(dir.entries().empty());
}

// --v0 and --omega0 set the release state (world frame); with --model none the flight is the
// closed-form projectile: x = vx t, z = vz t, and the spin about a principal axis stays constant.
TEST(FlightCli, InitialVelocityAndSpinGiveTheProjectile)
{
	TempDir dir("wb_flight_v0");
	const double vx = 3.0, vy = 4.0, vz = -1.5, w = 2.0, H = 5.0, dt = 1e-3;
	const Flight f = fly(dir, {"--model", "none", "--alpha0", "0", "--height", "5", "--v0", "3,4,-1.5", "--omega0",
	                           "0,2,0"});
	const std::vector<double>& r0 = f.csv.rows.at(0);
	EXPECT_EQ(r0[VX], vx);
	EXPECT_EQ(r0[VY], vy);
	EXPECT_EQ(r0[VZ], vz);
	EXPECT_EQ(r0[WX], 0.0);
	EXPECT_EQ(r0[WY], w);
	EXPECT_EQ(r0[WZ], 0.0);
	ASSERT_TRUE(f.summary["landed"].asBool());
	for (std::size_t i = 0; i + 1 < f.csv.rows.size(); ++i) {
		const std::vector<double>& r = f.csv.rows[i];
		ASSERT_NEAR(r[X], vx * r[T], 1e-9) << i;
		ASSERT_NEAR(r[Z], vz * r[T], 1e-9) << i;
		ASSERT_NEAR(r[VY], vy - kG * r[T], 1e-9) << i;
		// spin about the plate normal (a principal axis): constant
		ASSERT_NEAR(r[WY], w, 1e-9) << i;
		ASSERT_NEAR(r[WX], 0.0, 1e-9) << i;
	}
	// the lowest point of the flat plate, t/2 below the centroid, reaches the ground at
	// H - t/2 + vy t - g t^2 / 2 = 0
	const double d = 0.5 * 0.0254;
	const double tFall = (vy + std::sqrt(vy * vy + 2 * kG * (H - d))) / kG;
	EXPECT_NEAR(f.summary["flight_time"].asNumber(), tFall, 2 * dt);
	const Json& in = f.summary["inputs"];
	ASSERT_EQ(in["v0"].size(), 3u);
	ASSERT_EQ(in["omega0"].size(), 3u);
	for (std::size_t k = 0; k < 3; ++k) {
		EXPECT_EQ(in["v0"][k].asNumber(), (std::vector<double>{vx, vy, vz})[k]) << k;
		EXPECT_EQ(in["omega0"][k].asNumber(), (std::vector<double>{0, w, 0})[k]) << k;
	}
}

// --gravity G: the world's gravity is (0, -G, 0) and the groups use it (docs/models/conventions.md:
// K = rho U^2 A / (2 m G), Fr_L = U / sqrt(G L), t* = G t / U)
TEST(FlightCli, GravityOptionSetsTheFallAndTheGroups)
{
	TempDir dir("wb_flight_gravity");
	const double G = 3.0, H = 5.0, dt = 1e-3;
	const Flight f = fly(dir, {"--model", "none", "--alpha0", "0", "--height", "5", "--gravity", "3"});
	const double tFall = std::sqrt(2 * (H - 0.5 * 0.0254) / G);
	ASSERT_TRUE(f.summary["landed"].asBool());
	EXPECT_NEAR(f.summary["flight_time"].asNumber(), tFall, 2 * dt);
	EXPECT_NEAR(f.summary["impact"]["vy"].asNumber(), -G * tFall, 2 * G * dt);
	const double K = 1.225 * 400 * 1.0 / (2 * 3.0 * G);
	EXPECT_NEAR(f.summary["K"].asNumber(), K, 1e-12 * K);
	EXPECT_NEAR(f.summary["Fr_L"].asNumber(), 20 / std::sqrt(G), 1e-12);
	const double t = f.summary["flight_time"].asNumber();
	EXPECT_NEAR(f.summary["t_star"].asNumber(), G * t / 20, 1e-12);
	EXPECT_NEAR(f.summary["Kt_star_end"].asNumber(), K * G * t / 20, 1e-9);
	EXPECT_EQ(f.summary["inputs"]["gravity"].asNumber(), 3.0);
}

// Without gravity K, Fr_L, t*, Kt* and Kx* are undefined: null in the summary, never inf or NaN;
// D is kept. A plate moving with the wind feels no load and coasts: y stays H.
TEST(FlightCli, ZeroGravityReportsTheScaledGroupsAsNull)
{
	TempDir dir("wb_flight_g0");
	const Flight f = fly(dir, {"--gravity", "0", "--duration", "0.5", "--v0", "20,0,0"});
	const Json& s = f.summary;
	for (const char* k : {"K", "Fr_L", "t_star", "Kt_star_end", "Kx_star_end"}) EXPECT_TRUE(s[k].isNull()) << k;
	EXPECT_NEAR(s["D"].asNumber(), 11.99, 0.005);
	EXPECT_FALSE(s["landed"].asBool());
	for (const auto& r : f.csv.rows) {
		ASSERT_EQ(r[Y], 10.0);
		ASSERT_EQ(r[VX], 20.0);
		ASSERT_EQ(r[FX], 0.0);
	}
	// a plate released at rest is carried by the drag alone: the plot and summary are still written
	TempDir dir2("wb_flight_g0_rest");
	const Flight g = fly(dir2, {"--gravity", "0", "--duration", "0.5"});
	EXPECT_TRUE(g.summary["K"].isNull());
	EXPECT_GT(g.csv.rows.back()[X], 0.0);
	const std::string png = testing_tools::readText(dir2.file("plot.png"));
	ASSERT_GT(png.size(), 8u);
	EXPECT_EQ(png.substr(1, 3), "PNG");
}

// A planar model refuses an out-of-plane start naming the option; qs3d takes it.
TEST(FlightCli, PlanarModelsNeedAPlanarStart)
{
	for (const char* model : {"qs1", "qs2"}) {
		for (const std::vector<std::string>& extra : std::vector<std::vector<std::string>>{
		         {"--v0", "1,2,0.5"}, {"--omega0", "0.1,0,1"}, {"--omega0", "0,-0.1,1"}}) {
			TempDir dir("wb_flight_planar");
			std::vector<std::string> args = {"--model", model};
			args.insert(args.end(), extra.begin(), extra.end());
			const ToolRun r = runTool("wb_flight", args, dir);
			EXPECT_EQ(r.exitCode, 2) << model << " " << extra[1];
			EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
			EXPECT_NE(r.err.find(extra[0] + " = " + extra[1]), std::string::npos) << r.err;
			EXPECT_NE(r.err.find(std::string("planar model ") + model), std::string::npos) << r.err;
			EXPECT_TRUE(dir.entries().empty());
		}
		TempDir ok("wb_flight_planar_ok");
		const Flight f = fly(ok, {"--model", model, "--v0", "1,2,0", "--omega0", "0,0,-3", "--duration", "0.01"});
		EXPECT_EQ(f.csv.rows.at(0)[WZ], -3.0);
	}
	TempDir dir("wb_flight_planar_3d");
	const Flight f = fly(dir, {"--model", "qs3d", "--v0", "1,2,0.5", "--omega0", "0.1,0,1", "--duration", "0.01"});
	EXPECT_EQ(f.csv.rows.at(0)[VZ], 0.5);
	EXPECT_EQ(f.csv.rows.at(0)[WX], 0.1);
}

// The step bound uses speeds the plate can reach (flight.h, StepBound): from 2000 m the default
// dt runs, the bound is the one of a 10 m release, and along the flight the relative speed stays
// below V_max and the rotation rate below omega_max = 4 V_max / L.
TEST(FlightCli, DefaultStepRunsFromTwoThousandMetres)
{
	struct Case {
		std::vector<std::string> args;
		double vMax;  // V_max of flight.h for this plate
	};
	const double vt30 = std::sqrt(2 * 30.0 * kG / (1.225 * 0.63));  // heavy plate: V_t above U
	for (const Case& k : {Case{{}, 20.0}, Case{{"--mass", "30"}, vt30}}) {
		TempDir dir("wb_flight_2000m");
		std::vector<std::string> args = {"--height", "2000", "--duration", "10", "--every", "5"};
		args.insert(args.end(), k.args.begin(), k.args.end());
		const Flight f = fly(dir, args);
		EXPECT_EQ(f.summary["steps"].asNumber(), 10000);
		double wMax = 0, wRate = 0;
		for (const auto& r : f.csv.rows) {
			wMax = std::max(wMax, std::sqrt((20 - r[VX]) * (20 - r[VX]) + r[VY] * r[VY] + r[VZ] * r[VZ]));
			wRate = std::max(wRate, std::sqrt(r[WX] * r[WX] + r[WY] * r[WY] + r[WZ] * r[WZ]));
		}
		EXPECT_LE(wMax, k.vMax * (1 + 1e-12)) << k.vMax;
		EXPECT_LE(wRate, 4 * k.vMax / 1.0) << k.vMax;
		EXPECT_LT(wRate * 1e-3, kPi / 4);
		// the reference plate falls at a few m/s, far below the free-fall speed sqrt(2 g H) = 198 m/s
		if (k.args.empty()) {
			EXPECT_GT(f.csv.rows.back()[VY], -10.0);
		}
	}
	// refused above the same bound at 10 m and at 2000 m
	std::string messages[2];
	int i = 0;
	for (const char* H : {"10", "2000"}) {
		TempDir dir("wb_flight_2000m_dt");
		const ToolRun r = runTool("wb_flight", {"--height", H, "--dt", "0.0099"}, dir);
		EXPECT_EQ(r.exitCode, 2);
		EXPECT_NE(r.err.find("--dt = 0.0099 s is out of range: must be in (0, 0.00981747704246810"), std::string::npos)
		    << r.err;
		messages[i++] = r.err;
		EXPECT_TRUE(dir.entries().empty());
	}
	EXPECT_EQ(messages[0], messages[1]);
}

// the pixels of the plot's crosswind colour (230, 120, 0) in its left half: the trajectory and
// velocity panels, where only the crosswind drift z and w/U use it
int crosswindInkLeftHalf(const std::string& png)
{
	const testing_tools::DecodedPng d = testing_tools::decodePng(png);
	int n = 0;
	for (int y = 0; y < d.height; ++y)
		for (int x = 0; x < d.width / 2; ++x)
		{
			const Rgb c = d.at(x, y);
			n += c.r == 230 && c.g == 120 && c.b == 0;
		}
	return n;
}

TEST(FlightCli, PlotShowsCrosswindDriftOnlyForFlightsLeavingThePlane)
{
	TempDir planar("wb_flight_plot"), spatial("wb_flight_plot");
	ToolRun r = runTool("wb_flight", {"--duration", "1"}, planar);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	r = runTool("wb_flight", {"--model", "qs3d", "--yaw", "30", "--duration", "1"}, spatial);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	EXPECT_EQ(crosswindInkLeftHalf(testing_tools::readText(planar.file("plot.png"))), 0);
	EXPECT_GT(crosswindInkLeftHalf(testing_tools::readText(spatial.file("plot.png"))), 300);
}

}  // namespace
}  // namespace wb
