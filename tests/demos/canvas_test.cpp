// tests for demos/common/canvas.cpp: PNG bytes decoded by an independent decoder written here,
// line endpoints and clipping, text extents.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <zlib.h>

#include "canvas.h"
#include "png_decode.h"
#include "windborne/errors.h"

namespace {

using wb::Canvas;
using wb::Rgb;
using wb::testing_tools::decodePng;
using wb::testing_tools::DecodedPng;

const Rgb kWhite{255, 255, 255}, kBlack{0, 0, 0}, kRed{255, 0, 0};

int countInk(const Canvas& c, Rgb bg)
{
	int n = 0;
	for (int y = 0; y < c.height(); ++y)
		for (int x = 0; x < c.width(); ++x) n += c.get(x, y) != bg;
	return n;
}

TEST(Canvas, PngRoundTripsEveryPixelExactly)
{
	// a deterministic pattern with all byte values in every channel
	Canvas c(37, 23, kBlack);
	for (int y = 0; y < c.height(); ++y)
		for (int x = 0; x < c.width(); ++x)
			c.set(x, y, Rgb{std::uint8_t(x * 7 + y), std::uint8_t(255 - x * 3 - y * 11), std::uint8_t((x * y) ^ 0x5a)});
	const DecodedPng d = decodePng(c.encodePng());
	ASSERT_EQ(d.width, 37);
	ASSERT_EQ(d.height, 23);
	ASSERT_EQ(d.chunkTypes.front(), "IHDR");
	ASSERT_EQ(d.chunkTypes.back(), "IEND");
	for (int y = 0; y < c.height(); ++y)
		for (int x = 0; x < c.width(); ++x) ASSERT_EQ(d.pixels[y * 37 + x], c.get(x, y)) << x << "," << y;
}

TEST(Canvas, PngDecoderRejectsACorruptedByte)
{
	// guards the decoder itself: a flipped bit in the IDAT payload must fail the CRC
	Canvas c(8, 8, kRed);
	std::string png = c.encodePng();
	png[8 + 25 + 10] ^= 0x01;  // signature (8) + IHDR chunk (25) + inside IDAT
	EXPECT_THROW(decodePng(png), std::runtime_error);
}

TEST(Canvas, WritePngIsAtomicAndDecodes)
{
	Canvas c(5, 4, kWhite);
	c.set(2, 1, kRed);
	const std::string path = ::testing::TempDir() + "wb_canvas_test.png";
	c.writePng(path);
	std::ifstream in(path, std::ios::binary);
	std::stringstream ss;
	ss << in.rdbuf();
	const DecodedPng d = decodePng(ss.str());
	EXPECT_EQ(d.pixels[1 * 5 + 2], kRed);
	EXPECT_EQ(d.pixels[0], kWhite);
	std::remove(path.c_str());
	// an unwritable path throws and leaves nothing behind
	EXPECT_THROW(c.writePng("/nonexistent-dir-wb/x.png"), wb::InputError);
}

TEST(Canvas, SetOutsideIsIgnoredAndGetOutsideThrows)
{
	Canvas c(4, 3, kWhite);
	c.set(-1, 0, kBlack);
	c.set(4, 0, kBlack);
	c.set(0, 3, kBlack);
	EXPECT_EQ(countInk(c, kWhite), 0);
	EXPECT_THROW(c.get(4, 0), wb::InputError);
	EXPECT_THROW(Canvas(0, 5), wb::InputError);
}

TEST(Canvas, LineDrawsBothEndpointsAndIsConnected)
{
	Canvas c(50, 40, kWhite);
	c.line(3, 5, 41, 30, kBlack);
	EXPECT_EQ(c.get(3, 5), kBlack);
	EXPECT_EQ(c.get(41, 30), kBlack);
	// a Bresenham line with |dx| >= |dy| has exactly one pixel per column between the endpoints
	EXPECT_EQ(countInk(c, kWhite), 41 - 3 + 1);
	for (int x = 3; x <= 41; ++x)
	{
		int n = 0;
		for (int y = 0; y < 40; ++y) n += c.get(x, y) == kBlack;
		EXPECT_EQ(n, 1) << "column " << x;
		// and it stays within half a pixel of the ideal line
		for (int y = 0; y < 40; ++y)
		{
			if (c.get(x, y) == kBlack)
			{
				EXPECT_LE(std::fabs(y - (5 + (x - 3) * 25.0 / 38.0)), 0.5 + 1e-9);
			}
		}
	}
}

TEST(Canvas, LineIsClippedToTheCanvas)
{
	// a horizontal line from far outside to far outside covers exactly the canvas row
	Canvas c(20, 10, kWhite);
	c.line(-1e9, 4, 1e9, 4, kBlack);
	EXPECT_EQ(countInk(c, kWhite), 20);
	for (int x = 0; x < 20; ++x) EXPECT_EQ(c.get(x, 4), kBlack);
	// a line that passes entirely outside draws nothing
	Canvas d(20, 10, kWhite);
	d.line(-5, -5, 30, -2, kBlack);
	d.line(-3, 20, -1, -20, kBlack);
	EXPECT_EQ(countInk(d, kWhite), 0);
	// a diagonal entering through a corner region keeps the 45-degree pixels inside
	Canvas e(10, 10, kWhite);
	e.line(-5, -5, 14, 14, kBlack);
	EXPECT_EQ(countInk(e, kWhite), 10);
	for (int i = 0; i < 10; ++i) EXPECT_EQ(e.get(i, i), kBlack);
	// NaN draws nothing
	Canvas f(10, 10, kWhite);
	f.line(std::nan(""), 1, 5, 5, kBlack);
	EXPECT_EQ(countInk(f, kWhite), 0);
}

TEST(Canvas, ThickLineHasItsWidth)
{
	Canvas c(30, 30, kWhite);
	c.line(5, 15, 25, 15, kBlack, 3);
	for (int x = 5; x <= 25; ++x)
	{
		int n = 0;
		for (int y = 0; y < 30; ++y) n += c.get(x, y) == kBlack;
		EXPECT_EQ(n, 3);
	}
	EXPECT_EQ(countInk(c, kWhite), 3 * (21 + 2));  // the square brush overhangs one px at each end
}

TEST(Canvas, FillRectAndCircle)
{
	Canvas c(20, 20, kWhite);
	c.fillRect(15, 12, 3, 4, kBlack);  // corners in any order, both inclusive
	EXPECT_EQ(countInk(c, kWhite), 13 * 9);
	Canvas d(41, 41, kWhite);
	d.circle(20, 20, 10, kBlack, true);
	// pixel count of a filled disc approximates pi r^2 (Gauss circle problem: error O(r))
	EXPECT_NEAR(countInk(d, kWhite), 3.14159265 * 100, 4 * 10.0);
	EXPECT_EQ(d.get(20, 20), kBlack);
	EXPECT_EQ(d.get(20, 9), kWhite);
	EXPECT_EQ(d.get(20, 10), kBlack);
	Canvas e(41, 41, kWhite);
	e.circle(20, 20, 10, kBlack, false);
	EXPECT_EQ(e.get(20, 20), kWhite);
	EXPECT_EQ(e.get(30, 20), kBlack);
	EXPECT_EQ(e.get(10, 20), kBlack);
}

// bounding box of the ink
struct Box
{
	int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};
Box inkBox(const Canvas& c, Rgb bg)
{
	Box b;
	for (int y = 0; y < c.height(); ++y)
		for (int x = 0; x < c.width(); ++x)
			if (c.get(x, y) != bg)
			{
				b.x0 = std::min(b.x0, x);
				b.y0 = std::min(b.y0, y);
				b.x1 = std::max(b.x1, x);
				b.y1 = std::max(b.y1, y);
			}
	return b;
}

TEST(Canvas, TextStaysWithinItsReportedBox)
{
	const std::string s = "Fy [N] = -9.81*m/(x_2^2) 100% <q>";
	for (int scale : {1, 2, 3})
	{
		Canvas c(400, 60, kWhite);
		const int x = 7, y = 11;
		c.text(x, y, s, kBlack, scale);
		const Box b = inkBox(c, kWhite);
		const int w = c.textWidth(s, scale), h = c.textHeight(scale);
		EXPECT_GE(b.x0, x);
		EXPECT_GE(b.y0, y);
		EXPECT_LE(b.x1, x + w - 1);
		EXPECT_LE(b.y1, y + h - 1);
		// and the box is tight: 'F' inks the first column and the top row; '_' and 'q' the descenders
		EXPECT_EQ(b.x0, x);
		EXPECT_EQ(b.y0, y);
		EXPECT_GE(b.y1, y + 7 * scale);
	}
	Canvas c(10, 10);
	EXPECT_EQ(c.textWidth(""), 0);
	EXPECT_EQ(c.textWidth("ab", 2), 2 * c.textWidth("ab", 1));
}

TEST(Canvas, VerticalTextIsTheRotatedHorizontalText)
{
	const std::string s = "height y [m]";
	Canvas h(100, 20, kWhite), v(20, 100, kWhite);
	h.text(0, 0, s, kBlack, 1);
	v.textVertical(0, 0, s, kBlack, 1);
	const int w = h.textWidth(s), th = h.textHeight();
	// 90 deg ccw: horizontal pixel (gx, gy) lands at (gy, w - 1 - gx)
	for (int gy = 0; gy < th; ++gy)
		for (int gx = 0; gx < w; ++gx) ASSERT_EQ(h.get(gx, gy), v.get(gy, w - 1 - gx)) << gx << "," << gy;
	EXPECT_EQ(countInk(h, kWhite), countInk(v, kWhite));
}

TEST(Canvas, EveryPrintableGlyphHasInkExceptSpace)
{
	// each character 33..126 must be visible and distinct from every other one
	std::vector<std::vector<bool>> seen;
	for (int ch = 32; ch <= 126; ++ch)
	{
		Canvas c(6, 9, kWhite);
		c.text(0, 0, std::string(1, char(ch)), kBlack);
		std::vector<bool> bits;
		for (int y = 0; y < 9; ++y)
			for (int x = 0; x < 6; ++x) bits.push_back(c.get(x, y) != kWhite);
		const int ink = countInk(c, kWhite);
		if (ch == ' ')
			EXPECT_EQ(ink, 0);
		else
			EXPECT_GT(ink, 0) << "glyph '" << char(ch) << "'";
		for (std::size_t k = 0; k < seen.size(); ++k)
			EXPECT_NE(seen[k], bits) << "glyphs '" << char(32 + k) << "' and '" << char(ch) << "' look identical";
		seen.push_back(bits);
	}
}

}  // namespace
