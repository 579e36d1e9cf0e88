// Test support for tests/demos: an independent PNG decoder (8-bit RGB, non-interlaced) to read
// back the tools' pictures.
#ifndef WINDBORNE_TESTS_DEMOS_PNG_DECODE_H
#define WINDBORNE_TESTS_DEMOS_PNG_DECODE_H

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include <zlib.h>

#include "canvas.h"

namespace wb {
namespace testing_tools {

struct DecodedPng
{
	int width = 0, height = 0;
	std::vector<Rgb> pixels;  // row-major
	Rgb at(int x, int y) const { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
	std::vector<std::string> chunkTypes;
};

inline std::uint32_t be32(const std::string& s, std::size_t at)
{
	if (at + 4 > s.size()) throw std::runtime_error("truncated");
	return (std::uint32_t(std::uint8_t(s[at])) << 24) | (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
	       (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

inline int paeth(int a, int b, int c)
{
	const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
	if (pa <= pb && pa <= pc) return a;
	return pb <= pc ? b : c;
}

// a minimal PNG decoder for 8-bit RGB non-interlaced files (PNG spec sections 5, 9, 11):
// checks the signature, every chunk CRC, IHDR fields, and undoes all five filter types
inline DecodedPng decodePng(const std::string& png)
{
	static const std::string kSig("\x89PNG\r\n\x1a\n", 8);
	if (png.compare(0, 8, kSig) != 0) throw std::runtime_error("bad signature");
	DecodedPng out;
	std::string idat;
	std::size_t at = 8;
	bool sawEnd = false;
	while (at < png.size())
	{
		const std::uint32_t len = be32(png, at);
		if (at + 12 + len > png.size()) throw std::runtime_error("chunk overruns file");
		const std::string type = png.substr(at + 4, 4);
		const std::string data = png.substr(at + 8, len);
		const std::uint32_t crcStored = be32(png, at + 8 + len);
		const uLong crc = crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(png.data() + at + 4), len + 4);
		if (crc != crcStored) throw std::runtime_error("crc mismatch in " + type);
		out.chunkTypes.push_back(type);
		if (type == "IHDR")
		{
			if (len != 13) throw std::runtime_error("IHDR length");
			out.width = static_cast<int>(be32(data, 0));
			out.height = static_cast<int>(be32(data, 4));
			if (data[8] != 8 || data[9] != 2 || data[10] != 0 || data[11] != 0 || data[12] != 0)
				throw std::runtime_error("unsupported IHDR");
		}
		else if (type == "IDAT")
			idat += data;
		else if (type == "IEND")
		{
			sawEnd = true;
			at += 12 + len;
			break;
		}
		at += 12 + len;
	}
	if (!sawEnd || at != png.size()) throw std::runtime_error("missing IEND or trailing bytes");
	if (out.chunkTypes.empty() || out.chunkTypes.front() != "IHDR") throw std::runtime_error("IHDR not first");

	const std::size_t stride = static_cast<std::size_t>(out.width) * 3;
	std::vector<std::uint8_t> raw((stride + 1) * out.height);
	uLongf rawLen = raw.size();
	if (uncompress(raw.data(), &rawLen, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) != Z_OK)
		throw std::runtime_error("inflate failed");
	if (rawLen != raw.size()) throw std::runtime_error("wrong inflated size");

	std::vector<std::uint8_t> img(stride * out.height), prev(stride, 0);
	for (int y = 0; y < out.height; ++y)
	{
		const int filter = raw[(stride + 1) * y];
		const std::uint8_t* in = &raw[(stride + 1) * y + 1];
		std::uint8_t* row = &img[stride * y];
		for (std::size_t i = 0; i < stride; ++i)
		{
			const int a = i >= 3 ? row[i - 3] : 0, b = prev[i], c = i >= 3 ? prev[i - 3] : 0;
			int pred = 0;
			switch (filter)
			{
			case 0: pred = 0; break;
			case 1: pred = a; break;
			case 2: pred = b; break;
			case 3: pred = (a + b) / 2; break;
			case 4: pred = paeth(a, b, c); break;
			default: throw std::runtime_error("bad filter type");
			}
			row[i] = static_cast<std::uint8_t>(in[i] + pred);
		}
		std::copy(row, row + stride, prev.begin());
	}
	for (std::size_t i = 0; i < img.size(); i += 3) out.pixels.push_back(Rgb{img[i], img[i + 1], img[i + 2]});
	return out;
}

}  // namespace testing_tools
}  // namespace wb

#endif
