// wb_scene --config: the scene files of examples/ load and run, the built-in town's file gives the
// built-in town's results bit for bit, a roof sheet in a ramped wind fails at the closed-form time
// in the summary, and bad files exit 2 with one line naming FILE:LINE, the key and the range,
// nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "config_file.h"
#include "scene_config.h"
#include "tool_runner.h"
#include "windborne/errors.h"

namespace {

using namespace wb;
using namespace wb::testing_tools;

const std::string kExamples = std::string(WB_SOURCE_DIR) + "/examples/";

std::string writeConfig(const TempDir& dir, const std::string& text)
{
	const std::string path = dir.file("scene.toml");
	std::ofstream(path) << text;
	return path;
}

std::string errorOf(const std::string& text)
{
	try
	{
		sceneConfigFrom(config::parseConfigText(text, "scene.toml"));
	}
	catch (const InputError& e)
	{
		return e.what();
	}
	return "";
}

// one 10 x 4 x 10 m house with a 15 deg roof and one sheet mid-face (zone H) in U = 5 t
const std::string kRampHouse = R"(duration = 14.5
[wind]
profile = "uniform"
speed = 100.0
ramp = 5.0
[output]
trajectories = false
picture = false
[[building]]
center = [0, 2, 0]
size = [10, 4, 10]
[[roof]]
pitch = 15
[[roof.sheet]]
face = "windward"
s = 2.6
length = 1.8
width = 0.8
mass = 6.0
fasteners = [2, 2]
capacity = 500
)";

TEST(SceneConfig, ExampleOfTheBuiltInTownGivesTheBuiltInTownsFilesBitForBit)
{
	TempDir a("wb_scene_town"), b("wb_scene_town_file");
	const ToolRun ra = runTool("wb_scene", {"--duration", "1.5", "--out", a.path()}, a);
	const ToolRun rb = runTool("wb_scene", {"--config", kExamples + "scene.toml", "--duration", "1.5", "--out", b.path()}, b);
	ASSERT_EQ(ra.exitCode, 0) << ra.err;
	ASSERT_EQ(rb.exitCode, 0) << rb.err;
	EXPECT_EQ(readText(a.file("scene_impacts.csv")), readText(b.file("scene_impacts.csv")));
	for (int i = 0; i < 12; ++i)
	{
		char name[32];
		std::snprintf(name, sizeof name, "scene_plate_%02d.csv", i);
		EXPECT_EQ(readText(a.file(name)), readText(b.file(name))) << name;
	}
}

TEST(SceneConfig, RoofFailureExampleLoadsAndRunsWithItsSheetsAttachedInTheFirstSecond)
{
	TempDir dir("wb_scene_roof");
	const ToolRun r = runTool("wb_scene", {"--config", kExamples + "roof_failure.toml", "--duration", "0.5", "--out", dir.path()}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const Json s = readJson(dir.file("scene_summary.json"));
	// 2 rows x 8 columns on both faces; U(10 m) = 2 t is at most 1 m/s: nothing fails
	EXPECT_EQ(s["roof_sheets"]["count"].asNumber(), 32);
	EXPECT_EQ(s["roof_sheets"]["failed"].asNumber(), 0);
	EXPECT_EQ(s["duration"].asNumber(), 0.5);
	const std::string table = readText(dir.file("scene_sheets.csv"));
	EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 33);
	EXPECT_EQ(readText(dir.file("scene_sheet_31.csv")).substr(0, 8), "t,x,y,z,");
	EXPECT_EQ(readText(dir.file("scene.png")).substr(1, 3), "PNG");
}

TEST(SceneConfig, SheetInARampedWindFailsAtTheClosedFormTimeInTheSummary)
{
	TempDir cfg("wb_scene_ramp_cfg"), dir("wb_scene_ramp");
	const ToolRun r = runTool("wb_scene", {"--config", writeConfig(cfg, kRampHouse), "--out", dir.path()}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const Json s = readJson(dir.file("scene_summary.json"));
	const Json& sheet = s["roof_sheets"]["sheets"][0];
	ASSERT_TRUE(sheet["failed"].asBool());
	EXPECT_EQ(sheet["zone"].asString(), "H");
	// EN 1991-1-4 Table 7.4a zone H at 15 deg: cpe,10 = -0.3, cpi = +0.2
	EXPECT_NEAR(sheet["cp_net"].asNumber(), -0.5, 1e-12);
	const double R = 4 * 500 + 6.0 * 9.81 * std::cos(15 * SIMD_PI / 180);
	const double tStar = std::sqrt(2 * R / (1.225 * 0.5 * 1.8 * 0.8)) / 5.0;
	EXPECT_GE(sheet["t_fail"].asNumber(), tStar - 1e-9);
	EXPECT_LT(sheet["t_fail"].asNumber(), tStar + 2e-3);
	// only the files asked for
	std::vector<std::string> names = dir.entries();
	std::sort(names.begin(), names.end());
	EXPECT_EQ(names, (std::vector<std::string>{"scene_impacts.csv", "scene_sheets.csv", "scene_summary.json"}));
}

TEST(SceneConfig, MisspeltKeyExitsTwoWithFileLineAndKnownKeysAndWritesNothing)
{
	TempDir cfg("wb_scene_bad_cfg"), dir("wb_scene_bad");
	std::string text = kRampHouse;
	text.replace(text.find("capacity = 500"), 14, "capcity = 500");
	const ToolRun r = runTool("wb_scene", {"--config", writeConfig(cfg, text), "--out", dir.path()}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("scene.toml:21:"), std::string::npos) << r.err;
	EXPECT_NE(r.err.find("unknown key 'capcity' in [[roof]] 1 [[sheet]] 1: known keys are"), std::string::npos) << r.err;
	EXPECT_NE(r.err.find("capacity"), std::string::npos) << r.err;
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	EXPECT_TRUE(dir.entries().empty());
}

TEST(SceneConfig, BadValuesNameTheKeyThePlaceAndTheRange)
{
	std::string zero = kRampHouse;
	zero.replace(zero.find("capacity = 500"), 14, "capacity = 0");
	EXPECT_NE(errorOf(zero).find("scene.toml:21:"), std::string::npos) << errorOf(zero);
	EXPECT_NE(errorOf(zero).find("capacity = 0 N in [[roof]] 1 [[sheet]] 1 is out of range: must be in (0, 10000000] N"), std::string::npos) << errorOf(zero);
	// a second sheet 0.5 m beside the first: they overlap; the message points at the second
	const std::string overlap = kRampHouse + "[[roof.sheet]]\ns = 2.6\nz = 0.5\n";
	EXPECT_NE(errorOf(overlap).find("scene.toml:22: roofs[0].sheets[1].(s, z) = (2.6, 0.5) m is out of range: the sheet overlaps sheets[0]"),
	          std::string::npos)
		<< errorOf(overlap);
	std::string pitch = kRampHouse;
	pitch.replace(pitch.find("pitch = 15"), 10, "pitch = 50");
	EXPECT_NE(errorOf(pitch).find("pitch = 50 deg in [[roof]] 1 is out of range: must be in [5, 45] deg"), std::string::npos)
		<< errorOf(pitch);
	std::string foreign = kRampHouse;
	foreign.replace(foreign.find("ramp = 5.0"), 10, "exponent = 0.2");
	EXPECT_NE(errorOf(foreign).find("scene.toml:5: exponent in [wind] does not apply: a uniform wind has no profile"), std::string::npos) << errorOf(foreign);
	EXPECT_EQ(errorOf("[[roof]]\nbuilding = 0\n"),
	          "scene.toml:2: building = 0 in [[roof]] 1 is out of range: the scene has no [[building]]");
	EXPECT_EQ(errorOf("[[building]]\n[[roof]]\nbuilding = 3\n"),
	          "scene.toml:3: building = 3 in [[roof]] 1 is out of range: must be in [0, 0] (a [[building]] of the scene)");
	EXPECT_NE(errorOf("duration = 2\ndurration = 3\n").find("scene.toml:2: unknown key 'durration' in top level: known keys are"),
	          std::string::npos)
		<< errorOf("durration = 3\n");
	EXPECT_NE(errorOf("[wind]\nprofile = \"gusty\"\n").find("profile = 'gusty' in [wind] is not one of: uniform, power, log"),
	          std::string::npos);
}

TEST(SceneConfig, WindProfilesAndRampGiveTheStatedSpeedAtTheReferenceHeight)
{
	const btVector3 ref(0, 10, 0), low(0, 2, 0);
	SceneConfig log = sceneConfigFrom(config::parseConfigText("[wind]\nprofile = \"log\"\nspeed = 30\nroughness = 0.3\n", "s.toml"));
	Scene logScene(log.def);
	EXPECT_NEAR(logScene.wind().velocityAt(0, ref).x(), 30, 1e-12);
	EXPECT_NEAR(logScene.wind().velocityAt(0, low).x(), 30 * std::log(2 / 0.3) / std::log(10 / 0.3), 1e-12);
	SceneConfig power = sceneConfigFrom(config::parseConfigText("[wind]\nspeed = 30\nexponent = 0.25\nramp = 2\n", "s.toml"));
	Scene powerScene(power.def);
	// ramped: 2 m/s^2 x 3 s = 6 m/s at 10 m, the profile's shape kept; held at 30 m/s from t = 15 s
	EXPECT_NEAR(powerScene.wind().velocityAt(3, ref).x(), 6, 1e-12);
	EXPECT_NEAR(powerScene.wind().velocityAt(3, low).x(), 6 * std::pow(0.2, 0.25), 1e-12);
	EXPECT_NEAR(powerScene.wind().velocityAt(20, ref).x(), 30, 1e-12);
}

TEST(SceneConfig, PlateWithModelNoneFallsFreelyBesideAQs3dPlateBlownDownwind)
{
	const std::string text = "duration = 0.5\n[wind]\nprofile = \"uniform\"\nspeed = 20\n"
	                         "[[plate]]\nposition = [0, 50, 0]\nmodel = \"none\"\n"
	                         "[[plate]]\nposition = [0, 50, 5]\npitch = 30\n";
	SceneConfig c = sceneConfigFrom(config::parseConfigText(text, "s.toml"));
	ASSERT_EQ(c.def.plate_models, (std::vector<std::string>{"none", ""}));
	Scene scene(c.def);
	scene.runUntil(c.duration);
	const btVector3 x0 = scene.plate(0).body()->getCenterOfMassPosition();
	// no aerodynamic load: only gravity, which Bullet integrates as v += g dt, x += v dt
	const long n = scene.steps();
	const double dt = c.def.dt;
	EXPECT_NEAR(x0.y(), 50 - 9.81 * dt * dt * double(n) * double(n + 1) / 2, 1e-9);
	EXPECT_NEAR(x0.x(), 0, 1e-12);
	EXPECT_GT(scene.plate(1).body()->getCenterOfMassPosition().x(), 0.5);
}

TEST(SceneConfig, HelpNamesTheConfigOptionExitsZeroAndWritesNothing)
{
	TempDir dir("wb_scene_help");
	const ToolRun r = runTool("wb_scene", {"--out", dir.path(), "--help"}, dir);
	EXPECT_EQ(r.exitCode, 0) << r.err;
	EXPECT_NE(r.out.find("--config FILE"), std::string::npos) << r.out;
	EXPECT_TRUE(dir.entries().empty());
}

TEST(SceneConfig, BuiltInTownOptionsAreRefusedWithConfig)
{
	TempDir dir("wb_scene_mix");
	const ToolRun r = runTool("wb_scene", {"--config", kExamples + "scene.toml", "--plates", "3", "--out", dir.path()}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--plates cannot be combined with --config"), std::string::npos) << r.err;
	EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
