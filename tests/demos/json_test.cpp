// Tests of demos/common/json.h: round-trip numbers, escaping, NaN/inf as null, the reader.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

#include "json.h"
#include "windborne/errors.h"

namespace wb {
namespace {

TEST(Json, NumbersRoundTripExactly)
{
	// fixed-seed random doubles over many magnitudes read back bit for bit
	std::mt19937_64 rng(12345);
	std::uniform_real_distribution<double> mant(-1.0, 1.0);
	std::uniform_int_distribution<int> ex(-300, 300);
	for (int i = 0; i < 2000; ++i) {
		const double v = std::ldexp(mant(rng), ex(rng));
		const std::string s = jsonNumber(v);
		EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
	}
	EXPECT_EQ(jsonNumber(0.1), "0.1");
	EXPECT_EQ(jsonNumber(3), "3");
	EXPECT_EQ(jsonNumber(180), "180");
	EXPECT_EQ(jsonNumber(-85), "-85");
	EXPECT_EQ(jsonNumber(1e20), "1e+20");
	EXPECT_EQ(jsonNumber(123456789.5), "123456789.5");
	EXPECT_EQ(jsonNumber(-2.5e-7), "-2.5e-07");
	EXPECT_EQ(jsonNumber(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
}

TEST(Json, NonFiniteNumbersAreWrittenAsNull)
{
	const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
	EXPECT_EQ(jsonNumber(nan), "null");
	EXPECT_EQ(jsonNumber(inf), "null");
	EXPECT_EQ(jsonNumber(-inf), "null");
	EXPECT_TRUE(Json{nan}.isNull());
	Json o = Json::object();
	o.set("flight_time", nan).set("range", -inf);
	EXPECT_EQ(o.dump(0), "{\"flight_time\":null,\"range\":null}");
	EXPECT_TRUE(parseJson(o.dump(2))["flight_time"].isNull());
}

TEST(Json, InvalidUtf8IsReplacedNotThrown)
{
	EXPECT_EQ(jsonString("a\xff"), "\"a\xef\xbf\xbd\"");  // U+FFFD
}

TEST(Json, StringsAreEscaped)
{
	EXPECT_EQ(jsonString("a\"b\\c\n\t\x01"), "\"a\\\"b\\\\c\\n\\t\\u0001\"");
	const std::string weird = std::string("quote\" back\\ nl\n tab\t ctl\x1f utf8 \xc3\xa9");
	EXPECT_EQ(parseJson(jsonString(weird)).asString(), weird);
}

TEST(Json, DocumentRoundTrip)
{
	Json o = Json::object();
	o.set("K", 8.333196).set("landed", Json(true)).set("impact", Json()).set("mode", Json("flutter"));
	Json a = Json::array();
	a.push(Json(1)).push(Json(2.5)).push(Json("x"));
	o.set("list", a);
	Json inner = Json::object();
	inner.set("t", 1.0 / 3.0);
	o.set("inner", inner);
	for (int indent : {0, 2}) {
		const Json back = parseJson(o.dump(indent));
		EXPECT_EQ(back["K"].asNumber(), 8.333196);
		EXPECT_TRUE(back["landed"].asBool());
		EXPECT_TRUE(back["impact"].isNull());
		EXPECT_EQ(back["mode"].asString(), "flutter");
		ASSERT_EQ(back["list"].size(), 3u);
		EXPECT_EQ(back["list"][1].asNumber(), 2.5);
		EXPECT_EQ(back["inner"]["t"].asNumber(), 1.0 / 3.0);
		// key order is kept
		EXPECT_EQ(back.members()[0].first, "K");
		EXPECT_EQ(back.members()[5].first, "inner");
	}
	EXPECT_EQ(o.dump(0), "{\"K\":8.333196,\"landed\":true,\"impact\":null,\"mode\":\"flutter\",\"list\":[1,2.5,\"x\"],"
	                     "\"inner\":{\"t\":0.3333333333333333}}");
}

TEST(Json, SetReplacesExistingKey)
{
	Json o = Json::object();
	o.set("a", 1.0).set("a", 2.0);
	EXPECT_EQ(o.size(), 1u);
	EXPECT_EQ(o["a"].asNumber(), 2.0);
}

TEST(Json, ReaderRejectsMalformedDocuments)
{
	for (const char* bad : {"", "{", "{\"a\":}", "[1,]", "[1 2]", "{\"a\":1,\"a\":2}", "01", "1.", "-", "NaN",
	                        "Infinity", "\"unterminated", "{\"a\" 1}", "[1] x", "\"\\x\"", "tru", "\"\\ud800\""})
		EXPECT_THROW(parseJson(bad), InputError) << bad;
	EXPECT_EQ(parseJson(" [ -0.5e+2 , true , null ] ")[0].asNumber(), -50.0);
	EXPECT_EQ(parseJson("\"\\u00e9\\ud83d\\ude00\"").asString(), "\xc3\xa9\xf0\x9f\x98\x80");
}

TEST(Json, AccessorsCheckTypes)
{
	const Json j = parseJson("{\"a\": [1], \"s\": \"x\"}");
	EXPECT_THROW(j["a"].asNumber(), InputError);
	EXPECT_THROW(j["s"].asBool(), InputError);
	EXPECT_THROW(j["missing"], InputError);
	EXPECT_THROW(j["a"][1], InputError);
	EXPECT_FALSE(j.has("missing"));
}

}  // namespace
}  // namespace wb
