// wb_view's replay: poses between recorded rows, and reading a trajectory CSV and a scene folder.
#include <gtest/gtest.h>

#include <cmath>

#include "atomic_file.h"
#include "tool_runner.h"
#include "trajectory_csv.h"
#include "view_replay.h"
#include "windborne/errors.h"

namespace wb {
namespace {

using testing_tools::TempDir;

ReplayBody twoRows()
{
	ReplayBody b;
	FlightRow a, c;
	a.t = 1.0;
	a.x_WP = btVector3(0, 10, 0);
	c.t = 2.0;
	c.x_WP = btVector3(4, 6, -2);
	c.q_WP = btQuaternion(btVector3(0, 0, 1), SIMD_HALF_PI);
	b.rows = {a, c};
	return b;
}

TEST(ViewReplay, PoseBetweenRowsIsLinearInPositionAndSlerpInOrientation)
{
	const ReplayBody b = twoRows();
	const BodyPose p = poseAt(b, 1.25);
	EXPECT_NEAR(p.x_WP.x(), 1.0, 1e-12);
	EXPECT_NEAR(p.x_WP.y(), 9.0, 1e-12);
	EXPECT_NEAR(p.x_WP.z(), -0.5, 1e-12);
	// a quarter of the way from 0 to 90 deg about +Z is 22.5 deg
	EXPECT_NEAR(p.q_WP.getAngle(), 0.25 * SIMD_HALF_PI, 1e-12);
	EXPECT_NEAR(std::fabs(p.q_WP.getAxis().z()), 1.0, 1e-12);
}

TEST(ViewReplay, PoseOutsideRecordedTimesIsFirstOrLastRow)
{
	const ReplayBody b = twoRows();
	EXPECT_EQ(poseAt(b, 0.0).x_WP, b.rows[0].x_WP);
	EXPECT_EQ(poseAt(b, 9.0).x_WP, b.rows[1].x_WP);
	EXPECT_EQ(rowAt(b, 0.5), 0u);
	EXPECT_EQ(rowAt(b, 1.5), 0u);
	EXPECT_EQ(rowAt(b, 2.0), 1u);
}

TEST(ViewReplay, TrajectoryCsvGivesOneBodyWithTheGivenPlateAndTimeSpan)
{
	TempDir dir("view_replay");
	const ReplayBody b = twoRows();
	writeFileAtomically(dir.file("traj.csv"), trajectoryCsv(b.rows));
	PlateGeometry g;
	g.length = 2;
	const Replay r = loadReplay(dir.file("traj.csv"), g);
	ASSERT_EQ(r.bodies.size(), 1u);
	EXPECT_EQ(r.bodies[0].geometry.length, 2);
	EXPECT_EQ(r.bodies[0].rows.size(), 2u);
	EXPECT_EQ(r.t_begin, 1.0);
	EXPECT_EQ(r.t_end, 2.0);
	EXPECT_TRUE(r.buildings.empty());
	g.thickness = 0;
	EXPECT_THROW(loadReplay(dir.file("traj.csv"), g), InputError);
}

TEST(ViewReplay, FolderWithoutSceneJsonIsRefusedNamingIt)
{
	TempDir dir("view_replay");
	try
	{
		loadReplay(dir.path(), PlateGeometry());
		FAIL() << "no error";
	}
	catch (const InputError& e)
	{
		EXPECT_NE(std::string(e.what()).find("scene.json"), std::string::npos) << e.what();
	}
}

TEST(ViewReplay, SceneFolderGivesBuildingsPlatesSheetsAndImpactsOfSceneJson)
{
	TempDir dir("view_replay");
	const ReplayBody b = twoRows();
	writeFileAtomically(dir.file("p0.csv"), trajectoryCsv(b.rows));
	writeFileAtomically(dir.file("p1.csv"), trajectoryCsv({b.rows[0]}));
	writeFileAtomically(dir.file("scene.json"),
	                    R"({"buildings": [{"center": [1, 2, 3], "size": [4, 4, 6]}],
	                        "plates": [{"trajectory": "p0.csv", "length": 1.5, "width": 0.5, "thickness": 0.01},
	                                   {"trajectory": "p1.csv", "length": 1, "width": 1, "thickness": 0.02}],
	                        "sheets": [{"trajectory": "p1.csv", "length": 3, "width": 2, "thickness": 0.01}]})");
	writeFileAtomically(dir.file("scene_impacts.csv"), "plate,t,x,y,z,speed,kinetic_energy,momentum,hit\n1,1.5,7,0,8,3,4,5,ground\n");
	const Replay r = loadReplay(dir.path(), PlateGeometry());
	ASSERT_EQ(r.buildings.size(), 1u);
	EXPECT_EQ(r.buildings[0].center_W, btVector3(1, 2, 3));
	EXPECT_EQ(r.buildings[0].size, btVector3(4, 4, 6));
	ASSERT_EQ(r.bodies.size(), 3u);  // two plates, then the roof sheet
	EXPECT_EQ(r.bodies[0].geometry.length, 1.5);
	EXPECT_EQ(r.bodies[1].geometry.thickness, 0.02);
	EXPECT_EQ(r.bodies[2].name, "sheet 0");
	EXPECT_EQ(r.bodies[2].geometry.length, 3);
	EXPECT_FALSE(r.bodies[2].impact);
	EXPECT_FALSE(r.bodies[0].impact);
	EXPECT_TRUE(r.bodies[1].impact);
	EXPECT_EQ(r.bodies[1].x_impact, btVector3(7, 0, 8));
	EXPECT_EQ(r.t_begin, 1.0);
	EXPECT_EQ(r.t_end, 2.0);
}

TEST(ViewReplay, MalformedImpactRowIsRefusedNamingFileAndLine)
{
	TempDir dir("view_replay");
	const ReplayBody b = twoRows();
	writeFileAtomically(dir.file("p0.csv"), trajectoryCsv(b.rows));
	writeFileAtomically(dir.file("scene.json"),
	                    R"({"buildings": [], "plates": [{"trajectory": "p0.csv", "length": 1, "width": 1, "thickness": 0.02}]})");
	for (const char* row : {"0,1.5,7kg,0,8,3,4,5,ground", "1,1.5,7,0,8,3,4,5,ground", "0.5,1,1,1,1,1,1,1,ground"})
	{
		writeFileAtomically(dir.file("scene_impacts.csv"), std::string("plate,t,x,y,z,speed,kinetic_energy,momentum,hit\n") + row + "\n");
		try
		{
			loadReplay(dir.path(), PlateGeometry());
			ADD_FAILURE() << "no error for " << row;
		}
		catch (const InputError& e)
		{
			EXPECT_NE(std::string(e.what()).find("scene_impacts.csv, line 2"), std::string::npos) << e.what();
		}
	}
}

}  // namespace
}  // namespace wb
