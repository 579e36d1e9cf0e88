// The animated PNG writer: chunk layout (acTL, fcTL, IDAT, fdAT), CRCs and the frames' pixels.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include <zlib.h>

#include "view_apng.h"
#include "windborne/errors.h"

namespace wb {
namespace {

struct Chunk
{
	std::string type, data;
	bool crcOk;
};

std::uint32_t be32(const std::string& s, std::size_t at)
{
	std::uint32_t v = 0;
	for (int k = 0; k < 4; ++k) v = (v << 8) | std::uint8_t(s[at + k]);
	return v;
}

std::vector<Chunk> chunks(const std::string& png)
{
	std::vector<Chunk> out;
	for (std::size_t at = 8; at + 12 <= png.size();)
	{
		const std::uint32_t n = be32(png, at);
		const std::string body = png.substr(at + 4, 4 + n);
		const std::uint32_t crc = std::uint32_t(crc32(0L, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size())));
		out.push_back({body.substr(0, 4), body.substr(4), crc == be32(png, at + 8 + n)});
		at += 12 + n;
	}
	return out;
}

std::string inflated(const std::string& z, std::size_t n)
{
	std::string out(n, '\0');
	uLongf len = uLongf(n);
	EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(&out[0]), &len, reinterpret_cast<const Bytef*>(z.data()), uLong(z.size())), Z_OK);
	EXPECT_EQ(len, n);
	return out;
}

TEST(ViewApng, ThreeFramesGiveActlFctlIdatFdatWithValidCrcsAndPixels)
{
	std::vector<Canvas> frames;
	for (int k = 0; k < 3; ++k)
	{
		frames.emplace_back(5, 4, Rgb{0, 0, 0});
		frames.back().set(k, 1, Rgb{200, std::uint8_t(10 * k), 7});
	}
	const std::string png = encodeApng(frames, 40);
	ASSERT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
	const std::vector<Chunk> c = chunks(png);
	std::vector<std::string> types;
	for (const Chunk& k : c)
	{
		types.push_back(k.type);
		EXPECT_TRUE(k.crcOk) << k.type;
	}
	const std::vector<std::string> want = {"IHDR", "acTL", "fcTL", "IDAT", "fcTL", "fdAT", "fcTL", "fdAT", "IEND"};
	ASSERT_EQ(types, want);
	EXPECT_EQ(be32(c[1].data, 0), 3u);  // frames
	EXPECT_EQ(be32(c[1].data, 4), 0u);  // loops forever
	// delay 40/1000 s in every fcTL; sequence numbers 0..4 over fcTL and fdAT
	for (int k : {2, 4, 6})
	{
		EXPECT_EQ(std::uint8_t(c[k].data[20]) * 256 + std::uint8_t(c[k].data[21]), 40);
		EXPECT_EQ(std::uint8_t(c[k].data[22]) * 256 + std::uint8_t(c[k].data[23]), 1000);
	}
	EXPECT_EQ(be32(c[2].data, 0), 0u);
	EXPECT_EQ(be32(c[5].data, 0), 2u);
	EXPECT_EQ(be32(c[8 - 1].data, 0), 4u);
	// each frame's marked pixel: row 1, filter byte then RGB triples
	const std::size_t rowBytes = 1 + 3 * 5;
	const std::string f0 = inflated(c[3].data, 4 * rowBytes), f2 = inflated(c[7].data.substr(4), 4 * rowBytes);
	EXPECT_EQ(std::uint8_t(f0[rowBytes + 1 + 0]), 200);
	EXPECT_EQ(std::uint8_t(f2[rowBytes + 1 + 3 * 2]), 200);
	EXPECT_EQ(std::uint8_t(f2[rowBytes + 1 + 3 * 2 + 1]), 20);
	EXPECT_EQ(std::uint8_t(f2[rowBytes + 1 + 0]), 0);
}

TEST(ViewApng, NoFramesUnequalSizesAndBadDelayAreRefused)
{
	EXPECT_THROW(encodeApng({}, 40), InputError);
	std::vector<Canvas> two{Canvas(4, 4), Canvas(5, 4)};
	EXPECT_THROW(encodeApng(two, 40), InputError);
	EXPECT_THROW(encodeApng({Canvas(4, 4)}, 0), InputError);
}

}  // namespace
}  // namespace wb
