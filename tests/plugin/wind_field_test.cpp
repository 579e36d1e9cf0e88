// Wind fields (plugin/include/windborne/wind_field.h): profiles against their formulas, validation.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "windborne/errors.h"
#include "windborne/wind_field.h"

namespace wb {
namespace {

const double kNan = std::numeric_limits<double>::quiet_NaN();

template <class F>
void expectInputError(F f, const std::string& name)
{
	try {
		f();
		ADD_FAILURE() << "expected InputError naming " << name;
	} catch (const InputError& e) {
		EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
	}
}

TEST(UniformWind, SameEverywhere)
{
	const UniformWind w(btVector3(12, 1, -2));
	const std::vector<btVector3> x = {btVector3(0, 0, 0), btVector3(-5, 100, 3), btVector3(1e3, -4, 0)};
	std::vector<btVector3> u(x.size());
	w.velocity(2.0, x.data(), u.data(), x.size());
	for (const btVector3& v : u) EXPECT_EQ(v, btVector3(12, 1, -2));
	EXPECT_EQ(UniformWind().value(), btVector3(20, 0, 0));
	EXPECT_EQ(UniformWind().velocityAt(0, btVector3(1, 2, 3)), btVector3(20, 0, 0));
	expectInputError([] { UniformWind(btVector3(kNan, 0, 0)); }, "u_air.x");
}

TEST(PowerLawWind, ProfileMatchesFormula)
{
	PowerLawParams p;
	p.u_ref = 25;
	p.y_ref = 10;
	p.exponent = 0.14;
	p.direction = btVector3(3, 0, 4);  // normalised by the constructor
	const PowerLawWind w(p);
	EXPECT_NEAR(w.params().direction.length(), 1.0, 1e-15);
	for (double y : {0.01, 1.0, 5.0, 10.0, 33.0, 200.0})
	{
		const btVector3 u = w.velocityAt(0, btVector3(7, y, -3));
		const double U = 25 * std::pow(y / 10, 0.14);
		EXPECT_NEAR(u.x(), 0.6 * U, 1e-12 * U) << y;
		EXPECT_EQ(u.y(), 0.0);
		EXPECT_NEAR(u.z(), 0.8 * U, 1e-12 * U) << y;
	}
	EXPECT_NEAR(w.velocityAt(0, btVector3(0, 10, 0)).length(), 25.0, 1e-12);
	// zero at and below the ground
	EXPECT_EQ(w.velocityAt(0, btVector3(0, 0, 0)), btVector3(0, 0, 0));
	EXPECT_EQ(w.velocityAt(0, btVector3(0, -2, 0)), btVector3(0, 0, 0));
	// exponent 0 is uniform above ground
	PowerLawParams q;
	q.exponent = 0;
	EXPECT_NEAR(PowerLawWind(q).velocityAt(0, btVector3(0, 0.3, 0)).x(), 20.0, 1e-14);
}

TEST(PowerLawWind, Validation)
{
	auto make = [](auto edit) { PowerLawParams p; edit(p); PowerLawWind w(p); };
	expectInputError([&] { make([](PowerLawParams& p) { p.u_ref = -1; }); }, "u_ref");
	expectInputError([&] { make([](PowerLawParams& p) { p.u_ref = kNan; }); }, "u_ref");
	expectInputError([&] { make([](PowerLawParams& p) { p.y_ref = 0; }); }, "y_ref");
	expectInputError([&] { make([](PowerLawParams& p) { p.exponent = 1.2; }); }, "exponent");
	expectInputError([&] { make([](PowerLawParams& p) { p.exponent = -0.1; }); }, "exponent");
	expectInputError([&] { make([](PowerLawParams& p) { p.direction = btVector3(1, 0.1, 0); }); }, "direction.y");
	expectInputError([&] { make([](PowerLawParams& p) { p.direction = btVector3(0, 0, 0); }); }, "direction");
	expectInputError([&] { make([](PowerLawParams& p) { p.direction = btVector3(kNan, 0, 0); }); }, "direction.x");
	EXPECT_NO_THROW(make([](PowerLawParams& p) { p.u_ref = 0; }));
}

TEST(LogLawWind, ProfileMatchesFormula)
{
	LogLawParams p;
	p.u_ref = 30;
	p.y_ref = 10;
	p.z0 = 0.03;
	p.d = 2.0;
	const LogLawWind w(p);
	const double kappa = 0.41;
	const double ustar = kappa * 30 / std::log(8.0 / 0.03);
	EXPECT_NEAR(w.frictionVelocity(), ustar, 1e-13);
	for (double y : {2.05, 3.0, 10.0, 25.0, 100.0})
	{
		const double U = 30 * std::log((y - 2.0) / 0.03) / std::log(8.0 / 0.03);
		const btVector3 u = w.velocityAt(0, btVector3(0, y, 0));
		EXPECT_NEAR(u.x(), U, 1e-12 * U) << y;
		EXPECT_NEAR(u.x(), ustar / kappa * std::log((y - 2.0) / 0.03), 1e-12 * U) << y;
		EXPECT_EQ(u.z(), 0.0);
	}
	EXPECT_NEAR(w.velocityAt(0, btVector3(0, 10, 0)).x(), 30.0, 1e-12);
	// zero for y <= d + z0 (and at the ground)
	EXPECT_EQ(w.velocityAt(0, btVector3(0, 2.03, 0)).x(), 0.0);
	EXPECT_EQ(w.velocityAt(0, btVector3(0, 1.0, 0)).x(), 0.0);
	EXPECT_EQ(w.velocityAt(0, btVector3(0, 0, 0)).x(), 0.0);
	EXPECT_EQ(w.velocityAt(0, btVector3(0, -1, 0)).x(), 0.0);
	EXPECT_GT(w.velocityAt(0, btVector3(0, 2.031, 0)).x(), 0.0);
}

TEST(LogLawWind, Validation)
{
	auto make = [](auto edit) { LogLawParams p; edit(p); LogLawWind w(p); };
	expectInputError([&] { make([](LogLawParams& p) { p.u_ref = -3; }); }, "u_ref");
	expectInputError([&] { make([](LogLawParams& p) { p.y_ref = -1; }); }, "y_ref");
	expectInputError([&] { make([](LogLawParams& p) { p.z0 = 0; }); }, "z0");
	expectInputError([&] { make([](LogLawParams& p) { p.z0 = kNan; }); }, "z0");
	expectInputError([&] { make([](LogLawParams& p) { p.d = -0.5; }); }, "d =");
	expectInputError([&] { make([](LogLawParams& p) { p.d = 9.98; }); }, "d + z0");
	expectInputError([&] { make([](LogLawParams& p) { p.direction = btVector3(0, -1, 0); }); }, "direction.y");
	expectInputError([&] { make([](LogLawParams& p) { p.direction = btVector3(0, 0, 0); }); }, "direction");
}

TEST(CallbackWind, CalledOncePerPoint)
{
	std::atomic<int> calls{0};
	const CallbackWind w([&calls](const btVector3& x, double t) {
		++calls;
		return btVector3(x.y() * t, 0, -x.x());
	});
	const std::vector<btVector3> x = {btVector3(1, 2, 0), btVector3(3, 4, 0), btVector3(5, 6, 0)};
	std::vector<btVector3> u(3);
	w.velocity(0.5, x.data(), u.data(), 3);
	EXPECT_EQ(calls.load(), 3);
	EXPECT_EQ(u[1], btVector3(2, 0, -3));
	expectInputError([] { CallbackWind w(CallbackWind::Fn{}); }, "fn");
}

}  // namespace
}  // namespace wb
