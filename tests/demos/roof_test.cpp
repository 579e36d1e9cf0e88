// tests for demos/common/roof.cpp and the roofs of demos/common/scene.cpp: EN 1991-1-4 Table 7.4a
// values and zones, the fastener bundle strength, and sheets failing in a wind ramped as U = a t
// at the closed-form time t = sqrt(2 (R + m g cos(pitch)) / (rho |Cp_net| A)) / a.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "roof.h"
#include "scene.h"
#include "windborne/errors.h"

namespace {

using namespace wb;

constexpr double kDeg = SIMD_PI / 180.0;

std::string errorOf(const SceneDef& def)
{
	try
	{
		validate(def);
	}
	catch (const InputError& e)
	{
		return e.what();
	}
	return "";
}

// one 10 x 4 x 10 m building with a 15 deg gable roof, uniform wind along +X ramped at `a` up
// to `uMax`; sheets added by the caller
SceneDef rampScene(double a, double uMax)
{
	SceneDef def;
	BuildingDef b;
	b.center_W = btVector3(0, 2, 0);
	b.size = btVector3(10, 4, 10);
	def.buildings = {b};
	def.wind.kind = SceneWind::Kind::Uniform;
	def.wind.uniform_W = btVector3(uMax, 0, 0);
	def.wind.ramp = a;
	def.record_every = 0;
	RoofDef roof;
	roof.pitch_deg = 15;
	def.roofs = {roof};
	return def;
}

// a 1.8 x 0.8 m, 6 kg sheet in the middle of the windward face (zone H), 2 x 2 fasteners
SheetDef middleSheet(double z, double capacity)
{
	SheetDef s;
	s.face = 0;
	s.s = 2.6;
	s.z = z;
	s.capacity = capacity;
	return s;
}

// the closed-form release time in U = a t: the uplift -Cp q A first equals R + m g cos(pitch)
double closedFormTime(double R, double cpNet, const SheetDef& s, double pitchDeg, double a, double rho = 1.225)
{
	const double W = s.mass * 9.81 * std::cos(pitchDeg * kDeg);
	return std::sqrt(2.0 * (R + W) / (rho * std::fabs(cpNet) * s.length * s.width)) / a;
}

TEST(RoofCp, DuopitchCpeMatchesEn1991Table74aAtTabulatedPitchesAndInterpolatesLinearly)
{
	// EN 1991-1-4:2005 Table 7.4a, theta = 0, cpe,10 uplift values
	EXPECT_DOUBLE_EQ(duopitchCpe(RoofZone::F, 5), -1.7);
	EXPECT_DOUBLE_EQ(duopitchCpe(RoofZone::G, 15), -0.8);
	EXPECT_DOUBLE_EQ(duopitchCpe(RoofZone::H, 30), -0.2);
	EXPECT_DOUBLE_EQ(duopitchCpe(RoofZone::I, 45), -0.2);
	EXPECT_DOUBLE_EQ(duopitchCpe(RoofZone::J, 15), -1.0);
	// halfway between 15 (-0.9) and 30 (-0.5) deg for F
	EXPECT_NEAR(duopitchCpe(RoofZone::F, 22.5), -0.7, 1e-12);
	EXPECT_THROW(duopitchCpe(RoofZone::H, 4.9), InputError);
	EXPECT_THROW(duopitchCpe(RoofZone::H, 46), InputError);
}

TEST(RoofCp, SheetsTakeTheZoneOfFigure78WhereTheyLie)
{
	SceneDef def = rampScene(1, 10);
	RoofDef& roof = def.roofs[0];
	const RoofGeometry g = roofGeometry(roof, def.buildings[0]);
	// e = min(b, 2h) = min(10, 2 (4 + 5 tan 15)) = 10 m: strips e/10 = 1 m deep, ends e/4 = 2.5 m wide
	EXPECT_NEAR(g.e, 10.0, 1e-12);
	EXPECT_NEAR(g.y_ridge, 4 + 5 * std::tan(15 * kDeg), 1e-12);
	SheetDef h = middleSheet(0, 500);
	EXPECT_EQ(sheetCp(g, roof, h).main_zone, RoofZone::H);
	EXPECT_NEAR(sheetCp(g, roof, h).cp_net, -0.3 - 0.2, 1e-12);
	// a 0.9 m sheet at the windward eave (horizontal extent 0.87 m < 1 m) at a gable end: zone F
	SheetDef f = h;
	f.length = 0.9;
	f.s = 0.45;
	f.z = -4.5;
	EXPECT_EQ(sheetCp(g, roof, f).main_zone, RoofZone::F);
	EXPECT_NEAR(sheetCp(g, roof, f).cp_net, -0.9 - 0.2, 1e-12);
	f.z = 0;
	EXPECT_NEAR(sheetCp(g, roof, f).cp_net, -0.8 - 0.2, 1e-12);  // G
	SheetDef j = f;
	j.face = 1;
	j.s = g.slope_length - 0.45;  // at the ridge, leeward: zone J
	EXPECT_EQ(sheetCp(g, roof, j).main_zone, RoofZone::J);
	EXPECT_NEAR(sheetCp(g, roof, j).cp_net, -1.0 - 0.2, 1e-12);
	// straddling H (windward) is impossible; straddling F and G across z = -2.5 m: the area-weighted mean
	f.z = -2.5;
	EXPECT_NEAR(sheetCp(g, roof, f).cp_net, 0.5 * (-0.9 - 0.8) - 0.2, 1e-12);
}

TEST(RoofFasteners, BundleStrengthIsTheSumForEqualCapacitiesAndDanielsMaximumOtherwise)
{
	EXPECT_DOUBLE_EQ(sheetStrength({500, 500, 500, 500}), 2000);
	// sorted 100, 500, 600, 700: max(4*100, 3*500, 2*600, 1*700) = 1500
	EXPECT_DOUBLE_EQ(sheetStrength({700, 100, 600, 500}), 1500);
}

TEST(RoofFasteners, ScatteredCapacitiesAreSeededAndHaveTheRequestedMeanAndCov)
{
	RoofDef roof;
	SheetDef s;
	s.fasteners_along = 20;
	s.fasteners_across = 20;
	s.capacity = 1000;
	s.capacity_cov = 0.2;
	roof.sheets.assign(10, s);
	const auto a = fastenerCapacities(roof), b = fastenerCapacities(roof);
	EXPECT_EQ(a, b);
	roof.seed = 2;
	EXPECT_NE(a, fastenerCapacities(roof));
	double sum = 0, sum2 = 0, n = 0;
	for (const auto& sheet : a)
		for (double c : sheet)
		{
			EXPECT_GT(c, 0);
			sum += c;
			sum2 += c * c;
			++n;
		}
	const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
	// 4000 draws: standard error of the mean 0.3 %, of the CoV about 2.5 % of 0.2
	EXPECT_NEAR(mean, 1000, 15);
	EXPECT_NEAR(sd / mean, 0.2, 0.02);
}

TEST(RoofValidation, BadCapacityOverlapAndPlacementNameTheFieldAndRange)
{
	SceneDef def = rampScene(1, 10);
	def.roofs[0].sheets = {middleSheet(0, 0)};
	EXPECT_NE(errorOf(def).find("roofs[0].sheets[0].capacity = 0 N is out of range"), std::string::npos) << errorOf(def);
	def.roofs[0].sheets = {middleSheet(0, 500), middleSheet(0.5, 500)};
	EXPECT_NE(errorOf(def).find("roofs[0].sheets[1].(s, z) = (2.6, 0.5) m is out of range: the sheet overlaps sheets[0]"),
	          std::string::npos)
		<< errorOf(def);
	def.roofs[0].sheets = {middleSheet(0, 500), middleSheet(0.802, 500)};
	EXPECT_NE(errorOf(def).find("touches sheets[0]"), std::string::npos) << errorOf(def);
	def.roofs[0].sheets = {middleSheet(0, 500), middleSheet(0.81, 500)};
	EXPECT_EQ(errorOf(def), "");
	def.roofs[0].sheets = {middleSheet(4.8, 500)};
	EXPECT_NE(errorOf(def).find("roofs[0].sheets[0].z = 4.8 m is out of range"), std::string::npos) << errorOf(def);
	def.roofs[0].sheets = {middleSheet(0, 500)};
	def.roofs[0].pitch_deg = 60;
	EXPECT_NE(errorOf(def).find("roofs[0].pitch = 60 deg is out of range"), std::string::npos) << errorOf(def);
	def.roofs[0].pitch_deg = 15;
	def.roofs[0].building = 1;
	EXPECT_NE(errorOf(def).find("roofs[0].building = 1 is out of range"), std::string::npos) << errorOf(def);
}

TEST(RoofFailure, SheetFailsAtTheClosedFormTimeOfTheRampedWind)
{
	const double a = 5.0, dt = 1e-3;
	SceneDef def = rampScene(a, 100);
	def.dt = dt;
	const SheetDef s = middleSheet(0, 500);
	def.roofs[0].sheets = {s};
	Scene scene(def);
	const btVector3 x0 = scene.sheet(0).body()->getCenterOfMassPosition();
	const double tStar = closedFormTime(4 * 500, -0.5, s, 15, a);
	scene.runUntil(tStar - 0.05);
	EXPECT_FALSE(scene.sheetRecord(0).failed);
	// held in place until then: the fasteners carry the uplift
	EXPECT_LT((scene.sheet(0).body()->getCenterOfMassPosition() - x0).length(), 1e-3);
	scene.runUntil(tStar + 0.5);
	const SheetRecord& r = scene.sheetRecord(0);
	ASSERT_TRUE(r.failed);
	EXPECT_EQ(r.fasteners_broken, 4);
	// the first step whose start time reaches t*: t* <= t_fail < t* + dt
	EXPECT_GE(r.t_fail, tStar - 1e-9);
	EXPECT_LT(r.t_fail, tStar + 2 * dt);
	EXPECT_NEAR(r.u_fail, a * r.t_fail, 1e-9);
	// released: it has left the roof, up and downwind
	const btVector3 x = scene.sheet(0).body()->getCenterOfMassPosition();
	EXPECT_GT(x.y(), r.x_fail.y() + 0.1);
	EXPECT_GT(x.x(), r.x_fail.x() + 0.1);
}

TEST(RoofFailure, SheetWhoseStrengthExceedsTheUpliftAtTheRampsEndNeverLeaves)
{
	// U rises to 40 m/s at t = 8 s: uplift 0.5 rho 40^2 0.5 A = 706 N < 4 x 500 N
	SceneDef def = rampScene(5.0, 40);
	def.roofs[0].sheets = {middleSheet(0, 500)};
	Scene scene(def);
	const btVector3 x0 = scene.sheet(0).body()->getCenterOfMassPosition();
	scene.runUntil(12.0);
	EXPECT_FALSE(scene.sheetRecord(0).failed);
	EXPECT_EQ(scene.sheetRecord(0).fasteners_broken, 0);
	EXPECT_LT((scene.sheet(0).body()->getCenterOfMassPosition() - x0).length(), 1e-3);
	EXPECT_FALSE(scene.sheetImpact(0).happened);
}

TEST(RoofFailure, SheetThatLosesSomeFastenersStillHolds)
{
	// at 40 m/s the withdrawal load is 706 - 57 = 649 N: 162 N per fastener breaks the 100 N one,
	// the other three then carry 216 N each, below their 500 N
	SceneDef def = rampScene(5.0, 40);
	SheetDef s = middleSheet(0, 500);
	s.capacities = {500, 100, 500, 500};
	def.roofs[0].sheets = {s};
	Scene scene(def);
	const btVector3 x0 = scene.sheet(0).body()->getCenterOfMassPosition();
	scene.runUntil(12.0);
	EXPECT_FALSE(scene.sheetRecord(0).failed);
	EXPECT_EQ(scene.sheetRecord(0).fasteners_broken, 1);
	EXPECT_LT((scene.sheet(0).body()->getCenterOfMassPosition() - x0).length(), 1e-3);
}

TEST(RoofFailure, FastenersWeakerThanTheSheetsWeightBreakInBulletsSolverWithoutWind)
{
	// no wind: the withdrawal load is negative (the sheet bears on its fasteners) and the roof model
	// breaks nothing; Bullet's constraints carry the 57 N weight and each one's threshold
	// (capacity dt) of 1 N lets the solver break them within a few steps
	SceneDef def = rampScene(0.0, 0.0);
	SheetDef weak = middleSheet(-1, 1.0), strong = middleSheet(1, 500);
	def.roofs[0].sheets = {weak, strong};
	Scene scene(def);
	scene.runUntil(0.05);
	EXPECT_EQ(scene.sheetRecord(0).fasteners_broken, 4);
	EXPECT_TRUE(scene.sheetRecord(0).failed);
	EXPECT_EQ(scene.sheetRecord(1).fasteners_broken, 0);
	EXPECT_FALSE(scene.sheetRecord(1).failed);
}

TEST(RoofFailure, WithScatterTheFailureOrderFollowsTheSheetStrengths)
{
	const double a = 5.0, dt = 1e-3;
	SceneDef def = rampScene(a, 100);
	def.dt = dt;
	for (int k = 0; k < 5; ++k)
	{
		SheetDef s = middleSheet(-2.0 + k, 500);
		s.capacity_cov = 0.3;
		def.roofs[0].sheets.push_back(s);
	}
	def.roofs[0].seed = 7;
	Scene scene(def);
	scene.runUntil(closedFormTime(4 * 500 * 2.5, -0.5, def.roofs[0].sheets[0], 15, a));
	std::vector<int> byStrength(5), byTime(5);
	std::iota(byStrength.begin(), byStrength.end(), 0);
	std::iota(byTime.begin(), byTime.end(), 0);
	for (int i = 0; i < 5; ++i)
	{
		const SheetRecord& r = scene.sheetRecord(i);
		ASSERT_TRUE(r.failed) << "sheet " << i << " strength " << r.strength;
		const double tStar = closedFormTime(r.strength, -0.5, def.roofs[0].sheets[std::size_t(i)], 15, a);
		EXPECT_GE(r.t_fail, tStar - 1e-9) << i;
		EXPECT_LT(r.t_fail, tStar + 2 * dt) << i;
	}
	std::sort(byStrength.begin(), byStrength.end(),
	          [&](int i, int j) { return scene.sheetRecord(i).strength < scene.sheetRecord(j).strength; });
	std::sort(byTime.begin(), byTime.end(), [&](int i, int j) { return scene.sheetRecord(i).t_fail < scene.sheetRecord(j).t_fail; });
	EXPECT_EQ(byStrength, byTime);
	// the scatter is real: the strengths differ by more than the time resolution
	EXPECT_GT(scene.sheetRecord(byStrength[4]).strength, 1.1 * scene.sheetRecord(byStrength[0]).strength);
}

TEST(RoofFailure, SameSeedGivesTheSameFailuresBitForBitAndAnotherSeedOthers)
{
	auto failures = [](std::uint64_t seed) {
		SceneDef def = rampScene(10.0, 100);
		for (int k = 0; k < 3; ++k)
		{
			SheetDef s = middleSheet(-1.0 + k, 250);
			s.capacity_cov = 0.3;
			def.roofs[0].sheets.push_back(s);
		}
		def.roofs[0].seed = seed;
		Scene scene(def);
		scene.runUntil(6.0);
		std::vector<double> out;
		for (int i = 0; i < scene.sheetCount(); ++i)
		{
			const btVector3 x = scene.sheet(i).body()->getCenterOfMassPosition();
			out.insert(out.end(), {scene.sheetRecord(i).t_fail, x.x(), x.y(), x.z()});
		}
		return out;
	};
	const std::vector<double> a = failures(11), b = failures(11), c = failures(12);
	EXPECT_EQ(a, b);
	EXPECT_NE(a, c);
}

}  // namespace
