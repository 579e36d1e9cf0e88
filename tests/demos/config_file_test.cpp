// The configuration-file reader: values, places and the errors a misspelt or out-of-range key gives.
#include "config_file.h"

#include <windborne/errors.h>

#include <gtest/gtest.h>

#include <functional>
#include <string>

using wb::InputError;
using wb::config::ConfigNode;
using wb::config::ConfigTable;
using wb::config::parseConfigText;

namespace {

std::string errorOf(const std::function<void()>& f)
{
	try
	{
		f();
	}
	catch (const InputError& e)
	{
		return e.what();
	}
	return "";
}

}  // namespace

TEST(ConfigFile, ReadsNumbersStringsArraysAndTablesWithTheirLines)
{
	const ConfigNode root = parseConfigText("duration = 12\nname = 'roof'\n[wind]\nspeed = 20.5\n"
	                                        "[[plate]]\nsize = [1.0, 1.0, 0.0254]\n[[plate]]\nsize = [2, 1, 0.01]\n",
	                                        "s.toml");
	ConfigTable top(root, "top level");
	EXPECT_EQ(top.integer("duration", 0, 1, 100), 12);
	EXPECT_EQ(top.string("name", ""), "roof");
	ConfigTable wind(*top.table("wind"), "[wind]");
	EXPECT_DOUBLE_EQ(wind.number("speed", 0.0, 100.0, "m/s"), 20.5);
	const auto plates = top.tables("plate");
	ASSERT_EQ(plates.size(), 2u);
	ConfigTable second(*plates[1], "[[plate]] 2");
	const auto size = second.numbers("size", 3, 0.0, 100.0, "m");
	EXPECT_DOUBLE_EQ(size[0], 2.0);
	EXPECT_DOUBLE_EQ(size[2], 0.01);
	EXPECT_EQ(plates[1]->line, 7);
	EXPECT_NO_THROW(top.finish());
}

TEST(ConfigFile, AnUnknownKeyIsRefusedWithItsLineAndTheKnownKeys)
{
	const ConfigNode root = parseConfigText("speed = 20\nexponnent = 0.2\n", "w.toml");
	ConfigTable wind(root, "[wind]");
	wind.number("speed", 0.0, 100.0, "m/s");
	wind.number("exponent", 0.14, 0.0, 1.0);
	const std::string message = errorOf([&] { wind.finish(); });
	EXPECT_NE(message.find("w.toml:2"), std::string::npos) << message;
	EXPECT_NE(message.find("unknown key 'exponnent'"), std::string::npos) << message;
	EXPECT_NE(message.find("exponent, speed"), std::string::npos) << message;
}

TEST(ConfigFile, AnOutOfRangeNumberNamesTheKeyTheValueAndTheRange)
{
	const ConfigNode root = parseConfigText("mass = -3\n", "p.toml");
	ConfigTable plate(root, "[plate]");
	const std::string message = errorOf([&] { plate.number("mass", 0.0, 1e6, "kg"); });
	EXPECT_NE(message.find("p.toml:1: mass = -3 kg in [plate] is out of range: must be in [0, 1000000] kg"),
	          std::string::npos)
	    << message;
}

TEST(ConfigFile, WrongTypesMissingKeysAndBadChoicesAreRefused)
{
	const ConfigNode root = parseConfigText("mass = 'heavy'\nmodel = 'qs9'\nsize = [1, 2]\n", "p.toml");
	ConfigTable plate(root, "[plate]");
	EXPECT_NE(errorOf([&] { plate.number("mass", 0.0, 1e6); }).find("must be a number, not a string"),
	          std::string::npos);
	EXPECT_NE(errorOf([&] { plate.number("length", 0.0, 1e6); }).find("key 'length' is missing in [plate]"),
	          std::string::npos);
	EXPECT_NE(errorOf([&] { plate.choice("model", "qs2", {"qs1", "qs2"}); }).find("'qs9' in [plate] is not one of: qs1, qs2"),
	          std::string::npos);
	EXPECT_NE(errorOf([&] { plate.numbers("size", 3, 0.0, 10.0); }).find("must hold 3 numbers, not 2"),
	          std::string::npos);
	EXPECT_NE(errorOf([&] { plate.integer("size", 1, 0, 10); }).find("must be a number, not an array"),
	          std::string::npos);
}

TEST(ConfigFile, ASyntaxErrorGivesTheFileLineAndColumn)
{
	const std::string message = errorOf([] { parseConfigText("a = 1\nb = \n", "bad.toml"); });
	EXPECT_EQ(message.rfind("bad.toml:2:", 0), 0u) << message;
}

TEST(ConfigFile, AMissingFileIsAnInputError)
{
	EXPECT_NE(errorOf([] { wb::config::readConfigFile("/nonexistent/x.toml"); }).find("cannot be read"),
	          std::string::npos);
}
