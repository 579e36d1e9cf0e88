// Tests for plugin/src/flight_mode.cpp on constructed rotation histories with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include <LinearMath/btMatrix3x3.h>

#include "windborne/errors.h"
#include "windborne/flight_mode.h"

namespace wb {
namespace {

// samples w_W(t) = (0, 0, rate(t)) every dt over [0, T]
RotationHistory planar(const std::function<double(double)>& rate, double T, double dt = 0.005)
{
	RotationHistory h;
	const int n = int(std::lround(T / dt));
	for (int i = 0; i <= n; ++i) h.add(i * dt, btVector3(0, 0, rate(i * dt)));
	return h;
}

// Pure oscillation theta = A sin(2 pi f t), A = 1 rad: flutter, 2 reversals per period.
TEST(FlightMode, PureOscillationIsFlutter)
{
	const double A = 1.0, f = 1.5;
	const auto h = planar([&](double t) { return A * 2 * M_PI * f * std::cos(2 * M_PI * f * t); }, 4.0);
	const FlightModeResult r = classifyFlightMode(h);
	EXPECT_EQ(r.mode, FlightMode::Flutter) << r.reason;
	EXPECT_STREQ(flightModeName(r.mode), "flutter");
	// the initial rise sets the sense; every extreme at t = (2k + 1) / (4 f) is a reversal: 12 in 4 s
	EXPECT_EQ(r.reversals, 12);
	EXPECT_NEAR(r.max_run_angle, 2 * A, 1e-3);
	EXPECT_NEAR(r.span_angle, A * std::sin(2 * M_PI * f * 4.0), 1e-4);
	// an oscillation of amplitude 4 rad rotates 8 rad one way: more than a revolution, no flutter
	const auto big = planar([&](double t) { return 4.0 * 2 * M_PI * f * std::cos(2 * M_PI * f * t); }, 4.0);
	EXPECT_NE(classifyFlightMode(big).mode, FlightMode::Flutter);
}

// Steady rotation from rest (spin-up then constant 10 rad/s): autorotation, both senses.
TEST(FlightMode, SteadyRotationIsAutorotation)
{
	for (double s : {+1.0, -1.0})
	{
		const auto h = planar([&](double t) { return s * 10.0 * (1 - std::exp(-t / 0.3)); }, 3.0);
		const FlightModeResult r = classifyFlightMode(h);
		EXPECT_EQ(r.mode, FlightMode::Autorotation) << r.reason;
		EXPECT_EQ(r.reversals, 0);
		EXPECT_GT(r.final_run_angle, 2 * M_PI);
		EXPECT_STREQ(flightModeName(r.mode), "autorotation");
	}
	// less than the sustained one revolution: undetermined
	const auto slow = planar([](double t) { return 1.0; }, 3.0);
	EXPECT_EQ(classifyFlightMode(slow).mode, FlightMode::Undetermined);
	FlightModeParams p;
	p.sustained_revolutions = 0.4;
	EXPECT_EQ(classifyFlightMode(slow, p).mode, FlightMode::Autorotation);
}

// Oscillation for 2 s, then steady one-sense rotation: transition; last reversal in the flutter part.
TEST(FlightMode, OscillationThenRotationIsTransition)
{
	const double f = 1.0;
	auto rate = [&](double t) {
		return t < 2.0 ? 1.0 * 2 * M_PI * f * std::cos(2 * M_PI * f * t) : -8.0 * std::min(1.0, (t - 2.0) / 0.2);
	};
	const auto h = planar(rate, 4.0);
	const FlightModeResult r = classifyFlightMode(h);
	EXPECT_EQ(r.mode, FlightMode::Transition) << r.reason;
	EXPECT_STREQ(flightModeName(r.mode), "transition");
	EXPECT_GE(r.reversals, 3);
	EXPECT_LE(r.last_reversal_time, 2.0);
	EXPECT_GT(r.final_run_angle, 2 * M_PI);
}

// Small wobble below the hysteresis does not count as reversals.
TEST(FlightMode, HysteresisIgnoresSmallWobble)
{
	// theta = 6 t + 0.05 sin(2 pi 20 t): the rate changes sign briefly (wobble rate amplitude
	// 6.28 > 6 rad/s) but theta retreats by far less than the 0.2 rad hysteresis
	auto rate = [](double t) { return 6.0 + 0.05 * 2 * M_PI * 20 * std::cos(2 * M_PI * 20 * t); };
	const auto h = planar(rate, 3.0, 0.001);
	const FlightModeResult r = classifyFlightMode(h);
	EXPECT_EQ(r.reversals, 0);
	EXPECT_EQ(r.mode, FlightMode::Autorotation) << r.reason;
	// with a hysteresis below the wobble's retreat (9e-4 rad per wobble) the reversals appear
	FlightModeParams p;
	p.reversal_hysteresis = 5e-4;
	EXPECT_GT(classifyFlightMode(h, p).reversals, 10);
}

// Rotation about the body x (chord) axis in a 3D flight: spin3d. The orientation follows the spin.
TEST(FlightMode, RotationAboutChordIsSpin3d)
{
	RotationHistory h;
	const double w = 6.0, dt = 0.01;
	for (int i = 0; i <= 300; ++i)
	{
		const double t = i * dt;
		const btQuaternion q(btVector3(1, 0, 0), w * t);  // body x = world X, spinning
		h.add(t, btVector3(w, 0, 0), &q);
	}
	const FlightModeResult r = classifyFlightMode(h);
	EXPECT_EQ(r.mode, FlightMode::Spin3d) << r.reason;
	EXPECT_STREQ(flightModeName(r.mode), "spin3d");
	EXPECT_NEAR(r.off_axis_angle, w * 3.0, 1e-9);
	EXPECT_NEAR(r.span_abs_angle, 0, 1e-9);
	// the same spin about the span axis (body z, here tilted off world Z) is not spin3d
	RotationHistory hz;
	const btQuaternion tilt(btVector3(1, 0, 0), 0.7);
	for (int i = 0; i <= 300; ++i)
	{
		const double t = i * dt;
		const btQuaternion q = btQuaternion(btMatrix3x3(tilt).getColumn(2), w * t) * tilt;
		hz.add(t, btMatrix3x3(tilt).getColumn(2) * w, &q);
	}
	const FlightModeResult rz = classifyFlightMode(hz);
	EXPECT_EQ(rz.mode, FlightMode::Autorotation) << rz.reason;
	EXPECT_NEAR(rz.off_axis_angle, 0, 1e-9);
}

TEST(FlightMode, TooShortIsUndetermined)
{
	RotationHistory h;
	h.add(0, btVector3(0, 0, 5));
	h.add(0.01, btVector3(0, 0, 5));
	const FlightModeResult r = classifyFlightMode(h);
	EXPECT_EQ(r.mode, FlightMode::Undetermined);
	EXPECT_STREQ(flightModeName(r.mode), "undetermined");
	EXPECT_NE(r.reason.find("too short"), std::string::npos);
	// 0.3 s of a fast oscillation: one reversal only, no rule applies
	const auto brief = planar([](double t) { return 3.0 * std::cos(2 * M_PI * t / 0.4); }, 0.3);
	EXPECT_EQ(classifyFlightMode(brief).mode, FlightMode::Undetermined);
}

TEST(FlightMode, NamesAndValidation)
{
	for (FlightMode m : {FlightMode::Undetermined, FlightMode::Flutter, FlightMode::Transition,
	                     FlightMode::Autorotation, FlightMode::Spin3d})
		EXPECT_EQ(flightModeFromName(flightModeName(m)), m);
	EXPECT_THROW(flightModeFromName("tumbling"), InputError);
	RotationHistory h;
	h.add(0, btVector3(0, 0, 1));
	h.add(0, btVector3(0, 0, 1));  // not increasing
	h.add(1, btVector3(0, 0, 1));
	EXPECT_THROW(classifyFlightMode(h), InputError);
	RotationHistory bad;
	bad.add(0, btVector3(0, 0, 1));
	bad.w_W.push_back(btVector3(0, 0, 1));  // size mismatch
	EXPECT_THROW(classifyFlightMode(bad), InputError);
	FlightModeParams p;
	p.reversal_hysteresis = 0;
	try
	{
		validate(p);
		FAIL();
	}
	catch (const InputError& e)
	{
		EXPECT_NE(std::string(e.what()).find("reversal_hysteresis = 0"), std::string::npos) << e.what();
	}
}

}  // namespace
}  // namespace wb
