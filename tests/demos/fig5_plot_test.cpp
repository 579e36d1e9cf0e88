// The Fig 5 picture's colour bar: each colour at the height of its value, the panels narrowed to
// make room, bad bars refused.
#include <gtest/gtest.h>

#include "fig5_plot.h"
#include "windborne/errors.h"

namespace wb {
namespace {

TEST(Fig5Plot, ColourBarPutsEachColourAtItsValueRightOfThePanels)
{
	const int W = 1200, H = 600;
	const Rgb red{255, 0, 0}, green{0, 255, 0}, blue{0, 0, 255};
	Fig5Plot fig;
	fig.setColourBar("alpha0 [deg]", {-90, 0, 90}, {blue, green, red});
	Canvas cv(W, H);
	fig.draw(cv, 0, 0, W, H);
	// the bar: 22 px wide at x0 + 10 of the 110 px column, from y = 50 (top, 90) to H - 60 (bottom, -90)
	const int bx = W - 110 + 10 + 11, top = 50, bottom = H - 60;
	EXPECT_EQ(cv.get(bx, top + 3), red);
	EXPECT_EQ(cv.get(bx, (top + bottom) / 2), green);
	EXPECT_EQ(cv.get(bx, bottom - 3), blue);
	// band edges half-way between values: 45 deg is a quarter of the way down from the top
	const int q = top + (bottom - top) / 4;
	EXPECT_EQ(cv.get(bx, q - 3), red);
	EXPECT_EQ(cv.get(bx, q + 3), green);
}

TEST(Fig5Plot, ColourBarNeedsAscendingValuesOneColourEach)
{
	Fig5Plot fig;
	EXPECT_THROW(fig.setColourBar("a", {0}, {Rgb{0, 0, 0}}), InputError);
	EXPECT_THROW(fig.setColourBar("a", {0, 1}, {Rgb{0, 0, 0}}), InputError);
	EXPECT_THROW(fig.setColourBar("a", {1, 0}, {Rgb{0, 0, 0}, Rgb{1, 1, 1}}), InputError);
	EXPECT_THROW(fig.setColourBar("a", {1, 1}, {Rgb{0, 0, 0}, Rgb{1, 1, 1}}), InputError);
}

}  // namespace
}  // namespace wb
