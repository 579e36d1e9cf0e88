// Boundary conditions of a box moving through the air (fluid/src/boundary.cpp, solver.cpp): the
// FarField face, and faces exchanged at run time with Solver::setBoundary.
#include "fluid_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace wb::fluid;
using namespace wb::fluid::test;

namespace {

// a 3D box with an inflow at x-min, outflow at x-max and `side` on the y and z faces; the world
// air moves at wind_W everywhere
SolverDef movingBoxDef(BcType side, const Vec3& wind_W)
{
	SolverDef d = makeDef(3, 12, 1.0, side);
	d.grid.nx = 16;
	d.grid.lx = 1.2;
	d.nu = 1e-3;
	for (auto& b : d.bc)
		b.inflow_velocity_W = wind_W;
	d.bc[0].type = BcType::Inflow;
	d.bc[1].type = BcType::Outflow;
	return d;
}

// largest deviation of the relative field from the uniform value U_rel over all faces
double maxDeviation(const Solver& s, const Vec3& U_rel)
{
	const Grid& g = s.grid();
	double d = 0.0;
	for (int k = 0; k < g.nz; ++k)
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i < g.nx; ++i)
				d = std::max({d, std::fabs(s.u()(i, j, k) - U_rel.x()), std::fabs(s.v()(i, j, k) - U_rel.y()),
					std::fabs(s.w()(i, j, k) - U_rel.z())});
	return d;
}

void fillUniform(Solver& s, const Vec3& U_rel)
{
	s.u().fill(U_rel.x());
	s.v().fill(U_rel.y());
	s.w().fill(U_rel.z());
	s.applyBoundaryConditions();
}

}  // namespace

// With the air moving along the faces and a box at rest, a FarField face imposes exactly what a
// FreeSlip face does: the two runs of a disturbed stream are identical bit for bit.
TEST(FarField, EqualsFreeSlipWhenTheAirMovesAlongTheFace)
{
	const Vec3 wind{1.0, 0.0, 0.0};
	Solver a(movingBoxDef(BcType::FarField, wind)), b(movingBoxDef(BcType::FreeSlip, wind));
	for (Solver* s : {&a, &b})
	{
		randomVelocity(*s, 5u);
		s->u()(3, 4, 5) += 1.0;
		s->projectInitial();
	}
	for (int n = 0; n < 10; ++n)
	{
		const double dt = a.step();
		b.step(dt);
	}
	EXPECT_EQ(0, std::memcmp(a.u().data(), b.u().data(), a.u().size() * sizeof(double)));
	EXPECT_EQ(0, std::memcmp(a.v().data(), b.v().data(), a.v().size() * sizeof(double)));
	EXPECT_EQ(0, std::memcmp(a.w().data(), b.w().data(), a.w().size() * sizeof(double)));
}

// A box falling and drifting through a wind (frame velocity V, accelerating): with FarField side
// faces the relative stream stays the uniform U - V(t) to round-off, through every face, where a
// FreeSlip side (normal velocity 0 in the box) cannot carry the vertical relative flow.
TEST(FarField, CarriesTheUniformRelativeStreamOfAnAcceleratingBox)
{
	const Vec3 wind{5.0, 0.0, 0.0};
	SolverDef d = movingBoxDef(BcType::FarField, wind);
	d.frame.velocity_W = {1.0, -2.0, 0.5};
	d.frame.acceleration_W = {2.0, -3.0, 1.0};
	Solver s(d);
	fillUniform(s, {4.0, 2.0, -0.5});
	s.projectInitial();
	for (int n = 0; n < 20; ++n)
		s.step(2e-3);
	const Vec3 V = s.frameVelocity_W();
	EXPECT_NEAR(V.y(), -2.0 - 3.0 * s.time(), 1e-12);
	EXPECT_LT(maxDeviation(s, {wind.x() - V.x(), wind.y() - V.y(), wind.z() - V.z()}), 1e-11);
	EXPECT_LT(s.maxDivergence() * s.grid().dx, 1e-12);
}

// The ground entering the box: a FarField face exchanged for a Wall at rest in the world takes the
// wall's relative velocity -V on its ghosts (tangential) and a zero normal velocity; exchanging an
// Outflow or Periodic face is refused, naming the face.
TEST(SetBoundary, ExchangesAFarFieldFaceForAWallAndRefusesOutflowAndPeriodic)
{
	const Vec3 wind{3.0, 0.0, 0.0};
	SolverDef d = movingBoxDef(BcType::FarField, wind);
	d.frame.velocity_W = {2.0, 0.0, 0.0};
	Solver s(d);
	fillUniform(s, {1.0, 0.0, 0.0});
	BoundaryDef ground;
	ground.type = BcType::Wall;
	ground.wall_velocity_W = {0.0, 0.0, 0.0};
	s.setBoundary(Face::YMin, ground);
	EXPECT_EQ(s.def().bc[int(Face::YMin)].type, BcType::Wall);
	const Grid& g = s.grid();
	// tangential u: the face between the first cell and its ghost carries the wall's -V = -2
	for (int k = 0; k < g.nz; ++k)
		for (int i = 1; i < g.nx; ++i)
			EXPECT_NEAR(0.5 * (s.u()(i, -1, k) + s.u()(i, 0, k)), -2.0, 1e-14);
	for (int k = 0; k < g.nz; ++k)
		for (int i = 0; i < g.nx; ++i)
			EXPECT_EQ(s.v()(i, 0, k), 0.0);
	for (int n = 0; n < 5; ++n)
		s.step(2e-3);
	EXPECT_LT(s.maxDivergence() * g.dx, 1e-12);
	try
	{
		s.setBoundary(Face::XMax, ground);
		ADD_FAILURE() << "exchanging the outflow face must be refused";
	}
	catch (const InputError& e)
	{
		EXPECT_NE(std::string(e.what()).find("XMax"), std::string::npos) << e.what();
	}
	SolverDef p = makeDef(2, 8, 1.0, BcType::Periodic);
	Solver sp(p);
	EXPECT_THROW(sp.setBoundary(Face::XMin, ground), InputError);
	BoundaryDef outflow;
	outflow.type = BcType::Outflow;
	EXPECT_THROW(s.setBoundary(Face::ZMax, outflow), InputError);
}

// A FarField face with no Outflow face in the box has no mass balance: refused at construction.
TEST(FarField, NeedsAnOutflowFace)
{
	SolverDef d = makeDef(2, 8, 1.0, BcType::FarField);
	EXPECT_THROW(Solver s(d), InputError);
}
