#include "canvas.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <zlib.h>

#include "atomic_file.h"
#include "windborne/errors.h"

namespace wb {

namespace {

// the font: our own 5x7 design in a 5x9 cell (rows 0-6 above the baseline, rows 7-8 for
// descenders). '#' is ink; missing trailing rows are blank.
struct GlyphArt
{
	char c;
	const char* rows[9];
};

const GlyphArt kFont[] = {
	{' ', {}},
	{'!', {"..#..", "..#..", "..#..", "..#..", "..#..", ".....", "..#.."}},
	{'"', {".#.#.", ".#.#.", ".#.#."}},
	{'#', {".#.#.", ".#.#.", "#####", ".#.#.", "#####", ".#.#.", ".#.#."}},
	{'$', {"..#..", ".####", "#.#..", ".###.", "..#.#", "####.", "..#.."}},
	{'%', {"##...", "##..#", "...#.", "..#..", ".#...", "#..##", "...##"}},
	{'&', {".##..", "#..#.", "#.#..", ".#...", "#.#.#", "#..#.", ".##.#"}},
	{'\'', {"..#..", "..#..", ".#..."}},
	{'(', {"...#.", "..#..", ".#...", ".#...", ".#...", "..#..", "...#."}},
	{')', {".#...", "..#..", "...#.", "...#.", "...#.", "..#..", ".#..."}},
	{'*', {".....", "..#..", "#.#.#", ".###.", "#.#.#", "..#..", "....."}},
	{'+', {".....", "..#..", "..#..", "#####", "..#..", "..#..", "....."}},
	{',', {".....", ".....", ".....", ".....", ".....", "..##.", "..##.", "...#.", "..#.."}},
	{'-', {".....", ".....", ".....", "#####", ".....", ".....", "....."}},
	{'.', {".....", ".....", ".....", ".....", ".....", ".##..", ".##.."}},
	{'/', {".....", "....#", "...#.", "..#..", ".#...", "#....", "....."}},
	{'0', {".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###."}},
	{'1', {"..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."}},
	{'2', {".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"}},
	{'3', {"#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###."}},
	{'4', {"...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."}},
	{'5', {"#####", "#....", "####.", "....#", "....#", "#...#", ".###."}},
	{'6', {"..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###."}},
	{'7', {"#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#..."}},
	{'8', {".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###."}},
	{'9', {".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##.."}},
	{':', {".....", ".##..", ".##..", ".....", ".##..", ".##..", "....."}},
	{';', {".....", ".##..", ".##..", ".....", ".##..", ".##..", "..#..", ".#..."}},
	{'<', {"...#.", "..#..", ".#...", "#....", ".#...", "..#..", "...#."}},
	{'=', {".....", ".....", "#####", ".....", "#####", ".....", "....."}},
	{'>', {".#...", "..#..", "...#.", "....#", "...#.", "..#..", ".#..."}},
	{'?', {".###.", "#...#", "....#", "...#.", "..#..", ".....", "..#.."}},
	{'@', {".###.", "#...#", "....#", ".##.#", "#.#.#", "#.#.#", ".###."}},
	{'A', {".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"}},
	{'B', {"####.", "#...#", "#...#", "####.", "#...#", "#...#", "####."}},
	{'C', {".###.", "#...#", "#....", "#....", "#....", "#...#", ".###."}},
	{'D', {"###..", "#..#.", "#...#", "#...#", "#...#", "#..#.", "###.."}},
	{'E', {"#####", "#....", "#....", "####.", "#....", "#....", "#####"}},
	{'F', {"#####", "#....", "#....", "####.", "#....", "#....", "#...."}},
	{'G', {".###.", "#...#", "#....", "#.###", "#...#", "#...#", ".####"}},
	{'H', {"#...#", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"}},
	{'I', {".###.", "..#..", "..#..", "..#..", "..#..", "..#..", ".###."}},
	{'J', {"..###", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##.."}},
	{'K', {"#...#", "#..#.", "#.#..", "##...", "#.#..", "#..#.", "#...#"}},
	{'L', {"#....", "#....", "#....", "#....", "#....", "#....", "#####"}},
	{'M', {"#...#", "##.##", "#.#.#", "#.#.#", "#...#", "#...#", "#...#"}},
	{'N', {"#...#", "#...#", "##..#", "#.#.#", "#..##", "#...#", "#...#"}},
	{'O', {".###.", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."}},
	{'P', {"####.", "#...#", "#...#", "####.", "#....", "#....", "#...."}},
	{'Q', {".###.", "#...#", "#...#", "#...#", "#.#.#", "#..#.", ".##.#"}},
	{'R', {"####.", "#...#", "#...#", "####.", "#.#..", "#..#.", "#...#"}},
	{'S', {".####", "#....", "#....", ".###.", "....#", "....#", "####."}},
	{'T', {"#####", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."}},
	{'U', {"#...#", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."}},
	{'V', {"#...#", "#...#", "#...#", "#...#", "#...#", ".#.#.", "..#.."}},
	{'W', {"#...#", "#...#", "#...#", "#.#.#", "#.#.#", "#.#.#", ".#.#."}},
	{'X', {"#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#"}},
	{'Y', {"#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#.."}},
	{'Z', {"#####", "....#", "...#.", "..#..", ".#...", "#....", "#####"}},
	{'[', {".###.", ".#...", ".#...", ".#...", ".#...", ".#...", ".###."}},
	{'\\', {".....", "#....", ".#...", "..#..", "...#.", "....#", "....."}},
	{']', {".###.", "...#.", "...#.", "...#.", "...#.", "...#.", ".###."}},
	{'^', {"..#..", ".#.#.", "#...#"}},
	{'_', {".....", ".....", ".....", ".....", ".....", ".....", ".....", "#####"}},
	{'`', {".#...", "..#.."}},
	{'a', {".....", ".....", ".###.", "....#", ".####", "#...#", ".####"}},
	{'b', {"#....", "#....", "####.", "#...#", "#...#", "#...#", "####."}},
	{'c', {".....", ".....", ".###.", "#....", "#....", "#...#", ".###."}},
	{'d', {"....#", "....#", ".####", "#...#", "#...#", "#...#", ".####"}},
	{'e', {".....", ".....", ".###.", "#...#", "#####", "#....", ".###."}},
	{'f', {"..##.", ".#..#", ".#...", "###..", ".#...", ".#...", ".#..."}},
	{'g', {".....", ".....", ".####", "#...#", "#...#", "#...#", ".####", "....#", ".###."}},
	{'h', {"#....", "#....", "#.##.", "##..#", "#...#", "#...#", "#...#"}},
	{'i', {"..#..", ".....", ".##..", "..#..", "..#..", "..#..", ".###."}},
	{'j', {"...#.", ".....", "..##.", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##.."}},
	{'k', {"#....", "#....", "#..#.", "#.#..", "##...", "#.#..", "#..#."}},
	{'l', {".##..", "..#..", "..#..", "..#..", "..#..", "..#..", ".###."}},
	{'m', {".....", ".....", "##.#.", "#.#.#", "#.#.#", "#.#.#", "#.#.#"}},
	{'n', {".....", ".....", "#.##.", "##..#", "#...#", "#...#", "#...#"}},
	{'o', {".....", ".....", ".###.", "#...#", "#...#", "#...#", ".###."}},
	{'p', {".....", ".....", "####.", "#...#", "#...#", "#...#", "####.", "#....", "#...."}},
	{'q', {".....", ".....", ".####", "#...#", "#...#", "#...#", ".####", "....#", "....#"}},
	{'r', {".....", ".....", "#.##.", "##..#", "#....", "#....", "#...."}},
	{'s', {".....", ".....", ".####", "#....", ".###.", "....#", "####."}},
	{'t', {".#...", ".#...", "###..", ".#...", ".#...", ".#..#", "..##."}},
	{'u', {".....", ".....", "#...#", "#...#", "#...#", "#..##", ".##.#"}},
	{'v', {".....", ".....", "#...#", "#...#", "#...#", ".#.#.", "..#.."}},
	{'w', {".....", ".....", "#...#", "#...#", "#.#.#", "#.#.#", ".#.#."}},
	{'x', {".....", ".....", "#...#", ".#.#.", "..#..", ".#.#.", "#...#"}},
	{'y', {".....", ".....", "#...#", "#...#", "#...#", "#...#", ".####", "....#", ".###."}},
	{'z', {".....", ".....", "#####", "...#.", "..#..", ".#...", "#####"}},
	{'{', {"...#.", "..#..", "..#..", ".#...", "..#..", "..#..", "...#."}},
	{'|', {"..#..", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."}},
	{'}', {".#...", "..#..", "..#..", "...#.", "..#..", "..#..", ".#..."}},
	{'~', {".....", ".....", ".#...", "#.#.#", "...#.", ".....", "....."}},
};

constexpr int kGlyphW = 5, kGlyphH = 9, kAdvance = 6;

// bitmaps indexed by character code - 32: bit (4 - col) of row set = ink
struct FontTable
{
	std::uint8_t rows[95][kGlyphH] = {};
	FontTable()
	{
		for (const GlyphArt& g : kFont)
		{
			const int i = static_cast<unsigned char>(g.c) - 32;
			for (int r = 0; r < kGlyphH; ++r)
			{
				const char* row = g.rows[r];
				if (!row) continue;
				for (int col = 0; col < kGlyphW && row[col]; ++col)
					if (row[col] == '#') rows[i][r] |= static_cast<std::uint8_t>(1u << (kGlyphW - 1 - col));
			}
		}
	}
};

const FontTable& font()
{
	static const FontTable table;
	return table;
}

void appendBe32(std::string& out, std::uint32_t v)
{
	out.push_back(static_cast<char>((v >> 24) & 0xff));
	out.push_back(static_cast<char>((v >> 16) & 0xff));
	out.push_back(static_cast<char>((v >> 8) & 0xff));
	out.push_back(static_cast<char>(v & 0xff));
}

// one PNG chunk: length, type, data, crc32(type + data)
void appendChunk(std::string& out, const char* type, const std::string& data)
{
	appendBe32(out, static_cast<std::uint32_t>(data.size()));
	const std::size_t start = out.size();
	out.append(type, 4);
	out.append(data);
	uLong crc = crc32(0L, Z_NULL, 0);
	crc = crc32(crc, reinterpret_cast<const Bytef*>(out.data() + start), static_cast<uInt>(out.size() - start));
	appendBe32(out, static_cast<std::uint32_t>(crc));
}

// Liang-Barsky clip of the segment to [lo, hi] in x and y; false if nothing is left
bool clipSegment(double& x0, double& y0, double& x1, double& y1, double xlo, double xhi, double ylo, double yhi)
{
	double t0 = 0, t1 = 1;
	const double dx = x1 - x0, dy = y1 - y0;
	const double p[4] = {-dx, dx, -dy, dy};
	const double q[4] = {x0 - xlo, xhi - x0, y0 - ylo, yhi - y0};
	for (int i = 0; i < 4; ++i)
	{
		if (p[i] == 0)
		{
			if (q[i] < 0) return false;
			continue;
		}
		const double r = q[i] / p[i];
		if (p[i] < 0)
			t0 = std::max(t0, r);
		else
			t1 = std::min(t1, r);
		if (t0 > t1) return false;
	}
	const double ax = x0 + t0 * dx, ay = y0 + t0 * dy;
	const double bx = x0 + t1 * dx, by = y0 + t1 * dy;
	x0 = ax; y0 = ay; x1 = bx; y1 = by;
	return true;
}

}  // namespace

Canvas::Canvas(int width, int height, Rgb background) : m_width(width), m_height(height)
{
	if (width < 1 || width > 16384)
		throw InputError("canvas width = " + std::to_string(width) + " px is out of range: must be in [1, 16384] px");
	if (height < 1 || height > 16384)
		throw InputError("canvas height = " + std::to_string(height) + " px is out of range: must be in [1, 16384] px");
	m_rgb.resize(static_cast<std::size_t>(width) * height * 3);
	for (std::size_t i = 0; i < m_rgb.size(); i += 3)
	{
		m_rgb[i] = background.r;
		m_rgb[i + 1] = background.g;
		m_rgb[i + 2] = background.b;
	}
}

void Canvas::set(int x, int y, Rgb c)
{
	if (x < 0 || y < 0 || x >= m_width || y >= m_height) return;
	std::uint8_t* p = &m_rgb[(static_cast<std::size_t>(y) * m_width + x) * 3];
	p[0] = c.r;
	p[1] = c.g;
	p[2] = c.b;
}

Rgb Canvas::get(int x, int y) const
{
	if (x < 0 || y < 0 || x >= m_width || y >= m_height)
		throw InputError("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
		                 std::to_string(m_width) + " x " + std::to_string(m_height) + " canvas");
	const std::uint8_t* p = &m_rgb[(static_cast<std::size_t>(y) * m_width + x) * 3];
	return Rgb{p[0], p[1], p[2]};
}

void Canvas::stamp(int x, int y, Rgb c, int thickness)
{
	if (thickness <= 1)
	{
		set(x, y, c);
		return;
	}
	const int lo = -(thickness - 1) / 2, hi = thickness / 2;
	for (int dy = lo; dy <= hi; ++dy)
		for (int dx = lo; dx <= hi; ++dx) set(x + dx, y + dy, c);
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb c, int thickness)
{
	if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
	thickness = std::max(1, thickness);
	// clip to the canvas grown by the brush, so thick lines along the border keep their width
	const double m = thickness + 1.0;
	if (!clipSegment(x0, y0, x1, y1, -m, m_width - 1 + m, -m, m_height - 1 + m)) return;
	// Bresenham between the rounded endpoints
	int ax = static_cast<int>(std::lround(x0)), ay = static_cast<int>(std::lround(y0));
	const int bx = static_cast<int>(std::lround(x1)), by = static_cast<int>(std::lround(y1));
	const int dx = std::abs(bx - ax), dy = -std::abs(by - ay);
	const int sx = ax < bx ? 1 : -1, sy = ay < by ? 1 : -1;
	int err = dx + dy;
	for (;;)
	{
		stamp(ax, ay, c, thickness);
		if (ax == bx && ay == by) break;
		const int e2 = 2 * err;
		if (e2 >= dy)
		{
			err += dy;
			ax += sx;
		}
		if (e2 <= dx)
		{
			err += dx;
			ay += sy;
		}
	}
}

void Canvas::fillRect(int x0, int y0, int x1, int y1, Rgb c)
{
	if (x0 > x1) std::swap(x0, x1);
	if (y0 > y1) std::swap(y0, y1);
	x0 = std::max(x0, 0);
	y0 = std::max(y0, 0);
	x1 = std::min(x1, m_width - 1);
	y1 = std::min(y1, m_height - 1);
	for (int y = y0; y <= y1; ++y)
		for (int x = x0; x <= x1; ++x) set(x, y, c);
}

void Canvas::circle(double cx, double cy, double r, Rgb c, bool filled)
{
	if (!std::isfinite(cx) || !std::isfinite(cy) || !std::isfinite(r) || r < 0) return;
	const double reach = r + 1.0;
	const int xlo = static_cast<int>(std::max(0.0, std::floor(cx - reach)));
	const int xhi = static_cast<int>(std::min(m_width - 1.0, std::ceil(cx + reach)));
	const int ylo = static_cast<int>(std::max(0.0, std::floor(cy - reach)));
	const int yhi = static_cast<int>(std::min(m_height - 1.0, std::ceil(cy + reach)));
	for (int y = ylo; y <= yhi; ++y)
		for (int x = xlo; x <= xhi; ++x)
		{
			const double d = std::hypot(x - cx, y - cy);
			if (filled ? d <= r + 1e-9 : std::fabs(d - r) <= 0.5) set(x, y, c);
		}
}

void Canvas::glyph(int x, int y, char ch, Rgb c, int scale, bool vertical, int boxLength)
{
	int code = static_cast<unsigned char>(ch);
	if (code < 32 || code > 126) code = '?';
	const std::uint8_t* rows = font().rows[code - 32];
	for (int r = 0; r < kGlyphH; ++r)
		for (int col = 0; col < kGlyphW; ++col)
		{
			if (!(rows[r] & (1u << (kGlyphW - 1 - col)))) continue;
			for (int sy = 0; sy < scale; ++sy)
				for (int sx = 0; sx < scale; ++sx)
				{
					// gx along the text, gy down the line
					const int gx = x + col * scale + sx, gy = r * scale + sy;
					if (vertical)
						set(y + gy, boxLength - 1 - gx, c);  // here x = pen offset, y = box left
					else
						set(gx, y + gy, c);
				}
		}
}

void Canvas::text(int x, int y, const std::string& s, Rgb c, int scale)
{
	scale = std::max(1, scale);
	for (std::size_t i = 0; i < s.size(); ++i)
		glyph(x + static_cast<int>(i) * kAdvance * scale, y, s[i], c, scale, false, 0);
}

void Canvas::textVertical(int x, int y, const std::string& s, Rgb c, int scale)
{
	scale = std::max(1, scale);
	// pen offsets along the text map to rows counted up from the bottom of the box
	const int bottom = y + textWidth(s, scale);
	for (std::size_t i = 0; i < s.size(); ++i)
		glyph(static_cast<int>(i) * kAdvance * scale, x, s[i], c, scale, true, bottom);
}

int Canvas::textWidth(const std::string& s, int scale) const
{
	scale = std::max(1, scale);
	if (s.empty()) return 0;
	return (static_cast<int>(s.size()) * kAdvance - (kAdvance - kGlyphW)) * scale;
}

int Canvas::textHeight(int scale) const
{
	return kGlyphH * std::max(1, scale);
}

std::string Canvas::encodePng() const
{
	// raw scanlines, each with filter byte 0 (none)
	const std::size_t stride = static_cast<std::size_t>(m_width) * 3;
	std::string raw;
	raw.resize((stride + 1) * m_height);
	for (int y = 0; y < m_height; ++y)
	{
		raw[(stride + 1) * y] = 0;
		std::memcpy(&raw[(stride + 1) * y + 1], &m_rgb[stride * y], stride);
	}
	uLongf zlen = compressBound(static_cast<uLong>(raw.size()));
	std::string z(zlen, '\0');
	if (compress2(reinterpret_cast<Bytef*>(&z[0]), &zlen, reinterpret_cast<const Bytef*>(raw.data()),
	              static_cast<uLong>(raw.size()), 6) != Z_OK)
		throw SimulationError("png: zlib compress2 failed");
	z.resize(zlen);

	std::string png("\x89PNG\r\n\x1a\n", 8);
	std::string ihdr;
	appendBe32(ihdr, static_cast<std::uint32_t>(m_width));
	appendBe32(ihdr, static_cast<std::uint32_t>(m_height));
	ihdr.push_back(8);  // bit depth
	ihdr.push_back(2);  // colour type: RGB
	ihdr.push_back(0);  // deflate
	ihdr.push_back(0);  // adaptive filtering
	ihdr.push_back(0);  // no interlace
	appendChunk(png, "IHDR", ihdr);
	appendChunk(png, "IDAT", z);
	appendChunk(png, "IEND", std::string());
	return png;
}

void Canvas::writePng(const std::string& path) const
{
	writeFileAtomically(path, encodePng());
}

}  // namespace wb
