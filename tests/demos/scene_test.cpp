// tests for demos/common/scene.cpp: the scene shared by wb_scene and bench_aero. Physical facts
// that could fail: free-fall impact speed, plates come to rest on surfaces without tunnelling,
// impact records agree with the trajectory and with an independent kinetic-energy computation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "scene.h"
#include "windborne/errors.h"

namespace {

using namespace wb;

constexpr double kG = 9.81;

BuildingDef building()
{
	BuildingDef b;
	b.center_W = btVector3(0, 4, 0);
	b.size = btVector3(10, 8, 10);  // roof at y = 8 m
	return b;
}

// distance from a point to a box surface: > 0 outside, < 0 inside (depth to the nearest face)
double signedDistanceToBox(const btVector3& p, const BuildingDef& b)
{
	const btVector3 d = (p - b.center_W).absolute() - 0.5 * b.size;
	const btVector3 outside(std::max(d.x(), 0.0), std::max(d.y(), 0.0), std::max(d.z(), 0.0));
	return outside.length() + std::min(std::max(d.x(), std::max(d.y(), d.z())), 0.0);
}

// the eight corners of a plate in world
std::vector<btVector3> corners(const PlateGeometry& g, const btVector3& x_WP, const btQuaternion& q_WP)
{
	std::vector<btVector3> c;
	const btMatrix3x3 R(q_WP);
	for (int i = 0; i < 8; ++i)
	{
		const btVector3 p_P((i & 1 ? 0.5 : -0.5) * g.length, (i & 2 ? 0.5 : -0.5) * g.thickness,
		                    (i & 4 ? 0.5 : -0.5) * g.width);
		c.push_back(x_WP + R * p_P);
	}
	return c;
}

// kinetic energy from a recorded state, computed here from the plate's mass and principal
// inertia: m v^2 / 2 + w . (R I_P R^T) w / 2
double kineticEnergy(const Plate& p, const TrajectoryRow& r)
{
	const btMatrix3x3 R(r.q_WP);
	const btVector3 I = p.inertia_P();
	const btMatrix3x3 I_P(I.x(), 0, 0, 0, I.y(), 0, 0, 0, I.z());
	const btMatrix3x3 I_W = R * I_P * R.transpose();
	return 0.5 * p.mass() * r.v_WP.length2() + 0.5 * r.w_WP.dot(I_W * r.w_WP);
}

const TrajectoryRow* rowAt(const Scene& s, int i, double t)
{
	for (const TrajectoryRow& r : s.trajectory(i))
		if (std::fabs(r.t - t) < 1e-9) return &r;
	return nullptr;
}

TEST(Scene, WorldGravityIsSetExplicitlyAndFreeFallImpactMatchesEnergy)
{
	// model none, no wind: a flat plate released at rest from y0 lands with |v| = sqrt(2 g drop);
	// Bullet's symplectic Euler adds g dt |v| to v^2 (relative error g dt / |v| ~ 1e-3 here)
	SceneDef def;
	def.model = "none";
	def.wind.kind = SceneWind::Kind::Uniform;
	def.wind.uniform_W = btVector3(0, 0, 0);
	PlateDef p = defaultPlateDef();
	p.x_WP = btVector3(0, 5, 0);
	def.plates.push_back(p);
	Scene s(def);
	EXPECT_EQ(s.world()->getGravity(), btVector3(0, -9.81, 0));
	s.runUntil(1.5);
	const ImpactRecord& imp = s.impact(0);
	ASSERT_TRUE(imp.happened);
	EXPECT_EQ(s.hitKind(0), HitKind::Ground);
	const double drop = 5.0 - imp.x_WP.y();
	EXPECT_NEAR(imp.speed, std::sqrt(2 * kG * drop), 2e-3 * imp.speed);
	// the plate's lower face is at most one step's travel above the ground at first contact
	EXPECT_GE(imp.x_WP.y(), 0.5 * p.geometry.thickness - 1e-3);
	EXPECT_LE(imp.x_WP.y(), 0.5 * p.geometry.thickness + imp.speed * def.dt + 1e-3);
	EXPECT_NEAR(imp.t, std::sqrt(2 * drop / kG), 2 * def.dt);
	EXPECT_NEAR(imp.kinetic_energy, 0.5 * 3.0 * imp.speed * imp.speed, 1e-9);
	EXPECT_NEAR(imp.momentum, 3.0 * imp.speed, 1e-9);
}

SceneDef twoPlatesOneBuilding()
{
	// one plate over the roof, one beside the building; a light power-law wind (6 m/s at 10 m,
	// Tachikawa number K = rho U^2 A / (2 m g) = 0.75) that cannot keep a 3 kg plate aloft
	SceneDef def;
	def.buildings.push_back(building());
	def.model = "qs3d";
	def.wind.kind = SceneWind::Kind::PowerLaw;
	def.wind.power_law.u_ref = 6.0;
	def.dt = 1e-3;
	PlateDef roof = defaultPlateDef();
	roof.x_WP = btVector3(-1, 9.5, 0);
	roof.q_WP = btQuaternion(btVector3(0, 0, 1), -0.3);  // pitched 17 deg
	PlateDef side = defaultPlateDef();
	side.x_WP = btVector3(0, 3.0, -9);
	side.q_WP = btQuaternion(btVector3(1, 0, 0), 0.4) * btQuaternion(btVector3(0, 1, 0), 0.7);
	def.plates = {roof, side};
	return def;
}

class SmallScene : public ::testing::Test
{
protected:
	static void SetUpTestSuite()
	{
		s_scene = new Scene(twoPlatesOneBuilding());
		s_scene->runUntil(5.0);
	}
	static void TearDownTestSuite()
	{
		delete s_scene;
		s_scene = nullptr;
	}
	static Scene* s_scene;
};
Scene* SmallScene::s_scene = nullptr;

TEST_F(SmallScene, PlatesEndAtRestOnTheGroundOrTheRoof)
{
	const Scene& s = *s_scene;
	const BuildingDef b = building();
	for (int i = 0; i < s.plateCount(); ++i)
	{
		const btRigidBody* body = s.plate(i).body();
		const btVector3 x = body->getCenterOfMassPosition();
		const double t = s.plate(i).geometry().thickness;
		EXPECT_LT(body->getLinearVelocity().length(), 0.05) << "plate " << i;
		EXPECT_LT(body->getAngularVelocity().length(), 0.1) << "plate " << i;
		// lying flat: the normal (body y) is vertical, the centroid half a thickness above a surface
		const btVector3 n_W = body->getCenterOfMassTransform().getBasis().getColumn(1);
		EXPECT_GT(std::fabs(n_W.y()), 0.999) << "plate " << i;
		const bool onRoof = std::fabs(x.x() - b.center_W.x()) < 0.5 * b.size.x() &&
		                    std::fabs(x.z() - b.center_W.z()) < 0.5 * b.size.z();
		const double surface = onRoof ? b.roofHeight() : 0.0;
		EXPECT_NEAR(x.y(), surface + 0.5 * t, 0.01) << "plate " << i << (onRoof ? " (roof)" : " (ground)");
	}
	// the roof plate stays on the roof, the side plate on the ground
	EXPECT_GT(s.plate(0).body()->getCenterOfMassPosition().y(), 7.9);
	EXPECT_LT(s.plate(1).body()->getCenterOfMassPosition().y(), 0.1);
}

TEST_F(SmallScene, NoCornerEverTunnelsIntoTheGroundOrTheBuilding)
{
	const Scene& s = *s_scene;
	const BuildingDef b = building();
	for (int i = 0; i < s.plateCount(); ++i)
	{
		ASSERT_GT(s.trajectory(i).size(), 4000u);
		double minY = 1e9, minD = 1e9;
		for (const TrajectoryRow& r : s.trajectory(i))
			for (const btVector3& c : corners(s.plate(i).geometry(), r.x_WP, r.q_WP))
			{
				minY = std::min(minY, c.y());
				minD = std::min(minD, signedDistanceToBox(c, b));
			}
		// contact penetration stays at Bullet's collision-margin scale (centimetres), never the plate size
		EXPECT_GT(minY, -0.02) << "plate " << i;
		EXPECT_GT(minD, -0.02) << "plate " << i;
	}
}

TEST_F(SmallScene, ImpactRecordsAgreeWithTrajectoryAndIndependentEnergy)
{
	const Scene& s = *s_scene;
	const BuildingDef b = building();
	ASSERT_EQ(s.hitKind(0), HitKind::Building);
	EXPECT_EQ(s.hitBuilding(0), 0);
	ASSERT_EQ(s.hitKind(1), HitKind::Ground);
	for (int i = 0; i < s.plateCount(); ++i)
	{
		const ImpactRecord& imp = s.impact(i);
		ASSERT_TRUE(imp.happened);
		// the impact state is the state at the start of the contact substep = the trajectory row there
		const TrajectoryRow* r = rowAt(s, i, imp.t);
		ASSERT_NE(r, nullptr) << "no trajectory row at the impact time " << imp.t;
		EXPECT_LT((r->x_WP - imp.x_WP).length(), 1e-12);
		EXPECT_LT((r->v_WP - imp.v_WP).length(), 1e-12);
		EXPECT_LT((r->w_WP - imp.w_WP).length(), 1e-12);
		const Plate& p = s.plate(i);
		EXPECT_NEAR(imp.kinetic_energy, kineticEnergy(p, *r), 1e-9 * std::max(1.0, imp.kinetic_energy));
		EXPECT_NEAR(imp.speed, r->v_WP.length(), 1e-12);
		EXPECT_NEAR(imp.momentum, p.mass() * r->v_WP.length(), 1e-9);
		EXPECT_GT(imp.kinetic_energy, 0.0);
		// the plate was falling onto the surface it hit
		EXPECT_LT(imp.v_WP.y(), 0.0);
		// at first contact the lowest corner is within one step of travel (plus a margin) of the surface
		const auto cs = corners(p.geometry(), imp.x_WP, r->q_WP);
		const double reach = imp.speed * s.def().dt + 0.02;
		double gap = 1e9;
		for (const btVector3& c : cs)
			gap = std::min(gap, s.hitKind(i) == HitKind::Ground ? c.y() : signedDistanceToBox(c, b));
		EXPECT_GT(gap, -0.02) << "plate " << i;
		EXPECT_LT(gap, reach) << "plate " << i;
	}
	// the roof plate hit the roof from above: its centroid is over the roof, above it
	EXPECT_LT(std::fabs(s.impact(0).x_WP.x() - b.center_W.x()), 0.5 * b.size.x());
	EXPECT_GT(s.impact(0).x_WP.y(), b.roofHeight());
	// a free fall from 9.5 m onto the 8 m roof: the vertical speed cannot exceed sqrt(2 g 1.5)
	// (the aerodynamic load of a falling plate opposes the fall)
	EXPECT_LT(-s.impact(0).v_WP.y(), std::sqrt(2 * kG * 1.5) + 0.05);
}

TEST_F(SmallScene, CsvOutputsHaveTheDocumentedColumns)
{
	const Scene& s = *s_scene;
	const std::string csv = sceneTrajectoryCsv(s.trajectory(0));
	std::istringstream in(csv);
	std::string header, line;
	std::getline(in, header);
	EXPECT_EQ(header, "t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,Fx,Fy,Fz,Mx,My,Mz");
	std::size_t rows = 0;
	while (std::getline(in, line))
	{
		++rows;
		EXPECT_EQ(std::count(line.begin(), line.end(), ','), 19);
	}
	EXPECT_EQ(rows, s.trajectory(0).size());
	const std::string impacts = impactTableCsv(s);
	std::istringstream ti(impacts);
	std::getline(ti, header);
	EXPECT_EQ(header, "plate,t,x,y,z,speed,kinetic_energy,momentum,hit");
	std::getline(ti, line);
	EXPECT_EQ(line.substr(0, 2), "0,");
	EXPECT_EQ(line.substr(line.rfind(',') + 1), "building");
	std::getline(ti, line);
	EXPECT_EQ(line.substr(line.rfind(',') + 1), "ground");
}

TEST(Scene, IdenticalScenesGiveBitwiseIdenticalTrajectories)
{
	SceneDef def = twoPlatesOneBuilding();
	Scene a(def), b(def);
	a.runUntil(0.8);
	b.runUntil(0.8);
	for (int i = 0; i < a.plateCount(); ++i)
	{
		const TrajectoryRow& ra = a.trajectory(i).back();
		const TrajectoryRow& rb = b.trajectory(i).back();
		EXPECT_EQ(ra.x_WP, rb.x_WP);
		EXPECT_EQ(ra.v_WP, rb.v_WP);
		EXPECT_EQ(ra.w_WP, rb.w_WP);
		EXPECT_EQ(ra.F_W, rb.F_W);
	}
}

TEST(Scene, BadDefinitionsNameTheField)
{
	SceneDef def = twoPlatesOneBuilding();
	def.plates[1].mass = -1;
	try
	{
		Scene s(def);
		FAIL() << "no InputError";
	}
	catch (const InputError& e)
	{
		EXPECT_NE(std::string(e.what()).find("plates[1].mass"), std::string::npos) << e.what();
	}
	def = twoPlatesOneBuilding();
	def.buildings[0].size.setY(0);
	try
	{
		Scene s(def);
		FAIL() << "no InputError";
	}
	catch (const InputError& e)
	{
		EXPECT_NE(std::string(e.what()).find("buildings[0].size"), std::string::npos) << e.what();
	}
	def = twoPlatesOneBuilding();
	def.dt = 0;
	EXPECT_THROW(Scene s(def), InputError);
	def = twoPlatesOneBuilding();
	def.model = "nonsense";
	EXPECT_THROW(Scene s(def), InputError);
}

TEST(Scene, BenchmarkSceneKeepsPlatesApartAndPlanar)
{
	const SceneDef def = makeBenchmarkScene(1000);
	ASSERT_EQ(def.plates.size(), 1000u);
	EXPECT_FALSE(def.ground);
	EXPECT_EQ(def.model, "qs2");
	// every pair of centroids at least one lattice spacing apart (6 m > 1.41 m plate diagonal)
	double minD = 1e9;
	for (std::size_t i = 0; i < def.plates.size(); ++i)
		for (std::size_t j = i + 1; j < def.plates.size(); ++j)
			minD = std::min(minD, (def.plates[i].x_WP - def.plates[j].x_WP).length());
	EXPECT_NEAR(minD, 6.0, 1e-12);
	// planar: span along +Z, so QS2's plugin constraint accepts every plate
	for (const PlateDef& p : def.plates)
	{
		EXPECT_TRUE(p.planar);
		EXPECT_NEAR(btMatrix3x3(p.q_WP).getColumn(2).z(), 1.0, 1e-12);
	}
	// a short aerodynamic run: the plates stay farther apart than their diagonal, none hits another
	SceneDef small = makeBenchmarkScene(27);
	Scene s(small);
	for (int k = 0; k < 300; ++k) s.step();
	for (int i = 0; i < s.plateCount(); ++i)
	{
		EXPECT_FALSE(s.impact(i).happened) << "plate " << i;
		for (int j = i + 1; j < s.plateCount(); ++j)
			EXPECT_GT((s.plate(i).body()->getCenterOfMassPosition() - s.plate(j).body()->getCenterOfMassPosition()).length(), 1.5);
	}
}

}  // namespace
