// windborne demos: a small RGB raster canvas with lines, rectangles, circles, a built-in bitmap
// font and an 8-bit RGB PNG encoder (zlib only). Pixel (0, 0) is the top-left corner, x grows to
// the right and y downwards; pixel (x, y) covers the square [x - 0.5, x + 0.5] x [y - 0.5, y + 0.5].
#ifndef WINDBORNE_DEMOS_CANVAS_H
#define WINDBORNE_DEMOS_CANVAS_H

#include <cstdint>
#include <string>
#include <vector>

namespace wb {

struct Rgb
{
	std::uint8_t r, g, b;
};

inline bool operator==(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
inline bool operator!=(const Rgb& a, const Rgb& b) { return !(a == b); }

class Canvas
{
public:
	// throws wb::InputError unless 1 <= width, height <= 16384 pixels
	Canvas(int width, int height, Rgb background = {255, 255, 255});
	int width() const { return m_width; }
	int height() const { return m_height; }

	// sets one pixel; pixels outside the canvas are ignored
	void set(int x, int y, Rgb c);
	// the pixel colour; throws wb::InputError outside the canvas
	Rgb get(int x, int y) const;

	// straight line between pixel-centre coordinates, clipped to the canvas. Endpoints are
	// rounded to the nearest pixel and both are drawn. thickness >= 1 stamps a square brush of
	// that many pixels centred on the line. Non-finite coordinates draw nothing.
	void line(double x0, double y0, double x1, double y1, Rgb c, int thickness = 1);
	// fills the rectangle with corners (x0, y0) and (x1, y1), both inclusive, in any order; clipped
	void fillRect(int x0, int y0, int x1, int y1, Rgb c);
	// circle of radius r [px] about (cx, cy): the pixels whose centre lies within 0.5 px of the
	// circumference, or within r of the centre if filled; clipped
	void circle(double cx, double cy, double r, Rgb c, bool filled = false);

	// text in the built-in 5x7 bitmap font (cell 6 x 9 px at scale 1, with two descender rows),
	// top-left anchor. Characters outside printable ASCII 32-126 draw as '?'.
	void text(int x, int y, const std::string& s, Rgb c, int scale = 1);
	// the same text rotated 90 degrees counter-clockwise (reads bottom to top); (x, y) is the
	// top-left corner of its bounding box, which is textHeight() wide and textWidth() tall
	void textVertical(int x, int y, const std::string& s, Rgb c, int scale = 1);
	// width of the inked box of s [px] (no trailing gap); 0 for an empty string
	int textWidth(const std::string& s, int scale = 1) const;
	// height of a text line [px], including the descender rows
	int textHeight(int scale = 1) const;

	// the image as an 8-bit RGB PNG file (one IDAT chunk, zlib deflate, filter 0)
	std::string encodePng() const;
	// writes encodePng() atomically (temporary file + rename, demos/common/atomic_file.h)
	void writePng(const std::string& path) const;

private:
	void stamp(int x, int y, Rgb c, int thickness);
	void glyph(int x, int y, char ch, Rgb c, int scale, bool vertical, int boxLength);

	int m_width, m_height;
	std::vector<std::uint8_t> m_rgb;  // row-major, 3 bytes per pixel
};

}  // namespace wb

#endif
