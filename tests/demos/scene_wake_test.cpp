// The wind solver's mean flow around a scene's building as the scene's wind
// (SceneWind::building_wake, demos/common/scene.cpp): slower than the profile in the wake, and a
// plate released from the roof lands elsewhere than in the bare profile; the [wind] keys. Coarse: 4 cells across
// the 6 m building, 10 + 20 H/U(H).
#include <gtest/gtest.h>

#include <string>

#include "config_file.h"
#include "scene.h"
#include "scene_config.h"
#include "windborne/errors.h"

namespace {

using namespace wb;

SceneDef roofScene(bool wake)
{
	SceneDef def;
	BuildingDef b;
	b.center_W = btVector3(0, 3, 0);
	b.size = btVector3(6, 6, 6);
	def.buildings.push_back(b);
	def.wind.kind = SceneWind::Kind::PowerLaw;
	def.wind.power_law.u_ref = 15.0;
	def.wind.building_wake = wake;
	def.wind.wake_cells_per_height = 4;
	def.wind.wake_spin_up = 10;
	def.wind.wake_average = 20;
	def.model = "qs2";
	// the reference plate at rest, flat, 0.5 m above the middle of the roof
	PlateDef p = defaultPlateDef();
	p.x_WP = btVector3(0, 6.5, 0);
	p.planar = true;
	def.plates.push_back(p);
	return def;
}

// the wake's solver runs once for both tests
Scene& wakeScene()
{
	static Scene s(roofScene(true));
	return s;
}

TEST(SceneWake, WindInTheWakeIsSlowerThanTheProfileAndOutsideTheBoxItIsTheProfile)
{
	const Scene& s = wakeScene();
	const Scene bare(roofScene(false));
	// one height behind the lee wall at half the height, on the centre plane: below half the profile
	const btVector3 wake(3 + 6, 3, 0);
	EXPECT_LT(s.wind().velocityAt(0, wake).x(), 0.5 * bare.wind().velocityAt(0, wake).x());
	// beside the box (z = 40 m, beyond 3 H from the side walls): the profile exactly
	const btVector3 beside(9, 3, 40);
	EXPECT_EQ(s.wind().velocityAt(0, beside), bare.wind().velocityAt(0, beside));
}

TEST(SceneWake, PlateReleasedFromTheRoofLandsElsewhereThanInTheBareProfile)
{
	Scene& s = wakeScene();
	Scene bare(roofScene(false));
	s.runUntil(6.0);
	bare.runUntil(6.0);
	ASSERT_TRUE(s.impact(0).happened);
	ASSERT_TRUE(bare.impact(0).happened);
	const btVector3 a = s.impact(0).x_WP, b = bare.impact(0).x_WP;
	EXPECT_GT((a - b).length(), 1.0) << "wake (" << a.x() << ", " << a.y() << ") bare (" << b.x() << ", " << b.y() << ")";
}

TEST(SceneWake, BadWakeSettingsNameTheKey)
{
	SceneDef def = roofScene(true);
	def.wind.kind = SceneWind::Kind::Uniform;
	EXPECT_THROW(validate(def), InputError);
	def = roofScene(true);
	def.buildings[0].center_W = btVector3(0, 4, 0);  // floating 1 m above the ground
	try {
		validate(def);
		ADD_FAILURE() << "accepted a floating building";
	} catch (const InputError& e) {
		EXPECT_NE(std::string(e.what()).find("buildings[0].center"), std::string::npos) << e.what();
	}
	def = roofScene(true);
	def.buildings[0].size = btVector3(6, 6, 2);  // 2 m wide: fewer than 4 cells of 1.5 m
	try {
		validate(def);
		ADD_FAILURE() << "accepted a 2 m wide building at 1.5 m cells";
	} catch (const InputError& e) {
		EXPECT_NE(std::string(e.what()).find("wake_cells_per_height"), std::string::npos) << e.what();
	}
}

TEST(SceneWake, ConfigKeysReachTheSceneAndWakeKeysWithoutTheWakeAreRefused)
{
	const SceneConfig c = sceneConfigFrom(config::parseConfigText(
		"[wind]\nprofile = 'log'\nbuilding_wake = true\nwake_cells_per_height = 6\nwake_spin_up = 12\nwake_average = 30\n"
		"[[building]]\nsize = [6, 6, 6]\n",
		"scene.toml"));
	EXPECT_TRUE(c.def.wind.building_wake);
	EXPECT_EQ(c.def.wind.wake_cells_per_height, 6);
	EXPECT_EQ(c.def.wind.wake_spin_up, 12);
	EXPECT_EQ(c.def.wind.wake_average, 30);
	const cfd::BuildingWakeDef d = buildingWakeDef(c.def);
	EXPECT_EQ(d.dim, 3);
	EXPECT_EQ(d.cell, 1.0);
	EXPECT_EQ(d.building_x, -3.0);
	EXPECT_EQ(d.inflow.law, ProfileLaw::Log);
	EXPECT_EQ(d.inflow.z0, c.def.wind.log_law.z0);
	try {
		sceneConfigFrom(config::parseConfigText("[wind]\nwake_average = 30\n", "scene.toml"));
		ADD_FAILURE() << "accepted wake_average without building_wake";
	} catch (const InputError& e) {
		EXPECT_NE(std::string(e.what()).find("wake_average"), std::string::npos) << e.what();
	}
	EXPECT_THROW(sceneConfigFrom(config::parseConfigText("[wind]\nprofile = 'uniform'\nbuilding_wake = true\n[[building]]\n", "scene.toml")),
	             InputError);
}

}  // namespace
