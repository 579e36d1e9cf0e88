// Solver behaviour: cavity against Ghia, restart bit for bit, Galilean frame, outflow mass,
// sampling, guards and input errors (fluid/src/*.cpp).
#include "fluid_test_util.h"

#include "windborne/fluid/io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

using namespace wb::fluid;
using namespace wb::fluid::test;

namespace {

std::string tmpPath(const std::string& name)
{
	return ::testing::TempDir() + "wb_fluid_" + name;
}

bool bitEqual(const Field& a, const Field& b)
{
	return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

// Lid-driven cavity, Re 100, 32^2, to steady state, against Ghia, Ghia & Shin (1982) Table I/II
// (Ghia, Ghia & Shin 1982). Measured: 0.0021 (u) and 0.0084 (v), the same as at 64^2, so the
// residual is dominated by Ghia's own ~1 % (129^2) error; tolerance 0.015 leaves margin for that
// and still catches any real defect (a first-order or mis-staggered scheme is off by > 0.03).
TEST(Cavity, Re100Coarse32AgainstGhia)
{
	SolverDef d = makeDef(2, 32, 1.0, BcType::Wall);
	d.bc[int(Face::YMax)].wall_velocity_W = {1.0, 0.0, 0.0};
	d.nu = 0.01;
	Solver s(d);
	// Ghia Re 100 interior points
	const double y[] = {0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5, 0.4531, 0.2813, 0.1719, 0.1016,
		0.0703, 0.0625, 0.0547};
	const double u[] = {0.84123, 0.78871, 0.73722, 0.68717, 0.23151, 0.00332, -0.13641, -0.20581, -0.21090, -0.15662,
		-0.10150, -0.06434, -0.04775, -0.04192, -0.03717};
	const double x[] = {0.9688, 0.9609, 0.9531, 0.9453, 0.9063, 0.8594, 0.8047, 0.5, 0.2344, 0.2266, 0.1563, 0.0938,
		0.0781, 0.0703, 0.0625};
	const double v[] = {-0.05906, -0.07391, -0.08864, -0.10313, -0.16914, -0.22445, -0.24533, 0.05454, 0.17527, 0.17507,
		0.16077, 0.12317, 0.10890, 0.10091, 0.09233};
	while (s.time() < 20.0)
		s.step();
	double du = 0.0, dv = 0.0;
	for (int q = 0; q < 15; ++q)
	{
		const double pu[3] = {0.5, y[q], 0.0}, pv[3] = {x[q], 0.5, 0.0};
		double a[3], b[3];
		s.sampleVelocity(pu, a, 1);
		s.sampleVelocity(pv, b, 1);
		du = std::max(du, std::fabs(a[0] - u[q]));
		dv = std::max(dv, std::fabs(b[1] - v[q]));
	}
	std::printf("cavity Re 100 32^2: max |u - u_Ghia| = %.4f, max |v - v_Ghia| = %.4f\n", du, dv);
	EXPECT_LT(du, 0.015);
	EXPECT_LT(dv, 0.015);
	EXPECT_LT(s.maxDivergence() * s.grid().dx, 1e-12);
}

namespace {

// a 3D run exercising every path that carries state: inflow plane callback, convective outflow,
// walls, periodic z, eddy viscosity, forcing and body force hooks, accelerating frame, hook state
struct RichRun
{
	std::unique_ptr<Solver> s;
	long counter = 0;  // hook state saved through a CheckpointHook

	explicit RichRun(bool measure)
	{
		SolverDef d = makeDef(3, 10, 1.0, BcType::Wall);
		d.grid.nx = 16;
		d.grid.lx = 1.6;
		d.fft_measure = measure;
		d.nu = 2e-3;
		d.body_force = true;
		d.bc[0].type = BcType::Inflow;
		d.bc[0].inflow_plane = [](InflowPlane& p) {
			for (int b = 0; b < p.n2; ++b)
				for (int a = 0; a < p.n1; ++a)
				{
					const std::size_t q = std::size_t(a) + std::size_t(p.n1) * b;
					p.un[q] = 1.0 + 0.1 * std::sin(6.0 * p.c1[a] + 3.0 * p.t) * std::cos(4.0 * p.c2[b]);
					p.ut1[q] = 0.05 * std::cos(5.0 * p.c2[b] - p.t);
					p.ut2[q] = 0.0;
				}
		};
		d.bc[1].type = BcType::Outflow;
		d.bc[3].type = BcType::FreeSlip;
		d.bc[4].type = d.bc[5].type = BcType::Periodic;
		d.frame.velocity_W = {-0.2, 0.0, 0.0};
		d.frame.acceleration_W = {-0.1, 0.05, 0.0};
		s = std::make_unique<Solver>(d);
		randomVelocity(*s, 11u);
		s->projectInitial();
		s->setEddyViscosity([](const Solver& sv, const StageInfo&, Field& nut) {
			const Grid& g = sv.grid();
			for (int k = 0; k < g.nz; ++k)
				for (int j = 0; j < g.ny; ++j)
					for (int i = 0; i < g.nx; ++i)
						nut(i, j, k) = 1e-3 * std::fabs(sv.u()(i + 1, j, k) - sv.u()(i, j, k)) / g.dx * g.dx * g.dx;
		});
		s->setForcing([this](Solver& sv, const StageInfo& st) {
			++counter;
			// damp a small block towards rest (a crude immersed obstacle)
			for (int k = 3; k < 6; ++k)
				for (int j = 3; j < 6; ++j)
					for (int i = 5; i < 8; ++i)
						sv.u()(i, j, k) *= 0.5 + 0.01 * double(counter % 7) + 0.0 * st.alpha_dt;
		});
		for (int k = 0; k < 10; ++k)
			for (int j = 0; j < 10; ++j)
				for (int i = 0; i < 16; ++i)
					s->fy()(i, j, k) = -0.1 * std::sin(double(i + j + k));
		s->addCheckpointHook({"counter", [this]() { return std::to_string(counter); },
			[this](const std::string& b) { counter = std::stol(b); }});
	}
};

}  // namespace

// A run restarted from a checkpoint matches the uninterrupted run bit for bit (the checkpoint API).
TEST(Checkpoint, RestartBitForBit)
{
	const std::string path = tmpPath("restart.ckpt");
	RichRun a(true);
	for (int n = 0; n < 12; ++n)
		a.s->step();
	RichRun b(true);
	for (int n = 0; n < 5; ++n)
		b.s->step();
	b.s->saveCheckpoint(path);
	RichRun c(true);
	c.counter = -100;
	c.s->loadCheckpoint(path);
	EXPECT_EQ(c.counter, b.counter);
	for (int n = 0; n < 7; ++n)
		c.s->step();
	EXPECT_EQ(c.s->stepCount(), 12);
	EXPECT_EQ(c.s->time(), a.s->time());
	EXPECT_TRUE(bitEqual(c.s->u(), a.s->u()));
	EXPECT_TRUE(bitEqual(c.s->v(), a.s->v()));
	EXPECT_TRUE(bitEqual(c.s->w(), a.s->w()));
	EXPECT_TRUE(bitEqual(c.s->p(), a.s->p()));
	EXPECT_EQ(c.s->framePosition_W().x(), a.s->framePosition_W().x());
	EXPECT_EQ(c.counter, a.counter);
	// and the run really moved: the restart is not trivially equal
	EXPECT_GT(a.s->maxSpeed(), 0.5);
	EXPECT_LT(a.s->maxDivergence() * a.s->grid().dx, 1e-12);
	std::remove(path.c_str());
}

// The in-memory snapshot (saveState / restoreState) of a run with inflow, outflow, a moving and
// accelerating frame, an eddy viscosity, a forcing hook and checkpoint-hook state: after a restore,
// the same steps repeat bit for bit, hook state included, and a snapshot can be restored twice.
TEST(Checkpoint, SnapshotRestoreRepeatsTheStepsBitForBit)
{
	RichRun a(false);
	for (int n = 0; n < 4; ++n)
		a.s->step();
	const std::string snap = a.s->saveState();
	const long counter0 = a.counter;
	for (int n = 0; n < 3; ++n)
		a.s->step(0.004);
	const Field u1 = a.s->u(), p1 = a.s->p();
	const double t1 = a.s->time();
	const Vec3 x1 = a.s->framePosition_W();
	const long counter1 = a.counter;
	for (int repeat = 0; repeat < 2; ++repeat)
	{
		a.s->restoreState(snap);
		EXPECT_EQ(a.counter, counter0);
		EXPECT_EQ(a.s->stepCount(), 4);
		for (int n = 0; n < 3; ++n)
			a.s->step(0.004);
		EXPECT_EQ(a.s->time(), t1);
		EXPECT_EQ(a.counter, counter1);
		EXPECT_TRUE(bitEqual(a.s->u(), u1));
		EXPECT_TRUE(bitEqual(a.s->p(), p1));
		EXPECT_EQ(a.s->framePosition_W().x(), x1.x());
		EXPECT_EQ(a.s->framePosition_W().y(), x1.y());
	}
	EXPECT_THROW(a.s->restoreState(snap.substr(0, snap.size() / 2)), InputError);
}

TEST(Checkpoint, WrongGridOrMissingHookIsAnError)
{
	const std::string path = tmpPath("wrong.ckpt");
	RichRun a(false);
	a.s->step();
	a.s->saveCheckpoint(path);
	SolverDef d = makeDef(3, 12, 1.0, BcType::Wall);
	Solver other(d);
	EXPECT_NE(errorOf([&] { other.loadCheckpoint(path); }).find("grid.nx = 16"), std::string::npos);
	std::remove(path.c_str());
	EXPECT_NE(errorOf([&] { other.loadCheckpoint(path); }).find("cannot be opened"), std::string::npos);
}

namespace {

// 2D channel: inflow at x-min, convective outflow at x-max, free slip at y; a vortex on top of
// the uniform stream
SolverDef channelDef(const Vec3& wind_W)
{
	SolverDef d = makeDef(2, 24, 1.0, BcType::FreeSlip);
	d.grid.nx = 48;
	d.grid.lx = 2.0;
	d.nu = 1e-3;
	d.bc[0].type = BcType::Inflow;
	d.bc[0].inflow_velocity_W = wind_W;
	d.bc[1].type = BcType::Outflow;
	return d;
}

void setStreamWithVortex(Solver& s, double U)
{
	const Grid& g = s.grid();
	for (int j = 0; j < g.ny; ++j)
		for (int i = 0; i <= g.nx; ++i)
		{
			const double x = g.xf(i) - 0.6, y = g.yc(j) - 0.5;
			s.u()(i, j, 0) = U - 2.0 * y * std::exp(-(x * x + y * y) / 0.02);
		}
	for (int j = 0; j <= g.ny; ++j)
		for (int i = 0; i < g.nx; ++i)
		{
			const double x = g.xc(i) - 0.6, y = g.yf(j) - 0.5;
			s.v()(i, j, 0) = 2.0 * x * std::exp(-(x * x + y * y) / 0.02);
		}
	s.projectInitial();
}

}  // namespace

// Galilean check for the fluid alone: a uniform wind U in a fixed box equals still air seen from
// a box moving at -U. The relative fields are identical; world velocities differ by V.
TEST(Frame, GalileanUniformWindVsMovingFrame)
{
	const double U = 1.5;
	Solver a(channelDef({U, 0.0, 0.0}));
	SolverDef db = channelDef({0.0, 0.0, 0.0});
	db.frame.velocity_W = {-U, 0.0, 0.0};
	Solver b(db);
	setStreamWithVortex(a, U);
	setStreamWithVortex(b, U);
	for (int n = 0; n < 30; ++n)
	{
		const double dt = a.step();
		b.step(dt);
	}
	double diff = 0.0;
	for (std::size_t q = 0; q < a.u().size(); ++q)
		diff = std::max({diff, std::fabs(a.u().raw()[q] - b.u().raw()[q]), std::fabs(a.v().raw()[q] - b.v().raw()[q])});
	EXPECT_LT(diff, 1e-13);
	EXPECT_NEAR(b.framePosition_W().x(), -U * b.time(), 1e-13);
	// world sampling: at the same point of the box, world velocities differ by V
	const double pa[3] = {0.8, 0.45, 0.0};
	const double pb[3] = {0.8 + b.framePosition_W().x(), 0.45, 0.0};
	double ua[3], ub[3];
	a.sampleVelocity(pa, ua, 1);
	b.sampleVelocity(pb, ub, 1);
	EXPECT_NEAR(ua[0] - ub[0], U, 1e-13);
	EXPECT_NEAR(ua[1], ub[1], 1e-13);
	EXPECT_GT(std::fabs(ua[1]), 1e-3);  // the vortex is really there
}

// Accelerating frame: still air seen from a box with V(t) = -a t equals a fixed box whose inflow
// ramps as a t; the fictitious acceleration -dV/dt reproduces the pressure-driven acceleration.
TEST(Frame, AcceleratingFrameMatchesRampedWind)
{
	const double acc = 0.8;
	SolverDef da = channelDef({0.0, 0.0, 0.0});
	da.bc[0].inflow_plane = [acc](InflowPlane& p) {
		for (int q = 0; q < p.n1 * p.n2; ++q)
		{
			p.un[q] = acc * p.t;
			p.ut1[q] = p.ut2[q] = 0.0;
		}
	};
	Solver a(da);
	SolverDef db = channelDef({0.0, 0.0, 0.0});
	db.frame.acceleration_W = {-acc, 0.0, 0.0};
	Solver b(db);
	for (int n = 0; n < 20; ++n)
	{
		a.step(0.01);
		b.step(0.01);
	}
	double diff = 0.0;
	for (int j = 0; j < a.grid().ny; ++j)
		for (int i = 0; i <= a.grid().nx; ++i)
			diff = std::max(diff, std::fabs(a.u()(i, j, 0) - b.u()(i, j, 0)));
	EXPECT_NEAR(b.u()(10, 10, 0), acc * 0.2, 1e-12);
	EXPECT_LT(diff, 1e-12);
	EXPECT_NEAR(b.framePosition_W().x(), -0.5 * acc * 0.2 * 0.2, 1e-14);
	EXPECT_NEAR(b.frameVelocity_W().x(), -acc * 0.2, 1e-14);
}

// Convective outflow with a time-varying inflow profile and walls: after every step the net
// boundary flux is zero to round-off and the field is divergence-free; the vortex leaves the box.
TEST(Outflow, MassConservedWithVaryingInflow)
{
	SolverDef d = channelDef({0.0, 0.0, 0.0});
	d.bc[2].type = d.bc[3].type = BcType::Wall;
	d.bc[0].inflow_plane = [](InflowPlane& p) {
		for (int q = 0; q < p.n1; ++q)
		{
			const double y = p.c1[q];
			p.un[q] = 6.0 * y * (1.0 - y) * (1.0 + 0.3 * std::sin(2.0 * p.t));
			p.ut1[q] = p.ut2[q] = 0.0;
		}
	};
	Solver s(d);
	setStreamWithVortex(s, 0.0);
	const Grid& g = s.grid();
	double worstFlux = 0.0, worstDiv = 0.0, inflowSum = 0.0;
	for (int n = 0; n < 200; ++n)
	{
		s.step();
		double in = 0.0, out = 0.0;
		for (int j = 0; j < g.ny; ++j)
		{
			in += s.u()(0, j, 0) * g.dy;
			out += s.u()(g.nx, j, 0) * g.dy;
		}
		inflowSum += in;
		worstFlux = std::max(worstFlux, std::fabs(in - out));
		worstDiv = std::max(worstDiv, s.maxDivergence() * g.dx);
	}
	EXPECT_LT(worstFlux, 1e-13);
	EXPECT_LT(worstDiv, 1e-12);
	EXPECT_GT(inflowSum, 100.0);
	// after ~2 flow-throughs the vortex has left through the outflow: the part of v that is even
	// about the centreline (the vortex's signature; the pulsating channel flow has odd v) is small
	// compared with its initial 0.17
	double vmax = 0.0;
	for (int j = 1; j < g.ny; ++j)
		for (int i = 0; i < g.nx; ++i)
			vmax = std::max(vmax, 0.5 * std::fabs(s.v()(i, j, 0) + s.v()(i, g.ny - j, 0)));
	EXPECT_GT(s.time(), 2.0);
	EXPECT_LT(vmax, 0.01);
}

// Trilinear sampling of the staggered components is exact for linear fields, in world
// coordinates with a frame offset and a frame velocity.
TEST(Sampling, ExactForLinearFields)
{
	SolverDef d = makeDef(3, 8, 1.0, BcType::Wall);
	d.grid.nx = 10;
	d.grid.lx = 1.7;
	d.grid.origin_F = {-0.3, 0.2, 0.1};
	d.frame_position_W = {5.0, -1.0, 2.0};
	d.frame.velocity_W = {0.7, 0.1, -0.2};
	Solver s(d);
	const Grid& g = s.grid();
	auto lin = [](int c, double x, double y, double z) { return 0.3 * c + (1.0 + c) * x - 2.0 * y + (0.5 - c) * z; };
	const int G = Grid::kGhost;
	for (int k = -G; k < g.nz + G; ++k)
		for (int j = -G; j < g.ny + G; ++j)
			for (int i = -G; i < g.nx + G; ++i)
			{
				s.u()(i, j, k) = lin(0, g.xf(i), g.yc(j), g.zc(k));
				s.v()(i, j, k) = lin(1, g.xc(i), g.yf(j), g.zc(k));
				s.w()(i, j, k) = lin(2, g.xc(i), g.yc(j), g.zf(k));
			}
	std::mt19937_64 rng(5);
	std::uniform_real_distribution<double> r(0.0, 1.0);
	const int n = 200;
	std::vector<double> xyz(3 * n), uvw(3 * n);
	for (int q = 0; q < n; ++q)
	{
		xyz[3 * q] = 5.0 - 0.3 + 1.7 * r(rng);
		xyz[3 * q + 1] = -1.0 + 0.2 + r(rng);
		xyz[3 * q + 2] = 2.0 + 0.1 + r(rng);
	}
	s.sampleVelocity(xyz.data(), uvw.data(), n);
	double err = 0.0;
	for (int q = 0; q < n; ++q)
	{
		const double x = xyz[3 * q] - 5.0, y = xyz[3 * q + 1] + 1.0, z = xyz[3 * q + 2] - 2.0;
		err = std::max({err, std::fabs(uvw[3 * q] - lin(0, x, y, z) - 0.7), std::fabs(uvw[3 * q + 1] - lin(1, x, y, z) - 0.1),
			std::fabs(uvw[3 * q + 2] - lin(2, x, y, z) + 0.2)});
	}
	EXPECT_LT(err, 1e-13);
	// strided form (btVector3-like, 4 doubles per point) gives the same numbers
	std::vector<double> xyz4(4 * n), uvw4(4 * n, -7.0);
	for (int q = 0; q < n; ++q)
		for (int c = 0; c < 3; ++c)
			xyz4[4 * q + c] = xyz[3 * q + c];
	s.sampleVelocity(xyz4.data(), 4, uvw4.data(), 4, n);
	for (int q = 0; q < n; ++q)
	{
		for (int c = 0; c < 3; ++c)
			EXPECT_EQ(uvw4[4 * q + c], uvw[3 * q + c]);
		EXPECT_EQ(uvw4[4 * q + 3], -7.0);  // padding untouched
	}
	const double outside[3] = {5.0 - 0.31, -0.5, 2.5};
	double o[3];
	const std::string msg = errorOf([&] { s.sampleVelocity(outside, o, 1); });
	EXPECT_NE(msg.find("outside the fluid box"), std::string::npos) << msg;
}

// A NaN produced while stepping stops the run naming the component, cell, position, step and
// time, and the last good checkpoint is kept and loads.
TEST(Guard, NanWhileSteppingNamesWhereAndWhen)
{
	const std::string path = tmpPath("guard.ckpt");
	SolverDef d = makeDef(3, 8, 1.0, BcType::Periodic);
	d.nu = 0.01;
	d.checkpoint_every = 2;
	d.checkpoint_path = path;
	Solver s(d);
	randomVelocity(s, 3u);
	s.projectInitial();
	s.setForcing([](Solver& sv, const StageInfo& st) {
		if (st.step == 5 && st.stage == 1)
			sv.v()(3, 4, 5) = std::nan("");
	});
	for (int n = 0; n < 5; ++n)
		s.step();
	std::string msg;
	try
	{
		s.step();
	}
	catch (const SolverError& e)
	{
		msg = e.what();
	}
	EXPECT_NE(msg.find("not finite"), std::string::npos) << msg;
	EXPECT_NE(msg.find("step 6"), std::string::npos) << msg;
	EXPECT_NE(msg.find("cell ("), std::string::npos) << msg;
	EXPECT_NE(msg.find("last good checkpoint: " + path + " (step 4"), std::string::npos) << msg;
	// the checkpoint holds the good state of step 4
	Solver r(d);
	r.loadCheckpoint(path);
	EXPECT_EQ(r.stepCount(), 4);
	EXPECT_TRUE(std::isfinite(r.kineticEnergy()));
	std::remove(path.c_str());
	// a NaN in the initial condition is caught before the first step
	Solver q(makeDef(2, 8, 1.0, BcType::Periodic));
	q.u()(2, 3, 0) = std::nan("");
	msg = errorOf([&] { q.step(0.01); });
	EXPECT_NE(msg.find("u = nan is not finite at cell (2, 3, 0)"), std::string::npos) << msg;
	EXPECT_NE(msg.find("before the step"), std::string::npos) << msg;
	// a blow-up above the limit is caught too
	SolverDef db = makeDef(2, 8, 1.0, BcType::Periodic);
	db.blowup_velocity = 10.0;
	Solver bl(db);
	bl.v()(1, 1, 0) = 11.0;
	msg = errorOf([&] { bl.step(1e-4); });
	EXPECT_NE(msg.find("exceeds the blow-up limit 10 m/s"), std::string::npos) << msg;
	// a negative eddy viscosity from a subgrid hook stops the run too
	Solver nn(makeDef(2, 8, 1.0, BcType::Periodic));
	nn.u()(1, 1, 0) = 0.1;
	nn.setEddyViscosity([](const Solver&, const StageInfo&, Field& nut) { nut(4, 5, 0) = -1e-3; });
	msg = errorOf([&] { nn.step(1e-3); });
	EXPECT_NE(msg.find("nu_t = -0.001 m^2/s is negative"), std::string::npos) << msg;
	EXPECT_NE(msg.find("cell (4, 5, 0)"), std::string::npos) << msg;
}

// Impossible grids, BCs and parameters are errors that name the parameter, the value and the range.
TEST(Input, BadGridsAndParametersAreClearErrors)
{
	auto expectError = [](SolverDef d, const std::string& needle) {
		const std::string msg = errorOf([&] { Solver s(d); });
		EXPECT_NE(msg.find(needle), std::string::npos) << "expected '" << needle << "' in: " << msg;
	};
	SolverDef d = makeDef(3, 8, 1.0, BcType::Wall);
	SolverDef e = d;
	e.grid.nx = 1;
	expectError(e, "grid.nx = 1 is out of range: must be >= 2");
	e = d;
	e.grid.nz = 0;
	expectError(e, "grid.nz = 0 is out of range");
	e = d;
	e.grid.ly = -2.0;
	expectError(e, "grid.ly = -2 m is out of range: must be finite and > 0");
	e = d;
	e.grid.lx = std::nan("");
	expectError(e, "grid.lx = nan m");
	e = d;
	e.grid.dim = 4;
	expectError(e, "grid.dim = 4 is out of range: must be 2 or 3");
	e = d;
	e.grid.stretch.y() = 1.05;
	expectError(e, "grid.stretch.y = 1.05 is not supported");
	e = d;
	e.bc[0].type = BcType::Periodic;
	expectError(e, "periodic faces come in pairs");
	e = d;
	e.bc[0].type = BcType::Inflow;
	expectError(e, "an Inflow face needs an Outflow face");
	e = d;
	e.cfl = 2.0;
	expectError(e, "cfl = 2 is out of range: must be in (0, cfl_max = 1.73205]");
	e = d;
	e.nu = -1.0;
	expectError(e, "nu = -1 m^2/s is out of range");
	e = d;
	e.forcing_passes = 0;
	expectError(e, "forcing_passes = 0 is out of range: must be in [1, 5]");
	e.forcing_passes = 6;
	expectError(e, "forcing_passes = 6 is out of range: must be in [1, 5]");
	e = d;
	e.checkpoint_every = 10;
	expectError(e, "checkpoint_path is empty");
	e = d;
	e.frame.velocity_W.y() = std::nan("");
	expectError(e, "frame: velocity_W, acceleration_W and frame_position_W must be finite");
	// 2D ignores nz
	SolverDef two = makeDef(2, 8, 1.0, BcType::Wall);
	two.grid.nz = 0;
	EXPECT_NO_THROW(Solver s(two));

	// a fixed dt above the stability limit names dt, the limit and the Courant number
	SolverDef c = makeDef(2, 16, 1.0, BcType::Periodic);
	c.nu = 0.0;
	Solver s(c);
	s.u().fill(2.0);
	const std::string msg = errorOf([&] { s.step(0.1); });
	EXPECT_NE(msg.find("dt = 0.1 s is above the stability limit 0.0541266 s"), std::string::npos) << msg;
	EXPECT_NE(msg.find("Courant number = 3.2 (limit cfl_max = 1.73205)"), std::string::npos) << msg;
	EXPECT_NO_THROW(s.step(0.05));
	// at rest with nu = 0 the adaptive dt is undefined
	Solver rest(c);
	EXPECT_NE(errorOf([&] { rest.step(); }).find("adaptive dt is undefined"), std::string::npos);
}

// VTK output: a legacy STRUCTURED_POINTS file with the three arrays, complete size, atomically
// written; CSV and probe series round-trip.
TEST(Output, VtkAndProbes)
{
	SolverDef d = makeDef(3, 6, 1.0, BcType::Periodic);
	d.grid.nx = 5;
	Solver s(d);
	randomVelocity(s, 1u);
	s.projectInitial();
	const std::string path = tmpPath("out.vtk");
	s.writeVtk(path, true);
	std::ifstream in(path, std::ios::binary);
	const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
	EXPECT_EQ(text.rfind("# vtk DataFile Version 3.0", 0), 0u);
	EXPECT_NE(text.find("DIMENSIONS 5 6 6"), std::string::npos);
	EXPECT_NE(text.find("VECTORS velocity double"), std::string::npos);
	EXPECT_NE(text.find("SCALARS pressure double 1"), std::string::npos);
	EXPECT_NE(text.find("VECTORS vorticity double"), std::string::npos);
	// 7 doubles per cell of binary payload
	EXPECT_GT(text.size(), std::size_t(5 * 6 * 6 * 7 * 8));
	EXPECT_LT(text.size(), std::size_t(5 * 6 * 6 * 7 * 8 + 600));
	// first velocity value (big-endian) is the cell-centred u of cell (0, 0, 0)
	const std::size_t at = text.find("VECTORS velocity double\n") + 24;
	std::uint64_t bits = 0;
	for (int q = 0; q < 8; ++q)
		bits = (bits << 8) | std::uint8_t(text[at + q]);
	double u0;
	std::memcpy(&u0, &bits, 8);
	EXPECT_DOUBLE_EQ(u0, 0.5 * (s.u()(0, 0, 0) + s.u()(1, 0, 0)));
	std::remove(path.c_str());

	ProbeSeries probes({0.5, 0.5, 0.5, 0.1, 0.9, 0.3});
	probes.record(s);
	s.step();
	probes.record(s);
	EXPECT_EQ(probes.samples(), 2u);
	const double pt[3] = {0.1, 0.9, 0.3};
	double uvw[3];
	s.sampleVelocity(pt, uvw, 1);
	EXPECT_EQ(probes.values()[9], uvw[0]);
	const std::string csv = tmpPath("probes.csv");
	probes.writeCsv(csv);
	std::ifstream pin(csv);
	std::string header;
	std::getline(pin, header);
	EXPECT_EQ(header, "t,u_0,v_0,w_0,u_1,v_1,w_1");
	std::remove(csv.c_str());
}

// The threaded path (>= 32768 cells, 2 threads, threaded FFTW plan) is deterministic too: a
// restart matches the uninterrupted run bit for bit.
TEST(Checkpoint, RestartBitForBitThreaded)
{
	const std::string path = tmpPath("restart_mt.ckpt");
	auto make = [] {
		SolverDef d = makeDef(3, 32, 1.0, BcType::Periodic);
		d.bc[2].type = d.bc[3].type = BcType::Wall;
		d.bc[3].wall_velocity_W = {1.0, 0.0, 0.3};
		d.nu = 1e-3;
		d.threads = 2;
		d.fft_measure = false;  // (the MEASURE + wisdom path is covered by RestartBitForBit)
		auto s = std::make_unique<Solver>(d);
		randomVelocity(*s, 5u);
		s->projectInitial();
		s->setEddyViscosity([](const Solver& sv, const StageInfo&, Field& nut) {
			const Grid& g = sv.grid();
			for (int k = 0; k < g.nz; ++k)
				for (int j = 0; j < g.ny; ++j)
					for (int i = 0; i < g.nx; ++i)
						nut(i, j, k) = 2e-4 * std::fabs(sv.v()(i, j + 1, k) - sv.v()(i, j, k));
		});
		return s;
	};
	auto a = make();
	for (int n = 0; n < 6; ++n)
		a->step();
	auto b = make();
	for (int n = 0; n < 3; ++n)
		b->step();
	b->saveCheckpoint(path);
	auto c = make();
	c->loadCheckpoint(path);
	for (int n = 0; n < 3; ++n)
		c->step();
	EXPECT_TRUE(bitEqual(c->u(), a->u()));
	EXPECT_TRUE(bitEqual(c->v(), a->v()));
	EXPECT_TRUE(bitEqual(c->w(), a->w()));
	EXPECT_TRUE(bitEqual(c->p(), a->p()));
	EXPECT_EQ(c->time(), a->time());
	std::remove(path.c_str());
}

// Inflow and outflow on other axes and sides: a uniform stream entering through ZMax (towards -z)
// and leaving through ZMin, with a tangential inflow component and free slip / periodic sides,
// stays uniform to round-off (the outflow's convective update and mass correction see it too).
TEST(Outflow, UniformStreamAlongMinusZ)
{
	SolverDef d = makeDef(3, 8, 1.0, BcType::FreeSlip);
	d.grid.nz = 12;
	d.grid.lz = 1.5;
	d.nu = 1e-3;
	d.bc[0].type = d.bc[1].type = BcType::Periodic;
	d.bc[5].type = BcType::Inflow;
	d.bc[5].inflow_velocity_W = {0.3, 0.0, -1.2};
	d.bc[4].type = BcType::Outflow;
	Solver s(d);
	const Grid& g = s.grid();
	for (int k = -2; k < g.nz + 2; ++k)
		for (int j = -2; j < g.ny + 2; ++j)
			for (int i = -2; i < g.nx + 2; ++i)
			{
				s.u()(i, j, k) = 0.3;
				s.w()(i, j, k) = -1.2;
			}
	s.applyBoundaryConditions(0.0);
	for (int n = 0; n < 20; ++n)
		s.step();
	double e = 0.0;
	for (int k = 0; k <= g.nz; ++k)
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i < g.nx; ++i)
				e = std::max({e, std::fabs(s.u()(i, j, k < g.nz ? k : g.nz - 1) - 0.3), std::fabs(s.v()(i, j, k < g.nz ? k : 0)),
					std::fabs(s.w()(i, j, k) + 1.2)});
	EXPECT_LT(e, 1e-13);
	EXPECT_GT(s.time(), 0.1);
}
