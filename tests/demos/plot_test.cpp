// Tests of demos/common/plot.h: tick choice and labels, and where a series lands on the canvas.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "canvas.h"
#include "plot.h"

namespace wb {
namespace {

const Rgb kRed{220, 0, 0};

TEST(Plot, NiceTicksUseRoundStepsCoveringTheRange)
{
	EXPECT_EQ(niceTicks(0, 10, 6), (std::vector<double>{0, 2, 4, 6, 8, 10}));
	EXPECT_EQ(niceTicks(0, 1, 5), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));  // 5 ticks exactly
	// alpha0 range of the sweep: 25 deg steps give 7 ticks, closest to 6
	EXPECT_EQ(niceTicks(-85, 90, 6), (std::vector<double>{-75, -50, -25, 0, 25, 50, 75}));
	for (double lo : {-3.7, 0.013, 12.0})
		for (double span : {0.05, 1.0, 37.0, 900.0}) {
			const std::vector<double> t = niceTicks(lo, lo + span, 6);
			ASSERT_GE(t.size(), 3u) << lo << " " << span;
			EXPECT_GE(t.front(), lo - 1e-12);
			EXPECT_LE(t.back(), lo + span + 1e-12);
			const double step = t[1] - t[0];
			const double mant = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
			EXPECT_TRUE(std::fabs(mant - 1) < 1e-9 || std::fabs(mant - 2) < 1e-9 || std::fabs(mant - 2.5) < 1e-9 ||
			            std::fabs(mant - 5) < 1e-9)
			    << step;
		}
	EXPECT_TRUE(niceTicks(1, 1, 6).empty());
	EXPECT_TRUE(niceTicks(0, std::nan(""), 6).empty());
}

TEST(Plot, TickLabelsShowEnoughDecimals)
{
	EXPECT_EQ(tickLabel(10, 2), "10");
	EXPECT_EQ(tickLabel(0.4, 0.2), "0.4");
	EXPECT_EQ(tickLabel(0.25, 0.25), "0.25");
	EXPECT_EQ(tickLabel(7.5, 2.5), "7.5");
	EXPECT_EQ(tickLabel(-0.05, 0.05), "-0.05");
}

// the pixels of colour c
std::vector<std::pair<int, int>> pixelsOf(const Canvas& cv, Rgb c)
{
	std::vector<std::pair<int, int>> out;
	for (int y = 0; y < cv.height(); ++y)
		for (int x = 0; x < cv.width(); ++x)
			if (cv.get(x, y) == c) out.emplace_back(x, y);
	return out;
}

Plot unitPlot(std::vector<double> x, std::vector<double> y, bool dashed = false)
{
	Plot p;
	p.xMin = p.yMin = 0;
	p.xMax = p.yMax = 1;
	p.grid = false;
	p.legend = LegendCorner::None;
	PlotSeries s;
	s.x = std::move(x);
	s.y = std::move(y);
	s.color = kRed;
	s.dashed = dashed;
	p.series.push_back(s);
	return p;
}

// A line from (0, 0) to (1, 1) in data coordinates is the diagonal of the plot area: every red
// pixel is on the line from the bottom-left to the top-right corner of the red bounding box.
TEST(Plot, SeriesMapsDataToTheFrameDiagonal)
{
	Canvas cv(400, 300);
	drawPlot(cv, 0, 0, 400, 300, unitPlot({0, 1}, {0, 1}));
	const auto px = pixelsOf(cv, kRed);
	ASSERT_GT(px.size(), 100u);
	int x0 = 1 << 20, x1 = -1, y0 = 1 << 20, y1 = -1;
	for (const auto& p : px) {
		x0 = std::min(x0, p.first);
		x1 = std::max(x1, p.first);
		y0 = std::min(y0, p.second);
		y1 = std::max(y1, p.second);
	}
	// room for the tick labels on the left and below; the frame fills most of the canvas
	EXPECT_GT(x0, 10);
	EXPECT_LT(y1, 290);
	EXPECT_GT(x1 - x0, 300);
	EXPECT_GT(y1 - y0, 200);
	for (const auto& p : px) {
		const double u = double(p.first - x0) / (x1 - x0), v = double(y1 - p.second) / (y1 - y0);
		EXPECT_NEAR(u, v, 2.0 / (y1 - y0)) << p.first << "," << p.second;
	}

	// data outside the limits is clipped to the frame: the same pixels as the (0,0)-(1,1) line
	Canvas cv2(400, 300);
	drawPlot(cv2, 0, 0, 400, 300, unitPlot({-1, 2}, {-1, 2}));
	EXPECT_EQ(pixelsOf(cv2, kRed), px);

	// a dashed line leaves gaps: fewer pixels, between 40 % and 80 % (9 px on, 6 px off)
	Canvas cv3(400, 300);
	drawPlot(cv3, 0, 0, 400, 300, unitPlot({0, 1}, {0, 1}, true));
	const double ratio = double(pixelsOf(cv3, kRed).size()) / px.size();
	EXPECT_GT(ratio, 0.4);
	EXPECT_LT(ratio, 0.8);
}

// A band of half-width 0.1 about y = 0.5 shades the rows 0.4 < y < 0.6 and nothing far outside.
TEST(Plot, BandShadesPlusMinusSigma)
{
	Canvas cv(400, 300);
	Plot p = unitPlot({0, 1}, {0.5, 0.5});
	p.series[0].band = {0.1, 0.1};
	drawPlot(cv, 0, 0, 400, 300, p);
	const auto line = pixelsOf(cv, kRed);
	const auto band = pixelsOf(cv, tint(kRed, 0.78));
	ASSERT_FALSE(line.empty());
	ASSERT_FALSE(band.empty());
	const int yLine = line.front().second;
	int top = 1 << 20, bottom = -1;
	for (const auto& b : band) {
		top = std::min(top, b.second);
		bottom = std::max(bottom, b.second);
	}
	// symmetric about the line within a pixel; the red line itself is drawn over the band
	EXPECT_NEAR(yLine - top, bottom - yLine, 1.5);
	EXPECT_GT(bottom - top, 20);
}

TEST(Plot, ImageCellsTileTheirPartOfThePlotArea)
{
	// a 2 x 1 map over the left half of x in [0, 2]: blue on [0, 0.5), green on [0.5, 1)
	Canvas cv(400, 300);
	const Rgb blue{0, 0, 230}, green{0, 200, 0};
	Plot p;
	p.xMin = 0;
	p.xMax = 2;
	p.yMin = 0;
	p.yMax = 1;
	p.grid = false;
	p.image.x0 = 0;
	p.image.x1 = 1;
	p.image.y0 = 0;
	p.image.y1 = 1;
	p.image.nx = 2;
	p.image.ny = 1;
	p.image.cells = {blue, green};
	drawPlot(cv, 0, 0, 400, 300, p);
	const auto b = pixelsOf(cv, blue), g = pixelsOf(cv, green);
	ASSERT_FALSE(b.empty());
	ASSERT_FALSE(g.empty());
	int bMax = -1, gMin = 1 << 20, gMax = -1;
	for (const auto& q : b) bMax = std::max(bMax, q.first);
	for (const auto& q : g) {
		gMin = std::min(gMin, q.first);
		gMax = std::max(gMax, q.first);
	}
	// adjacent without a gap or an overlap, equal widths within a pixel
	EXPECT_EQ(gMin, bMax + 1);
	int bMin = 1 << 20;
	for (const auto& q : b) bMin = std::min(bMin, q.first);
	EXPECT_NEAR(bMax - bMin, gMax - gMin, 1.0);
	// each cell a full rectangle (tick marks drawn over its edge aside): its middle row is solid
	int bTop = 1 << 20, bBottom = -1;
	for (const auto& q : b) {
		bTop = std::min(bTop, q.second);
		bBottom = std::max(bBottom, q.second);
	}
	for (int x = bMin; x <= bMax; ++x) EXPECT_TRUE(cv.get(x, (bTop + bBottom) / 2) == blue) << x;
	EXPECT_GT(bBottom - bTop, 200);
}

TEST(Plot, PaletteRunsFromBlueToRed)
{
	const std::vector<Rgb> p = palette(36);
	ASSERT_EQ(p.size(), 36u);
	EXPECT_GT(p.front().b, p.front().r);
	EXPECT_GT(p.back().r, p.back().b);
	EXPECT_NE(p[10], p[11]);
}

}  // namespace
}  // namespace wb
