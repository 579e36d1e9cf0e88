// Tests of demos/common/cli.h: strict numbers, ranges, unknown options, messages.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "cli.h"
#include "windborne/errors.h"

namespace wb {
namespace {

// the message of the InputError thrown by f, or "" if none was thrown
template <class F>
std::string errorOf(F f)
{
	try {
		f();
	} catch (const InputError& e) {
		return e.what();
	}
	return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(Cli, StrictNumbersAcceptWholeFiniteDecimalsOnly)
{
	EXPECT_EQ(parseNumber("x", "3"), 3.0);
	EXPECT_EQ(parseNumber("x", "-2.5e-3"), -2.5e-3);
	EXPECT_EQ(parseNumber("x", "+1.25"), 1.25);
	EXPECT_EQ(parseNumber("x", "0.1"), 0.1);
	for (const char* bad : {"", " 3", "3 ", "3kg", "nan", "NaN", "inf", "-inf", "1e999", "0x10", "1,5", "--3", "e5", "."})
		EXPECT_THROW(parseNumber("x", bad), InputError) << "'" << bad << "'";
	const std::string msg = errorOf([] { parseNumber("mass", "3kg"); });
	EXPECT_TRUE(contains(msg, "--mass")) << msg;
	EXPECT_TRUE(contains(msg, "3kg")) << msg;
}

TEST(Cli, IntegersRejectFractionsAndOverflow)
{
	EXPECT_EQ(parseInteger("n", "42"), 42);
	EXPECT_EQ(parseInteger("n", "-7"), -7);
	for (const char* bad : {"", "1.0", "1e3", "12a", "99999999999999999999999", " 1"})
		EXPECT_THROW(parseInteger("n", bad), InputError) << "'" << bad << "'";
}

TEST(Cli, RangesOpenAndClosedEnds)
{
	EXPECT_TRUE(Range::positive().contains(1e-300));
	EXPECT_FALSE(Range::positive().contains(0.0));
	EXPECT_TRUE(Range::nonNegative().contains(0.0));
	EXPECT_TRUE(Range::closed(-180, 180).contains(-180));
	EXPECT_TRUE(Range::closed(-180, 180).contains(180));
	EXPECT_FALSE(Range::closed(-180, 180).contains(180.0000001));
	EXPECT_FALSE(Range::open(0, 1).contains(1.0));
	EXPECT_TRUE(Range::halfOpen(0, 1).contains(0.0));
	EXPECT_FALSE(Range::any().contains(std::numeric_limits<double>::quiet_NaN()));
	EXPECT_FALSE(Range::any().contains(std::numeric_limits<double>::infinity()));
	EXPECT_EQ(Range::open(0, 0.5).describe("s"), "must be in (0, 0.5) s");
	EXPECT_EQ(Range::closed(-180, 180).describe("deg"), "must be in [-180, 180] deg");
	EXPECT_EQ(Range::positive().describe("kg"), "must be > 0 kg");
}

TEST(Cli, RangeTextIsTheBoundWithoutMustBe)
{
	EXPECT_EQ(Range::positive().text("kg"), "> 0 kg");
	EXPECT_EQ(Range::nonNegative().text("m/s^2"), ">= 0 m/s^2");
	EXPECT_EQ(Range::closed(-180, 180).text(), "in [-180, 180]");
	EXPECT_EQ(Range::halfOpen(0, 1).text("s"), "in [0, 1) s");
	EXPECT_EQ(Range::below(2).text(), "< 2");
	EXPECT_EQ(Range::any().text(), "finite");
	EXPECT_EQ(Range::any().describe(), "must be a finite number");
	// an infinite end is no bound
	EXPECT_EQ(Range::open(0, std::numeric_limits<double>::infinity()).describe("s"), "must be > 0 s");
}

TEST(Cli, ReadFiniteNumberAcceptsWhatParseNumberAccepts)
{
	double v = 0;
	EXPECT_TRUE(readFiniteNumber("-2.5e-3", v));
	EXPECT_EQ(v, -2.5e-3);
	v = 7;
	for (const char* bad : {"", " 1", "1 ", "nan", "inf", "1e999", "0x1p3", "1,5", "abc"}) {
		EXPECT_FALSE(readFiniteNumber(bad, v)) << "'" << bad << "'";
		EXPECT_EQ(v, 7.0) << "the value is left alone on failure: '" << bad << "'";
	}
}

TEST(Cli, OutOfRangeMessageNamesOptionValueAndRange)
{
	const std::string msg = errorOf([] { requireInRange("mass", -1, Range::positive(), "kg"); });
	EXPECT_EQ(msg, "--mass = -1 kg is out of range: must be > 0 kg");
}

TEST(Cli, FormatNumberIsShortestRoundTrip)
{
	EXPECT_EQ(formatNumber(0.1), "0.1");
	EXPECT_EQ(formatNumber(1e-3), "0.001");
	EXPECT_EQ(formatNumber(-85), "-85");
	const double third = 1.0 / 3.0;
	EXPECT_EQ(std::stod(formatNumber(third)), third);
}

}  // namespace
}  // namespace wb
