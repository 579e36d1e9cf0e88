// Tests of demos/common/flight_options.h and the step bound of flight.h: the flight table binds
// every FlightConfig field once, writes the inputs block wb_flight and wb_sweep record, and the
// a-priori dt bound has its closed form (flight.h, StepBound).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "flight.h"
#include "flight_options.h"
#include "windborne/errors.h"

namespace wb {
namespace {

constexpr double kPi = 3.14159265358979323846;

// gives every visited option a distinct value and records names and keys
class Perturb : public OptionVisitor {
public:
	std::vector<std::string> names, keys;
	std::vector<Json> given;
	void number(const OptionInfo& o, double& v, const Range&) override { note(o, v = 100.0 + n()); }
	void integer(const OptionInfo& o, long& v, long, long) override { note(o, Json(v = 100 + long(n()))); }
	void choice(const OptionInfo& o, std::string& v, const std::vector<std::string>&) override
	{
		note(o, Json(v = "c" + std::to_string(n())));
	}
	void inputFile(const OptionInfo& o, std::string& v) override { note(o, Json(v = "f" + std::to_string(n()))); }
	void text(const OptionInfo& o, std::string& v) override { note(o, Json(v = "t" + std::to_string(n()))); }
	void flag(const OptionInfo& o, bool& v) override { note(o, Json(v = true)); }
	void vector(const OptionInfo& o, double* v, int k, const Range&) override
	{
		Json a = Json::array();
		for (int i = 0; i < k; ++i) a.push(Json(v[i] = 100.0 + n()));
		note(o, a);
	}

private:
	int n() { return m_n++; }
	void note(const OptionInfo& o, Json value)
	{
		names.push_back(o.name);
		keys.push_back(o.key);
		given.push_back(value);
	}
	int m_n = 0;
};

TEST(FlightOptions, TableBindsEveryOptionToItsOwnField)
{
	FlightConfig c;
	Perturb p;
	visitFlightOptions(p, c);
	const std::vector<std::string> expected = {
	    "model",      "coefficients",  "shape",         "length",      "width",      "thickness", "mass",
	    "alpha0",     "yaw",           "height",        "v0",          "omega0",     "hinge",     "wind",
	    "air-density", "gravity",      "dt",            "duration",    "every",      "cfd-dim",   "cells-per-length",
	    "box",        "anchor",        "wall",          "viscosity",   "coupling",   "hold",      "threads",
	    "fft",        "out-dir",       "vtk-every",     "snapshot-every", "checkpoint-every", "restart"};
	EXPECT_EQ(p.names, expected);
	// options with a key are recorded in the inputs block, each under its own key; the others
	// (threads, output folders and cadences, the restart file) change no result and are not recorded
	std::vector<std::size_t> recorded;
	for (std::size_t i = 0; i < p.keys.size(); ++i)
		if (!p.keys[i].empty()) recorded.push_back(i);
	std::set<std::string> unique;
	for (std::size_t i : recorded) unique.insert(p.keys[i]);
	EXPECT_EQ(unique.size(), recorded.size()) << "keys are unique";
	EXPECT_EQ(recorded.size(), 27u);
	// written back from the perturbed configuration (as a cfd flight, so that its group is
	// recorded too), each key holds its own option's value: no two options share a field
	c.model = "cfd";
	const Json in = flightInputs(c);
	ASSERT_EQ(in.size(), recorded.size());
	for (std::size_t i : recorded)
	{
		if (p.names[i] != "model") { EXPECT_EQ(in[p.keys[i]].dump(0), p.given[i].dump(0)) << p.names[i]; }
	}
	EXPECT_EQ(in["model"].dump(0), Json(std::string("cfd")).dump(0));
	// the fields themselves
	EXPECT_EQ(c.shape, "c2");
	EXPECT_EQ(c.mass, 100.0 + 6);
	EXPECT_EQ(c.v0_WP, btVector3(110, 111, 112));
	EXPECT_EQ(c.w0_WP, btVector3(113, 114, 115));
	EXPECT_TRUE(c.hinge);
	EXPECT_EQ(c.gravity, 100.0 + 18);
	EXPECT_EQ(c.every, 100 + 21);
	EXPECT_EQ(c.cfd.dim, 100 + 22);
}

// a flight with a quasi-steady model records no cfd option
TEST(FlightOptions, InputsOfAQuasiSteadyFlightLeaveTheCfdGroupOut)
{
	const Json in = flightInputs(FlightConfig());
	EXPECT_EQ(in.size(), 19u);
	FlightConfig c;
	c.model = "cfd";
	EXPECT_EQ(flightInputs(c).size(), 27u);
}

// the inputs block of the default flight, key by key (what wb_flight's summary records)
TEST(FlightOptions, DefaultInputsBlock)
{
	const Json in = flightInputs(FlightConfig());
	EXPECT_EQ(in.dump(0),
	          parseJson(R"({"model":"qs2","coefficients":null,"shape":"plate","length":1,"width":1,"thickness":0.0254,"mass":3,)"
	                    R"("alpha0_deg":30,"yaw_deg":0,"height":10,"v0":[0,0,0],"omega0":[0,0,0],"hinge":false,"wind":20,)"
	                    R"("air_density":1.225,"gravity":9.81,"dt":0.001,"duration":10,"every":1})")
	              .dump(0));
	InputDifference d;
	EXPECT_TRUE(sameFlightInputs(parseJson(in.dump(2)), FlightConfig(), d));
	FlightConfig other;
	other.w0_WP = btVector3(0, 0, -1.5);
	ASSERT_FALSE(sameFlightInputs(in, other, d));
	EXPECT_EQ(d.option, "--omega0");
	EXPECT_EQ(d.recorded, "0,0,0 rad/s");
	EXPECT_EQ(d.current, "0,0,-1.5 rad/s");
}

std::string errorOf(const FlightConfig& c, bool model = false)
{
	try {
		if (model) validateFlightModel(c);
		else validateFlightConfig(c);
	} catch (const InputError& e) {
		return e.what();
	}
	return "";
}

TEST(FlightOptions, ValidationNamesTheOption)
{
	FlightConfig c;
	EXPECT_EQ(errorOf(c), "");
	c.gravity = -1;
	EXPECT_EQ(errorOf(c), "--gravity = -1 m/s^2 is out of range: must be >= 0 m/s^2");
	c = FlightConfig();
	c.v0_WP = btVector3(1, std::numeric_limits<double>::infinity(), 0);
	EXPECT_EQ(errorOf(c), "--v0 = 1,inf,0 m/s is out of range: VY must be a finite number");
	// a planar model starts in the plane
	c = FlightConfig();
	c.v0_WP = btVector3(1, 0, 0.5);
	EXPECT_EQ(errorOf(c, true),
	          "--v0 = 1,0,0.5 m/s is out of range: VZ must be 0 m/s for the planar model qs2 (motion in the XY plane)");
	c.model = "qs1";
	c.v0_WP = btVector3(1, 0, 0);
	c.w0_WP = btVector3(0, 0.1, 3);
	EXPECT_EQ(errorOf(c, true), "--omega0 = 0,0.1,3 rad/s is out of range: WX and WY must be 0 rad/s for the planar "
	                            "model qs1 (rotation about Z only)");
	c.model = "qs3d";
	EXPECT_EQ(errorOf(c, true), "");
	c.model = "qs2";
	c.w0_WP = btVector3(0, 0, 3);
	EXPECT_EQ(errorOf(c, true), "");
}

// flight.h: V_t = sqrt(2 m g / (rho A C_D,ref)), V_max = min(sqrt(W0^2 + 2 g H), max(W0, V_t)),
// omega_max = max(4 V_max / L, omega_spin), dt_max = (pi/4) / omega_max; C_D,ref = Cbar_D(0) =
// 0.63 with the ESTIMATE defaults (Cbar_D grows with omega*, docs/models/static-coefficients.md).
TEST(StepBound, ClosedFormsOfTheBound)
{
	FlightConfig c;  // reference plate, U = 20 m/s, H = 10 m
	StepBound b = stepBound(c);
	const double vt = std::sqrt(2 * 3.0 * 9.81 / (1.225 * 1.0 * 0.63));
	EXPECT_NEAR(b.cd_ref, 0.63, 1e-12);
	EXPECT_NEAR(b.v_terminal, vt, 1e-12);
	EXPECT_NEAR(vt, 8.7, 0.05);
	EXPECT_EQ(b.v_max, 20.0);  // W0 = U > V_t
	EXPECT_EQ(b.omega_max, 80.0);
	EXPECT_NEAR(b.dt_max, kPi / 320, 1e-15);
	EXPECT_NEAR(b.dt_max, 9.82e-3, 5e-6);
	EXPECT_EQ(maxStableDt(c), b.dt_max);

	// the release height does not move it beyond the terminal speed
	c.height = 2000;
	EXPECT_EQ(stepBound(c).dt_max, b.dt_max);

	// a heavy plate: V_t above W0; the energy bound sqrt(W0^2 + 2 g H) is the smaller one at 10 m
	c = FlightConfig();
	c.mass = 30;
	const double vt30 = std::sqrt(2 * 30.0 * 9.81 / (1.225 * 0.63));
	EXPECT_NEAR(stepBound(c).v_max, std::sqrt(400 + 2 * 9.81 * 10), 1e-12);
	c.height = 2000;
	EXPECT_NEAR(stepBound(c).v_max, vt30, 1e-12);
	EXPECT_NEAR(stepBound(c).dt_max, 0.25 * kPi / (4 * vt30), 1e-15);

	// the initial velocity enters through W0 = U e_x - v0; gravity through V_t
	c = FlightConfig();
	c.v0_WP = btVector3(-10, 0, 0);
	EXPECT_EQ(stepBound(c).v_max, 30.0);
	c = FlightConfig();
	c.gravity = 0;
	c.v0_WP = btVector3(20, 0, 0);  // moving with the air, no gravity: no relative speed
	EXPECT_EQ(stepBound(c).v_max, 0.0);
	EXPECT_TRUE(std::isinf(stepBound(c).dt_max));

	// model none: no aerodynamic torque, only the release spin counts; a square plate spun about
	// Z (Izz = Ixx = I_min) keeps |omega| = |omega0|
	c = FlightConfig();
	c.model = "none";
	EXPECT_TRUE(std::isinf(stepBound(c).dt_max));
	c.w0_WP = btVector3(0, 0, 2);
	EXPECT_NEAR(stepBound(c).omega_spin, 2.0, 1e-12);
	EXPECT_NEAR(stepBound(c).dt_max, 0.25 * kPi / 2.0, 1e-12);
	// spun about the normal (world Y at alpha0 = 0: I_yy = 2 I_min for the square plate): sqrt 2 |omega0|
	c.alpha0_deg = 0;
	c.w0_WP = btVector3(0, 3, 0);
	const double Ixx = 3.0 * (0.0254 * 0.0254 + 1) / 12, Iyy = 3.0 * 2 / 12;
	EXPECT_NEAR(stepBound(c).omega_spin, 3.0 * std::sqrt(Iyy / Ixx), 1e-12);
	// an aerodynamic model spun faster than 4 V / L: the spin bound wins
	c.model = "qs3d";
	c.w0_WP = btVector3(0, 200, 0);
	EXPECT_NEAR(stepBound(c).omega_max, 200.0 * std::sqrt(Iyy / Ixx), 1e-9);
}

// a coefficient table's smallest mean drag over 0 <= omega* <= 4 sets C_D,ref
TEST(StepBound, CoefficientTableSetsTheReferenceDrag)
{
	const std::string path = ::testing::TempDir() + "/wb_step_bound_coefficients.csv";
	{
		std::ofstream out(path);
		out << "omega_star,CD_mean,CL_mean,CM_mean,CD_rms,CL_rms,CM_rms\n"
		    << "0,0.9,0,0.04,1.0,0.5,0.07\n"
		    << "1,0.4,0.5,0.0,0.6,0.6,0.07\n"
		    << "6,0.1,0.5,-0.05,0.3,0.6,0.07\n";
	}
	FlightConfig c;
	c.coefficients = path;
	// linear between rows: at omega* = 4 the mean drag is 0.4 + (0.1 - 0.4) * 3/5 = 0.22
	EXPECT_NEAR(stepBound(c).cd_ref, 0.22, 1e-12);
	std::remove(path.c_str());
}

}  // namespace
}  // namespace wb
