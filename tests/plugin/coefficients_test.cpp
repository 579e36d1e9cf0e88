// Static flat-plate coefficients (docs/models/static-coefficients.md) and the rotating-plate tables.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "qs_test_util.h"
#include "windborne/coefficients.h"
#include "windborne/errors.h"

namespace wb {
namespace {

using namespace test;  // the helpers of qs_test_util.h

// the worked check of docs/models/static-coefficients.md: reference plate at rest, theta = 30 deg, U = 20 m/s
TEST(StaticCoefficients, WorkedCase)
{
	const double alpha = wrapAngle(0.0 - deg(30));
	EXPECT_NEAR(alpha, -deg(30), 1e-15);
	expectRel(normalForceCoefficient(alpha), 0.7498, 1e-3, "C_N");
	const PlateCoefficients c = staticCoefficients(alpha);
	expectRel(c.cd, 0.3749, 1e-3, "C_D");
	expectRel(c.cl, -0.6494, 1e-3, "C_L");
	expectRel(c.cm, 0.0874, 1e-3, "C_M");

	// vector form on the plate itself
	PlateGeometry g;
	const BodyState s = test::planarState(deg(30));
	const StaticPlateLoad L = staticPlateLoad(btVector3(20, 0, 0), s.R_WP, g, kRho);
	expectRel(0.5 * kRho * 400, 245.0, 1e-3, "q");
	expectRel(L.F_W.x(), 91.85, 1e-3, "F_x");
	expectRel(L.F_W.y(), -159.09, 1e-3, "F_y");
	expectRel(L.F_W.y() - 3.0 * 9.81, -188.52, 1e-3, "F_y with weight");
	expectRel(L.M_W.z(), 21.42, 1e-3, "M_z");
	EXPECT_NEAR(L.F_W.z(), 0.0, 1e-12);
	EXPECT_NEAR(L.M_W.x(), 0.0, 1e-12);
	EXPECT_NEAR(L.M_W.y(), 0.0, 1e-12);
	// the centre of pressure sits toward the upwind (lower, -X) edge
	EXPECT_LT(L.r_cp_W.x(), 0.0);
	EXPECT_LT(L.r_cp_W.y(), 0.0);
}

// the vector form and the 2D projections agree at every angle
TEST(StaticCoefficients, VectorFormEqualsProjections)
{
	PlateGeometry g;
	const double qA = 0.5 * kRho * 400 * g.area();
	for (double aDeg = -179; aDeg <= 180; aDeg += 7)
	{
		const BodyState s = test::stateForAlpha(deg(aDeg));
		const StaticPlateLoad L = staticPlateLoad(btVector3(20, 0, 0), s.R_WP, g, kRho);
		const PlateCoefficients c = staticCoefficients(deg(aDeg));
		EXPECT_NEAR(L.F_W.x() / qA, c.cd, 1e-13) << aDeg;
		EXPECT_NEAR(L.F_W.y() / qA, c.cl, 1e-13) << aDeg;
		EXPECT_NEAR(L.M_W.z() / (qA * g.length), c.cm, 1e-13) << aDeg;
		// the moment turns the plate broadside: C_M has the sign of -sin 2 alpha
		if (std::fabs(std::fabs(aDeg) - 90) > 1 && std::fabs(aDeg) > 1 && std::fabs(aDeg) < 179)
		{
			EXPECT_GT(-c.cm * std::sin(2 * deg(aDeg)), 0.0) << aDeg;
		}
	}
}

// broadside: C_N = C_N90, F = q A C_N90 along the wind, no moment
TEST(StaticCoefficients, Broadside)
{
	for (double cn90 : {1.17, 1.98})
	{
		EXPECT_NEAR(normalForceCoefficient(deg(90), cn90), cn90, 1e-15);
		EXPECT_NEAR(normalForceCoefficient(deg(-90), cn90), cn90, 1e-15);
		EXPECT_NEAR(staticCoefficients(deg(90), cn90).cd, cn90, 1e-15);
		EXPECT_NEAR(staticCoefficients(deg(90), cn90).cl, 0, 1e-15);
		EXPECT_NEAR(staticCoefficients(deg(90), cn90).cm, 0, 1e-15);
		PlateGeometry g;
		const BodyState s = test::stateForAlpha(deg(90));
		const StaticPlateLoad L = staticPlateLoad(btVector3(20, 0, 0), s.R_WP, g, kRho, cn90);
		EXPECT_NEAR(L.F_W.x(), 0.5 * kRho * 400 * g.area() * cn90, 1e-10);
		EXPECT_NEAR(L.M_W.length(), 0.0, 1e-10);
	}
	EXPECT_EQ(normalForceCoefficient(0.0), 0.0);
	EXPECT_EQ(normalForceCoefficient(kPi), normalForceCoefficient(kPi));  // finite, no 0/0
	EXPECT_NEAR(centreOfPressureRatio(0.0), 0.1875, 1e-15);             // 0.75/4
	EXPECT_NEAR(centreOfPressureRatio(deg(90)), 0.0, 1e-16);
}

// wind exactly along the normal in an arbitrary orientation: no in-plane part, r_cp = 0, no NaN
TEST(StaticCoefficients, WindAlongNormal)
{
	PlateGeometry g;
	btMatrix3x3 R;
	R.setRotation(btQuaternion(btVector3(1, 2, 3).normalized(), 0.9));
	const btVector3 n = R.getColumn(1);
	const StaticPlateLoad L = staticPlateLoad(-15.0 * n, R, g, kRho);
	EXPECT_EQ(L.r_cp_W, btVector3(0, 0, 0));
	EXPECT_EQ(L.M_W, btVector3(0, 0, 0));
	EXPECT_NEAR((L.F_W + 0.5 * kRho * 225 * 1.17 * n).length(), 0.0, 1e-10);
}

TEST(StaticCoefficients, MirrorSymmetry)
{
	for (double aDeg = -180; aDeg <= 180; aDeg += 3.7)
	{
		const PlateCoefficients c = staticCoefficients(deg(aDeg)), d = staticCoefficients(-deg(aDeg));
		test::expectMirrorCoefficients(c, d, 1e-15);
	}
}

// Cbar_Ds = 0.631 for C_N90 = 1.17 (docs/models/static-coefficients.md), and an independent midpoint sum
TEST(StaticCoefficients, MeanStaticDrag)
{
	EXPECT_NEAR(meanStaticDrag(1.17), 0.631, 0.0005);
	const int N = 200000;
	double sumD = 0, sumL = 0, sumM = 0;
	for (int k = 0; k < N; ++k)
	{
		const PlateCoefficients c = staticCoefficients(-kPi + 2 * kPi * (k + 0.5) / N);
		sumD += c.cd;
		sumL += c.cl;
		sumM += c.cm;
	}
	EXPECT_NEAR(meanStaticDrag(1.17), sumD / N, 1e-9);
	// over a full rotation the static lift and moment average to zero
	EXPECT_NEAR(sumL / N, 0.0, 1e-12);
	EXPECT_NEAR(sumM / N, 0.0, 1e-12);
	EXPECT_NEAR(meanStaticDrag(1.98) / meanStaticDrag(1.17), 1.98 / 1.17, 1e-14);
}

TEST(StaticCoefficients, WrapAngle)
{
	EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
	EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);
	EXPECT_NEAR(wrapAngle(1.5 * kPi), -0.5 * kPi, 1e-15);
	EXPECT_NEAR(wrapAngle(-7.0), -7.0 + 2 * kPi, 1e-14);
	EXPECT_NEAR(wrapAngle(13.0), 13.0 - 4 * kPi, 1e-14);
	EXPECT_EQ(wrapAngle(0.25), 0.25);
	for (double a = -20; a < 20; a += 0.37)
	{
		const double w = wrapAngle(a);
		EXPECT_GT(w, -kPi);
		EXPECT_LE(w, kPi);
		EXPECT_NEAR(std::sin(w), std::sin(a), 1e-13);
		EXPECT_NEAR(std::cos(w), std::cos(a), 1e-13);
	}
	EXPECT_TRUE(std::isnan(wrapAngle(NAN)));
}

TEST(StaticCoefficients, PlanformChord)
{
	PlateGeometry g;
	g.length = 2.0;
	g.width = 0.5;
	EXPECT_DOUBLE_EQ(planformChord(g, 1, 0), 2.0);
	EXPECT_DOUBLE_EQ(planformChord(g, 0, -3), 0.5);
	EXPECT_NEAR(planformChord(g, 1, 1), 0.5 * std::sqrt(2.0), 1e-15);  // leaves through the long edges
	EXPECT_NEAR(planformChord(g, 4, 1), std::sqrt(17.0) / 2, 1e-14);   // through the corner
}

// ESTIMATE defaults: the formulas of docs/models/static-coefficients.md and the facts the seed states
TEST(RotatingCoefficients, EstimateDefaults)
{
	const RotatingCoefficients c;
	EXPECT_TRUE(c.isEstimate());
	EXPECT_NE(c.source().find("ESTIMATE"), std::string::npos);
	for (double w : {0.0, 0.3, 0.75, 1.2, 2.5})
	{
		const RotatingValues r = c.at(w), rn = c.at(-w);
		EXPECT_NEAR(r.cd_mean, 0.63 + 0.60 * (1 - std::exp(-w / 0.6)), 1e-15);
		EXPECT_NEAR(r.cl_mean, 0.90 * (1 - std::exp(-w / 0.4)), 1e-15);
		EXPECT_NEAR(r.cm_mean, 0.04 * (1 - w * w / 0.5625), 1e-15);
		EXPECT_NEAR(r.cd_rms, std::hypot(r.cd_mean, 0.41), 1e-15);
		EXPECT_NEAR(r.cl_rms, std::hypot(r.cl_mean, 0.49), 1e-15);
		EXPECT_NEAR(r.cm_rms, std::hypot(r.cm_mean, 0.0625), 1e-15);
		EXPECT_EQ(rn.cm_mean, r.cm_mean);  // a function of |omega*|
	}
	EXPECT_GT(c.at(0.5).cm_mean, 0.0);            // driving below autorotation
	EXPECT_NEAR(c.at(0.75).cm_mean, 0.0, 1e-17);  // zero at omega* = 0.75 (Iversen 1979)
	EXPECT_LT(c.at(1.0).cm_mean, 0.0);            // damping above
	EXPECT_NEAR(RotatingCoefficients::amplitude(c.at(1).cd_rms, c.at(1).cd_mean), std::sqrt(2.0) * 0.41, 1e-14);
	EXPECT_EQ(RotatingCoefficients::amplitude(0.1, 0.2), 0.0);
}

class CoefficientTableTest : public ::testing::Test {
protected:
	std::string write(const std::string& name, const std::string& text)
	{
		const std::filesystem::path dir = std::filesystem::temp_directory_path() / "wb_a1_coeff_test";
		std::filesystem::create_directories(dir);
		const std::string path = (dir / name).string();
		std::ofstream(path) << text;
		return path;
	}
	// the message names the file and the line and contains `what`
	void expectError(const std::string& name, const std::string& text, int line, const std::string& what)
	{
		const std::string path = write(name, text);
		try {
			RotatingCoefficients::fromCsv(path);
			ADD_FAILURE() << name << ": expected InputError";
		} catch (const InputError& e) {
			const std::string msg = e.what();
			EXPECT_NE(msg.find(path), std::string::npos) << msg;
			if (line > 0)
			{
				EXPECT_NE(msg.find("line " + std::to_string(line) + ":"), std::string::npos) << msg;
			}
			EXPECT_NE(msg.find(what), std::string::npos) << msg;
		}
	}
};

const char* kHeader = "omega_star,CD_mean,CL_mean,CM_mean,CD_rms,CL_rms,CM_rms\n";

TEST_F(CoefficientTableTest, RoundTripInterpolation)
{
	const std::string path = write("good.csv", std::string("# forced-rotation table\n") + kHeader +
	                                               "0.0, 0.60, 0.00, 0.050, 0.70, 0.50, 0.07\n"
	                                               "\n"
	                                               "0.5, 0.80, 0.40, 0.020, 0.90, 0.60, 0.08\n"
	                                               "2.0, 1.10, 1.00, -0.100, 1.20, 1.10, 0.15\n");
	const RotatingCoefficients c = RotatingCoefficients::fromCsv(path);
	EXPECT_FALSE(c.isEstimate());
	EXPECT_EQ(c.source(), path);
	ASSERT_EQ(c.rows().size(), 3u);
	// the nodes themselves
	EXPECT_DOUBLE_EQ(c.at(0.5).cd_mean, 0.80);
	EXPECT_DOUBLE_EQ(c.at(2.0).cm_mean, -0.100);
	// linear in between, in |omega*|
	const RotatingValues m = c.at(-1.25);
	EXPECT_NEAR(m.cd_mean, 0.95, 1e-14);
	EXPECT_NEAR(m.cl_mean, 0.70, 1e-14);
	EXPECT_NEAR(m.cm_mean, -0.04, 1e-14);
	EXPECT_NEAR(m.cd_rms, 1.05, 1e-14);
	EXPECT_NEAR(m.cl_rms, 0.85, 1e-14);
	EXPECT_NEAR(m.cm_rms, 0.115, 1e-14);
	EXPECT_NEAR(c.at(0.25).cl_mean, 0.20, 1e-14);
	// constant beyond the ends
	EXPECT_DOUBLE_EQ(c.at(7.0).cd_mean, 1.10);
	EXPECT_DOUBLE_EQ(c.at(1e9).cm_rms, 0.15);
	// columns in another order, an extra column ignored
	const std::string p2 = write("reordered.csv", "CM_rms,CL_rms,CD_rms,note,CM_mean,CL_mean,CD_mean,omega_star\n"
	                                               "0.1,0.2,0.3,x,0.4,0.5,0.6,0\n0.2,0.3,0.4,y,0.5,0.6,0.7,1\n");
	const RotatingCoefficients c2 = RotatingCoefficients::fromCsv(p2);
	EXPECT_NEAR(c2.at(0.5).cd_mean, 0.65, 1e-14);
	EXPECT_NEAR(c2.at(0.5).cm_rms, 0.15, 1e-14);
	// a one-row table is constant
	const RotatingCoefficients c3 = RotatingCoefficients::fromCsv(write("one.csv", std::string(kHeader) + "0.3,1,2,3,4,5,6\n"));
	EXPECT_EQ(c3.at(0).cl_mean, 2.0);
	EXPECT_EQ(c3.at(5).cl_mean, 2.0);
}

TEST_F(CoefficientTableTest, MalformedFilesNameFileLineAndProblem)
{
	expectError("missing_col.csv", "omega_star,CD_mean,CL_mean,CM_mean,CD_rms,CL_rms\n0,1,1,1,1,1\n", 1, "missing column CM_rms");
	expectError("not_number.csv", std::string(kHeader) + "0,1,1,1,1,1,1\n0.5,1,abc,1,1,1,1\n", 3, "CL_mean = \"abc\" is not a number");
	expectError("trailing.csv", std::string(kHeader) + "0,1,1,1,1,1,1x\n", 2, "is not a number");
	expectError("empty_cell.csv", std::string(kHeader) + "0,1,,1,1,1,1\n", 2, "is not a number");
	expectError("not_increasing.csv", std::string(kHeader) + "0,1,1,1,1,1,1\n0.5,1,1,1,1,1,1\n0.5,1,1,1,1,1,1\n", 4, "strictly increasing");
	expectError("decreasing.csv", std::string(kHeader) + "0.5,1,1,1,1,1,1\n0.2,1,1,1,1,1,1\n", 3, "strictly increasing");
	expectError("nan.csv", std::string(kHeader) + "0,1,1,nan,1,1,1\n", 2, "CM_mean = nan is not a finite number");
	expectError("inf.csv", std::string(kHeader) + "0,inf,1,1,1,1,1\n", 2, "not a finite number");
	expectError("negative.csv", std::string(kHeader) + "-0.1,1,1,1,1,1,1\n", 2, "must be >= 0");
	expectError("neg_rms.csv", std::string(kHeader) + "0,1,1,1,-1,1,1\n", 2, "CD_rms");
	expectError("fields.csv", std::string(kHeader) + "0,1,1,1,1,1\n", 2, "fields");
	expectError("header_only.csv", kHeader, 1, "no data rows");
	expectError("empty.csv", "", 0, "empty");
	expectError("no_header.csv", "0,1,1,1,1,1,1\n", 1, "missing column omega_star");
	try {
		RotatingCoefficients::fromCsv("/nonexistent/wb/table.csv");
		ADD_FAILURE() << "expected InputError";
	} catch (const InputError& e) {
		EXPECT_NE(std::string(e.what()).find("/nonexistent/wb/table.csv"), std::string::npos);
		EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
	}
}

TEST(RotatingCoefficients, InMemoryRowsValidated)
{
	RotatingRow a, b;
	a.omega_star = 1;
	b.omega_star = 0.5;
	EXPECT_THROW(RotatingCoefficients::fromRows({a, b}, "rows"), InputError);
	EXPECT_THROW(RotatingCoefficients::fromRows({}, "rows"), InputError);
	b.omega_star = 2;
	EXPECT_NO_THROW(RotatingCoefficients::fromRows({a, b}, "rows"));
}

}  // namespace
}  // namespace wb

namespace wb {
namespace {

// the fast paths agree with the full evaluation
TEST(RotatingCoefficients, MeansAndSinusoidMatchFullValues)
{
	RotatingRow a, b;
	a.omega_star = 0;
	a.v = {0.6, 0.1, 0.05, 0.8, 0.5, 0.1};
	b.omega_star = 2;
	b.v = {1.1, 0.9, -0.1, 1.2, 1.0, 0.12};
	for (const RotatingCoefficients& c : {RotatingCoefficients(), RotatingCoefficients::fromRows({a, b}, "rows")})
		for (double w : {0.0, 0.4, 1.1, 3.0})
		{
			const RotatingValues f = c.at(w), m = c.meansAt(w);
			const RotatingSinusoid s = c.sinusoidAt(w);
			EXPECT_EQ(m.cd_mean, f.cd_mean);
			EXPECT_EQ(m.cl_mean, f.cl_mean);
			EXPECT_EQ(m.cm_mean, f.cm_mean);
			EXPECT_EQ(s.cm_mean, f.cm_mean);
			EXPECT_NEAR(s.cd_amp, RotatingCoefficients::amplitude(f.cd_rms, f.cd_mean), 1e-14);
			EXPECT_NEAR(s.cl_amp, RotatingCoefficients::amplitude(f.cl_rms, f.cl_mean), 1e-14);
			EXPECT_NEAR(s.cm_amp, RotatingCoefficients::amplitude(f.cm_rms, f.cm_mean), 1e-14);
		}
	// a NaN rate propagates (no silent end value), table or ESTIMATE
	for (const RotatingCoefficients& c : {RotatingCoefficients(), RotatingCoefficients::fromRows({a, b}, "rows")})
	{
		EXPECT_TRUE(std::isnan(c.at(NAN).cd_mean));
		EXPECT_TRUE(std::isnan(c.meansAt(NAN).cm_mean));
		EXPECT_TRUE(std::isnan(c.sinusoidAt(NAN).cl_mean));
	}
}

}  // namespace
}  // namespace wb
