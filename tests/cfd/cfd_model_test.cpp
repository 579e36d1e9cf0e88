// The coupled CFD model in its frames (cfd/src/cfd_model.cpp, body_box.cpp): loads that must vanish,
// Galilean equivalence of a moving body and a wind, set-up errors, and its state round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "cfd_test_world.h"
#include "windborne/errors.h"

namespace wb {
namespace {

using test::CfdWorld;

// a small, fast set-up: 2D or 3D, a coarse grid in a short box
cfd::CfdModelDef smallDef(int dim)
{
	cfd::CfdModelDef d;
	d.dim = dim;
	d.cells_per_length = dim == 2 ? 8 : 4;
	d.box = dim == 2 ? btVector3(8, 6, 1) : btVector3(6, 5, 5);
	d.threads = 1;
	d.fft_measure = false;
	return d;
}

// the seed's plate at alpha0 = 30 deg, centroid 10 m up
DebrisDef seedPlate(const btVector3& v0)
{
	DebrisDef p;
	p.shape = BodyShape::plate(PlateGeometry{});
	p.mass = 3.0;
	p.x_WP = btVector3(0, 10, 0);
	p.q_WP = btQuaternion(btVector3(0, 0, 1), -30.0 * 3.14159265358979323846 / 180.0);
	p.v_WP = v0;
	return p;
}

// A body carried exactly by the wind (v0 = U, no gravity, no spin) feels no load: the box, started
// at the body's velocity or at rest and catching up through its tracking (frame acceleration and
// inflow change together), keeps the relative air uniform and equal to the body's relative motion.
void expectNoLoadWhenCarriedByTheWind(int dim, bool boxAtRest)
{
	const double U = 20.0, q = 0.5 * 1.225 * U * U, A = 1.0, L = 1.0;
	cfd::CfdModelDef d = smallDef(dim);
	d.box_starts_at_rest = boxAtRest;
	CfdWorld w(d, seedPlate(btVector3(U, 0, 0)), btVector3(U, 0, 0), 0.0);
	double fMax = 0.0, mMax = 0.0;
	for (int n = 0; n < 500; ++n)
	{
		w.step(2e-3);
		fMax = std::max(fMax, w.load().F_W.length());
		mMax = std::max(mMax, w.load().M_W.length());
	}
	EXPECT_LE(fMax, 1e-3 * q * A) << (boxAtRest ? "box from rest" : "box at the body's velocity");
	EXPECT_LE(mMax, 1e-3 * q * A * L);
	// the body really travelled 20 m and the box followed it
	EXPECT_NEAR(w.body->body()->getCenterOfMassPosition().x(), U * 1.0, 1e-9);
	const cfd::CfdBox box = w.model.boxes().at(0);
	EXPECT_NEAR(box.solver->frameVelocity_W().x(), U, boxAtRest ? 0.5 : 1e-12);
}

TEST(CfdFrames, CarriedByTheWindNoLoad2d)
{
	expectNoLoadWhenCarriedByTheWind(2, false);
	expectNoLoadWhenCarriedByTheWind(2, true);
}

TEST(CfdFrames, CarriedByTheWindNoLoad3d)
{
	expectNoLoadWhenCarriedByTheWind(3, false);
	expectNoLoadWhenCarriedByTheWind(3, true);
}

// A body at rest in still air without gravity feels nothing at all.
TEST(CfdFrames, AtRestInStillAirNoLoad)
{
	for (int dim : {2, 3})
	{
		CfdWorld w(smallDef(dim), seedPlate(btVector3(0, 0, 0)), btVector3(0, 0, 0), 0.0);
		double fMax = 0.0;
		for (int n = 0; n < 50; ++n)
		{
			w.step(2e-3);
			fMax = std::max(fMax, w.load().F_W.length() + w.load().M_W.length());
		}
		EXPECT_LE(fMax, 1e-9) << dim << "D";
	}
}

// Galilean equivalence: a broadside plate moving at -v through still air (its box started at rest
// and catching up) and the same plate held in a wind v give the same mean drag over the window
// after the box has caught up, within 3 %. At Re = v L / nu = 40 the wake is steady, so the window
// mean is the mean; the moving body crosses grid lines, the held one does not.
void expectMovingEqualsHeld(int dim)
{
	const double v = 5.0;
	cfd::CfdModelDef d = smallDef(dim);
	d.kinematic_viscosity = v * 1.0 / 40.0;
	d.wall = fluid::WallCondition::NoSlip;
	d.les = fluid::SgsModel::None;
	d.follow_time = 0.05;
	d.box_starts_at_rest = true;
	DebrisDef moving = seedPlate(btVector3(-v, 0, 0));
	moving.q_WP = btQuaternion(btVector3(0, 0, 1), 0.5 * 3.14159265358979323846);
	DebrisDef held = moving;
	held.v_WP = btVector3(0, 0, 0);
	CfdWorld a(d, moving, btVector3(0, 0, 0), 0.0);
	CfdWorld b(d, held, btVector3(v, 0, 0), 0.0);
	a.prescribeMotion();
	b.prescribeMotion();
	double sa = 0, sb = 0;
	int n = 0;
	const int K = 500;
	for (int k = 0; k < K; ++k)
	{
		a.step(2e-3);
		b.step(2e-3);
		if (k >= K * 3 / 5)
		{
			// drag along the relative wind, +x for both
			sa += a.load().F_W.x();
			sb += b.load().F_W.x();
			++n;
		}
	}
	sa /= n;
	sb /= n;
	EXPECT_GT(sb, 0.5 * 0.5 * 1.225 * v * v);  // a real drag (C_D > 0.5)
	EXPECT_NEAR(sa / sb, 1.0, 0.03) << dim << "D: moving " << sa << " N, held " << sb << " N";
	EXPECT_NEAR(a.model.boxes().at(0).solver->frameVelocity_W().x(), -v, 1e-3 * v);
}

TEST(CfdFrames, MovingThroughStillAirEqualsHeldInWind2d)
{
	expectMovingEqualsHeld(2);
}

TEST(CfdFrames, MovingThroughStillAirEqualsHeldInWind3d)
{
	expectMovingEqualsHeld(3);
}

// Set-ups that cannot work are refused with the option named: too few cells, a box too small for
// the body, a sphere in 2D, the memory.
TEST(CfdModel, BadSetupsAreClearErrors)
{
	auto expectError = [](const cfd::CfdModelDef& d, const DebrisDef& body, const std::string& needle) {
		try {
			CfdWorld w(d, body, btVector3(20, 0, 0), 9.81);
			ADD_FAILURE() << "expected InputError containing " << needle;
		} catch (const InputError& e) {
			EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
		}
	};
	cfd::CfdModelDef d = smallDef(2);
	d.cells_per_length = 3;
	EXPECT_THROW(cfd::CfdAeroModel m(d), InputError);
	d = smallDef(2);
	d.box = btVector3(1.5, 6, 1);
	expectError(d, seedPlate(btVector3(0, 0, 0)), "--box");
	d = smallDef(2);
	d.box = btVector3(8.1, 6, 1);
	expectError(d, seedPlate(btVector3(0, 0, 0)), "whole number");
	DebrisDef ball;
	ball.shape = BodyShape::sphere(0.5);
	ball.x_WP = btVector3(0, 10, 0);
	expectError(smallDef(2), ball, "sphere");
	d = smallDef(3);
	d.memory_limit = 1e6;
	expectError(d, seedPlate(btVector3(0, 0, 0)), "GB");
	// a plate lighter than its added mass (pi/4 rho L^2 W = 0.962 kg) with the explicit coupling
	DebrisDef light = seedPlate(btVector3(0, 0, 0));
	light.mass = 0.9;
	expectError(smallDef(2), light, "--coupling = explicit");
	d = smallDef(2);
	d.coupling = cfd::Coupling::Implicit;
	EXPECT_NO_THROW(CfdWorld(d, light, btVector3(20, 0, 0), 9.81));
	light.mass = 1.0;
	EXPECT_NO_THROW(CfdWorld(smallDef(2), light, btVector3(20, 0, 0), 9.81));
	DebrisDef low = seedPlate(btVector3(0, 0, 0));
	low.x_WP.setY(0.3);
	expectError(smallDef(2), low, "ground");
}

// A body the box cannot follow (a tracking time of 100 s against a plate blown along at 20 m/s) leaves
// it: the run stops with a SimulationError naming the body, the time and the box in world coordinates.
TEST(CfdModel, ABodyLeavingTheBoxStopsTheRunNamingBodyTimeAndBox)
{
	cfd::CfdModelDef d = smallDef(2);
	d.follow_time = 100.0;
	CfdWorld w(d, seedPlate(btVector3(0, 0, 0)), btVector3(20, 0, 0), 9.81);
	try
	{
		for (int n = 0; n < 2000; ++n) w.step(2e-3);
		FAIL() << "expected the plate to leave its box";
	}
	catch (const SimulationError& e)
	{
		const std::string m = e.what();
		EXPECT_NE(m.find("body 0"), std::string::npos) << m;
		EXPECT_NE(m.find("t = "), std::string::npos) << m;
		EXPECT_NE(m.find("flow box ["), std::string::npos) << m;
		EXPECT_NE(m.find("leaves the box"), std::string::npos) << m;
	}
	// it left downstream: beyond the box's x-max face minus its half-size and kernel
	EXPECT_GT(w.body->body()->getCenterOfMassPosition().x(), 8.0 * 2.0 / 3.0 - 0.7);
}

// A plate thrown steeply at the ground lands: Bullet finds its contact only after the plate has
// crossed the ground plane within a step, and the box, standing on the ground, keeps the run going
// until the plugin records the impact.
TEST(CfdModel, APlateThrownAtTheGroundLandsInsideItsBox)
{
	for (double vy : {-4.0, -10.0})
	{
		cfd::CfdModelDef d = smallDef(2);
		DebrisDef p = seedPlate(btVector3(0, vy, 0));
		p.x_WP = btVector3(0, 1.2, 0);
		p.q_WP = btQuaternion(btVector3(0, 0, 1), 60.0 * 3.14159265358979323846 / 180.0);
		CfdWorld w(d, p, btVector3(0, 0, 0), 9.81, true);
		double lowest = 1e9;
		int n = 0;
		for (; n < 400 && !w.plugin->impact(0).happened; ++n)
		{
			ASSERT_NO_THROW(w.step(5e-3)) << "v_y = " << vy << " m/s, step " << n;
			btVector3 lo, hi;
			w.body->body()->getCollisionShape()->getAabb(w.body->body()->getWorldTransform(), lo, hi);
			lowest = std::min(lowest, lo.y());
		}
		EXPECT_TRUE(w.plugin->impact(0).happened) << "v_y = " << vy << " m/s";
		EXPECT_LT(n, 400);
		EXPECT_LT(lowest, 0.05) << "the plate reached the ground";
	}
}

// The model's state round trip: a run saved after some substeps and restored into a fresh model
// (with the Bullet state) continues with bit-for-bit the loads of the run that never stopped; a
// state from another set-up is refused.
TEST(CfdModel, SavedStateContinuesBitForBit)
{
	cfd::CfdModelDef d = smallDef(2);
	const DebrisDef plate = seedPlate(btVector3(0, 0, 0));
	CfdWorld a(d, plate, btVector3(20, 0, 0), 9.81);
	for (int n = 0; n < 40; ++n) a.step(2e-3);
	const std::string state = a.plugin->saveState();
	for (int n = 0; n < 20; ++n) a.step(2e-3);

	CfdWorld b(d, plate, btVector3(20, 0, 0), 9.81);
	b.plugin->loadState(state);
	for (int n = 0; n < 20; ++n) b.step(2e-3);
	EXPECT_EQ(a.load().F_W, b.load().F_W);
	EXPECT_EQ(a.load().M_W, b.load().M_W);
	EXPECT_EQ(a.body->body()->getCenterOfMassPosition(), b.body->body()->getCenterOfMassPosition());
	EXPECT_EQ(a.plugin->time(), b.plugin->time());
	EXPECT_GT(a.body->body()->getLinearVelocity().x(), 1.0);  // the plate was really blown along

	cfd::CfdModelDef other = d;
	other.cells_per_length = 10;
	CfdWorld c(other, plate, btVector3(20, 0, 0), 9.81);
	EXPECT_THROW(c.plugin->loadState(state), InputError);
}

}  // namespace
}  // namespace wb
