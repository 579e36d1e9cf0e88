#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "windborne/errors.h"

namespace wb {
namespace {

// The message names the parameter, the value and the accepted range.
TEST(Errors, MessageNamesParameterValueAndRange)
{
	try {
		requirePositive("length", -1.0, "m");
		FAIL() << "expected InputError";
	} catch (const InputError& e) {
		const std::string msg = e.what();
		EXPECT_NE(msg.find("length"), std::string::npos) << msg;
		EXPECT_NE(msg.find("-1"), std::string::npos) << msg;
		EXPECT_NE(msg.find("> 0"), std::string::npos) << msg;
	}
}

TEST(Errors, NanIsRejectedEverywhere)
{
	const double nan = std::numeric_limits<double>::quiet_NaN();
	EXPECT_THROW(requireFinite("x", nan), InputError);
	EXPECT_THROW(requirePositive("x", nan), InputError);
	EXPECT_THROW(requireOpen("x", nan, 0, 1), InputError);
	EXPECT_THROW(requireClosed("x", nan, 0, 1), InputError);
}

TEST(Errors, BoundsAreOpenOrClosedAsNamed)
{
	EXPECT_NO_THROW(requireClosed("x", 1.0, 0, 1));
	EXPECT_THROW(requireOpen("x", 1.0, 0, 1), InputError);
	EXPECT_NO_THROW(requireOpen("x", 0.5, 0, 1));
	EXPECT_THROW(requireClosed("x", 1.0 + 1e-12, 0, 1), InputError);
	EXPECT_THROW(requirePositive("x", 0.0), InputError);
}

}  // namespace
}  // namespace wb
