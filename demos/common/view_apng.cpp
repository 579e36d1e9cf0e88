#include "view_apng.h"

#include <cstdint>

#include <zlib.h>

#include "windborne/errors.h"

namespace wb {

namespace {

void put32(std::string& s, std::uint32_t v)
{
	for (int k = 3; k >= 0; --k) s += char((v >> (8 * k)) & 0xff);
}

void put16(std::string& s, std::uint16_t v)
{
	s += char(v >> 8);
	s += char(v & 0xff);
}

// length, type, data, CRC over type and data
void chunk(std::string& png, const char* type, const std::string& data)
{
	put32(png, std::uint32_t(data.size()));
	const std::string body = std::string(type, 4) + data;
	png += body;
	put32(png, std::uint32_t(crc32(0L, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
}

// the frame's scanlines (filter byte 0, RGB), deflated
std::string deflated(const Canvas& c)
{
	std::string raw;
	raw.reserve(std::size_t(c.height()) * (1 + 3 * std::size_t(c.width())));
	for (int y = 0; y < c.height(); ++y)
	{
		raw += char(0);
		for (int x = 0; x < c.width(); ++x)
		{
			const Rgb p = c.get(x, y);
			raw += char(p.r);
			raw += char(p.g);
			raw += char(p.b);
		}
	}
	uLongf n = compressBound(uLong(raw.size()));
	std::string out(n, '\0');
	if (compress2(reinterpret_cast<Bytef*>(&out[0]), &n, reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()), 6) != Z_OK)
		throw InputError("animated PNG: zlib compression failed");
	out.resize(n);
	return out;
}

}  // namespace

std::string encodeApng(const std::vector<Canvas>& frames, int delay_ms)
{
	if (frames.empty()) throw InputError("animated PNG: frames = 0 is out of range: must be >= 1");
	if (delay_ms < 1 || delay_ms > 65535)
		throw InputError("animated PNG: delay = " + std::to_string(delay_ms) + " ms is out of range: must be in [1, 65535]");
	const int w = frames.front().width(), h = frames.front().height();
	for (const Canvas& f : frames)
		if (f.width() != w || f.height() != h)
			throw InputError("animated PNG: a frame of " + std::to_string(f.width()) + "x" + std::to_string(f.height()) +
			                 " px: every frame must be " + std::to_string(w) + "x" + std::to_string(h) + " px");
	std::string png("\x89PNG\r\n\x1a\n", 8), d;
	put32(d, std::uint32_t(w));
	put32(d, std::uint32_t(h));
	d += char(8);  // bit depth
	d += char(2);  // colour type RGB
	d += std::string(3, '\0');  // deflate, adaptive filtering, no interlace
	chunk(png, "IHDR", d);
	d.clear();
	put32(d, std::uint32_t(frames.size()));
	put32(d, 0);  // loop forever
	chunk(png, "acTL", d);
	std::uint32_t sequence = 0;
	for (std::size_t i = 0; i < frames.size(); ++i)
	{
		// fcTL: full-frame region, delay delay_ms / 1000 s, no disposal, source blending
		d.clear();
		put32(d, sequence++);
		put32(d, std::uint32_t(w));
		put32(d, std::uint32_t(h));
		put32(d, 0);
		put32(d, 0);
		put16(d, std::uint16_t(delay_ms));
		put16(d, 1000);
		d += char(0);
		d += char(0);
		chunk(png, "fcTL", d);
		const std::string data = deflated(frames[i]);
		if (i == 0)
			chunk(png, "IDAT", data);
		else
		{
			d.clear();
			put32(d, sequence++);
			chunk(png, "fdAT", d + data);
		}
	}
	chunk(png, "IEND", "");
	return png;
}

}  // namespace wb
