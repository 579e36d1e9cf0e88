// The mean flow around a building from the wind solver as a wind field
// (cfd/src/building_wake.cpp): a velocity deficit in the wake, a speed-up over the roof, still air
// inside the building, and a plate released above the roof that flies differently than in the
// free profile.
#include "windborne/cfd/building_wake.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "windborne/errors.h"
#include "windborne/qs2_model.h"
#include "world_test_context.h"

namespace wb::cfd {
namespace {

// a coarse run: 6 cells across the 6 m eaves, 94 x 30 cells (fringe included), 40 H/U
BuildingWakeDef coarseDef()
{
	BuildingWakeDef d;
	d.inflow = WindProfileDef::forTerrain(TerrainCategory::CatII, ProfileLaw::Log, 20.0);
	d.building_length = 10.0;
	d.building_height = 6.0;
	d.cell = 1.0;
	d.upstream = 3.0;
	d.downstream = 8.0;
	d.top = 5.0;
	d.spin_up = 20.0;
	d.average = 20.0;
	return d;
}

const BuildingWake& coarseWake()
{
	static const BuildingWake wake(coarseDef());
	return wake;
}

TEST(BuildingWake, DeficitBehindSpeedUpOverRoofStillInside)
{
	const BuildingWake& w = coarseWake();
	const double H = 6.0, Lb = 10.0;
	// one building height behind the lee wall, at half the height: at most half the free wind
	const btVector3 wake(Lb + H, 0.5 * H, 0.0);
	const double free = w.inflow().speed(0.5 * H);
	EXPECT_LT(w.velocityAt(0, wake).x(), 0.5 * free);
	// above the middle of the roof, half H up (above the roof's separation bubble): faster than
	// the free wind at that height
	const btVector3 roof(0.5 * Lb, 1.5 * H, 0.0);
	EXPECT_GT(w.velocityAt(0, roof).x(), 1.1 * w.inflow().speed(1.5 * H));
	// far upstream near the inflow: the free profile within 10 %
	const btVector3 up(-2.5 * H, 2.0 * H, 0.0);
	EXPECT_NEAR(w.velocityAt(0, up).x(), w.inflow().speed(2.0 * H), 0.1 * w.inflow().speed(2.0 * H));
	// inside the building: nearly still air
	EXPECT_LT(w.insideSpeed(), 0.2 * w.inflow().speed(H));
	// steady: the same at any time; outside the box the free profile
	EXPECT_EQ(w.velocityAt(0, roof), w.velocityAt(12.5, roof));
	EXPECT_EQ(w.velocityAt(0, btVector3(500, 7, 0)), w.inflow().velocity(7));
}

// the mean reverse flow behind the building stays below the wind at the eaves (measured 0.76
// U(H) on this grid with a box 5 H high, blockage 1/5; 1.8 U(H) when backflow could enter through
// the outflow face and the ground had no stress); the blockage is H over the box height
TEST(BuildingWake, MeanReverseFlowBehindBuildingStaysBelowEavesWind)
{
	const BuildingWake& w = coarseWake();
	const double U = w.inflow().speed(6.0);
	EXPECT_GT(w.maxReverseSpeed(), 0.1 * U);
	EXPECT_LT(w.maxReverseSpeed(), 0.9 * U);
	EXPECT_NEAR(w.blockage(), 1.0 / 5.0, 1e-12);
	EXPECT_GT(w.reattachmentLength(), 2.0 * 6.0);
}

// the reference plate released at rest 1 m above the middle of the roof, QS2: its position after
// 0.5 s in the wake field differs from the one in the free profile by more than a metre
TEST(BuildingWake, PlateReleasedAboveRoofFliesDifferentlyThanInFreeProfile)
{
	const BuildingWake& w = coarseWake();
	const ProfileWind free(coarseDef().inflow);
	auto fly = [](const WindField& wind) {
		Qs2Model model;
		test::WorldTestContext ctx(&model, &wind);
		PlateDef p = defaultPlateDef();
		p.x_WP = btVector3(5.0, 7.0, 0.0);
		p.planar = true;
		Plate& plate = ctx.addPlate(p);
		ctx.run(1e-3, 500);
		return plate.body()->getCenterOfMassPosition();
	};
	const btVector3 inWake = fly(w), inFree = fly(free);
	EXPECT_GT((inWake - inFree).length(), 1.0) << "wake " << inWake.x() << ", " << inWake.y() << "; free "
	                                              << inFree.x() << ", " << inFree.y();
}

TEST(BuildingWake, BadInputNamesParameter)
{
	BuildingWakeDef d = coarseDef();
	d.cell = 2.0;  // 3 cells across the eaves
	try {
		BuildingWake w(d);
		ADD_FAILURE() << "accepted a 2 m cell";
	} catch (const InputError& e) {
		EXPECT_NE(std::string(e.what()).find("cell = 2"), std::string::npos) << e.what();
	}
	d = coarseDef();
	d.inflow.direction = btVector3(0, 0, 1);
	EXPECT_THROW(BuildingWake{d}, InputError);
}

}  // namespace
}  // namespace wb::cfd
