// Tests of the immersed boundaries inside the flow solver (fluid/src/ibm.cpp with solver.h):
// momentum balance, no-slip after the multidirect iterations and the projection, Galilean
// invariance in the body-following frame, symmetry, checkpoint restart, and coarse versions of
// the cylinder and forced-rotation validation cases (docs/validation/).
#include "windborne/fluid/ibm.h"
#include "windborne/fluid/solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace wb::fluid;

namespace {

const double kPi = 3.14159265358979323846;

double totalMomentum(const Solver& s, int c)
{
	const Grid& g = s.grid();
	const Field& f = c == 0 ? s.u() : (c == 1 ? s.v() : s.w());
	double sum = 0.0;
	for (int k = 0; k < g.nz; ++k)
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i < g.nx; ++i)
				sum += f(i, j, k);
	return sum * (g.dim == 2 ? g.dx * g.dy : g.cellVolume());
}

SolverDef tunnel2d(int nx, int ny, double lx, double ly, double x0, double U, double nu)
{
	SolverDef def;
	def.grid.dim = 2;
	def.grid.nx = nx;
	def.grid.ny = ny;
	def.grid.lx = lx;
	def.grid.ly = ly;
	def.grid.origin_F = {x0, -0.5 * ly, 0.0};
	for (auto& bc : def.bc)
		bc.type = BcType::FreeSlip;
	def.bc[0].type = BcType::Inflow;
	def.bc[0].inflow_velocity_W = {U, 0.0, 0.0};
	def.bc[1].type = BcType::Outflow;
	def.nu = nu;
	def.rho = 1.0;
	def.threads = 1;
	def.fft_measure = false;
	return def;
}

void uniformStart(Solver& s, double U)
{
	s.u().fill(U);
	s.v().fill(0.0);
	s.w().fill(0.0);
	s.applyBoundaryConditions();
	s.projectInitial();
	s.applyBoundaryConditions();
}

BodyDef circle(double radius, double x, double y, double retraction = 0.0)
{
	BodyDef b;
	b.shape.kind = ShapeKind::Circle;
	b.shape.radius = radius;
	b.shape.retraction = retraction;
	b.state.p_GB = Eigen::Vector3d(x, y, 0.0);
	return b;
}

// mean of the upward zero-crossing spacing of x - mean(x) for t >= t0
double period(const std::vector<double>& t, const std::vector<double>& x, double t0, int& crossings)
{
	double m = 0.0;
	int n = 0;
	for (std::size_t i = 0; i < t.size(); ++i)
		if (t[i] >= t0)
		{
			m += x[i];
			++n;
		}
	m /= n;
	std::vector<double> up;
	for (std::size_t i = 1; i < t.size(); ++i)
		if (t[i - 1] >= t0 && x[i - 1] < m && x[i] >= m)
			up.push_back(t[i - 1] + (t[i] - t[i - 1]) * (m - x[i - 1]) / (x[i] - x[i - 1]));
	crossings = int(up.size());
	return up.size() >= 2 ? (up.back() - up.front()) / double(up.size() - 1) : std::nan("");
}

}  // namespace

// In a fully periodic box the fluid momentum changes only through the forcing, so the reported
// force must equal minus the momentum change rate of the fluid, step by step, to round-off
// (Uhlmann 2005 Eq. 32 with a static body: no internal-fluid term). Also with three
// forcing-projection passes per stage: every pass's impulse is counted, once.
class PeriodicMomentumBalance : public ::testing::TestWithParam<int>
{
};

TEST_P(PeriodicMomentumBalance, IsExact)
{
	SolverDef def;
	def.forcing_passes = GetParam();
	def.grid.dim = 2;
	def.grid.nx = 64;
	def.grid.ny = 48;
	def.grid.lx = 4.0;
	def.grid.ly = 3.0;
	for (auto& bc : def.bc)
		bc.type = BcType::Periodic;
	def.nu = 0.02;
	def.rho = 1.3;
	def.threads = 1;
	def.fft_measure = false;
	Solver s(def);
	uniformStart(s, 1.0);
	ImmersedBoundary ibm = makeImmersedBoundary(s);
	BodyDef b = circle(0.4, 1.3, 1.6);
	const int id = ibm.addBody(b);
	attachToSolver(s, ibm);
	double meanDrag = 0.0;
	for (int n = 0; n < 20; ++n)
	{
		const double mx = totalMomentum(s, 0), my = totalMomentum(s, 1);
		const double dt = s.step();
		const Eigen::Vector3d F = ibm.loads(id).F_W;
		const double dMx = def.rho * (totalMomentum(s, 0) - mx) / dt;
		const double dMy = def.rho * (totalMomentum(s, 1) - my) / dt;
		EXPECT_NEAR(F.x(), -dMx, 1e-9 * std::fabs(F.x()) + 1e-12) << "step " << n;
		EXPECT_NEAR(F.y(), -dMy, 1e-9 * std::fabs(F.x()) + 1e-12) << "step " << n;
		if (n >= 10)
			meanDrag += F.x() / 10.0;
	}
	// after the impulsive start (which sloshes momentum for a few steps) the drag is positive
	EXPECT_GT(meanDrag, 0.5);
}

INSTANTIATE_TEST_SUITE_P(IbmSolver, PeriodicMomentumBalance, ::testing::Values(1, 3));

// no-slip at the markers: the multidirect iterations (Breugem 2012) leave a small residual, which
// shrinks with the number of iterations; the projection then changes it only a little
// (incremental pressure in the predictor, docs/fluid-design.md section 7)
TEST(IbmSolver, NoSlipResidualAfterIterationsAndProjection)
{
	double slipIter[2] = {0.0, 0.0}, slipProj[2] = {0.0, 0.0};
	const int iters[2] = {1, 3};
	for (int q = 0; q < 2; ++q)
	{
		Solver s(tunnel2d(96, 64, 12.0, 8.0, -3.0, 1.0, 0.01));
		uniformStart(s, 1.0);
		IbmParams p;
		p.iterations = iters[q];
		ImmersedBoundary ibm = makeImmersedBoundary(s, p);
		const int id = ibm.addBody(circle(0.5, 0.0, 0.0));
		attachToSolver(s, ibm);
		for (int n = 0; n < 60; ++n)
			s.step();
		slipIter[q] = ibm.loads(id).slipAfter;
		slipProj[q] = projectedSlip(s, ibm, id);
	}
	// relative to U = 1 m/s
	EXPECT_LT(slipIter[1], 0.03);
	EXPECT_LT(slipProj[1], 0.05);
	EXPECT_LT(slipIter[1], 0.7 * slipIter[0]);
	std::printf("slip after forcing: Ns=1 %.4g, Ns=3 %.4g; after projection: %.4g, %.4g\n", slipIter[0], slipIter[1],
	            slipProj[0], slipProj[1]);
}

// forcing-projection passes (SolverDef::forcing_passes): re-forcing the projected field brings it
// closer to no-slip at the markers. A zero-thickness plate at 45 deg (the case where the
// projection's pressure jump across the sheet undoes most of the forcing) and the circle; the
// drag changes by much less than the slip does (the loads converge with the passes)
TEST(IbmSolver, ForcingPassesReduceTheProjectedSlip)
{
	for (const bool sheet : {true, false})
	{
		double slip[2] = {0.0, 0.0}, drag[2] = {0.0, 0.0};
		const int passes[2] = {1, 3};
		for (int q = 0; q < 2; ++q)
		{
			SolverDef def = tunnel2d(96, 64, 12.0, 8.0, -3.0, 1.0, 0.01);
			def.forcing_passes = passes[q];
			Solver s(def);
			uniformStart(s, 1.0);
			ImmersedBoundary ibm = makeImmersedBoundary(s);
			BodyDef b = circle(0.5, 0.0, 0.0);
			if (sheet)
			{
				b.shape.kind = ShapeKind::Plate;
				b.shape.size = Eigen::Vector3d(1.0, 0.0, 1.0);
				b.state.R_WB = Eigen::AngleAxisd(0.25 * 3.14159265358979323846, Eigen::Vector3d::UnitZ()).toRotationMatrix();
			}
			const int id = ibm.addBody(b);
			attachToSolver(s, ibm);
			for (int n = 0; n < 60; ++n)
				s.step();
			slip[q] = projectedSlip(s, ibm, id);
			drag[q] = ibm.loads(id).F_W.x();
		}
		std::printf("%s: projected slip %.4g (1 pass), %.4g (3 passes); drag %.4g, %.4g\n", sheet ? "plate" : "circle",
		            slip[0], slip[1], drag[0], drag[1]);
		EXPECT_LT(slip[1], 0.5 * slip[0]) << (sheet ? "plate" : "circle");  // measured 0.23 and 0.41
		EXPECT_NEAR(drag[1], drag[0], 0.05 * std::fabs(drag[0])) << (sheet ? "plate" : "circle");  // 1.3 %, 0.8 %
	}
}

// Galilean check in the body-following frame (the solver's acceptance item 7): a body at rest in a wind U
// and the same body moving at -U through still air, followed by the frame, give the same loads
TEST(IbmSolver, GalileanBodyFollowingFrame)
{
	auto run = [](bool moving)
	{
		SolverDef def = tunnel2d(96, 64, 12.0, 8.0, -3.0, moving ? 0.0 : 1.0, 0.01);
		if (moving)
			def.frame.velocity_W = {-1.0, 0.0, 0.0};
		Solver s(def);
		uniformStart(s, 1.0);  // relative velocity U in both runs
		ImmersedBoundary ibm = makeImmersedBoundary(s);
		BodyDef b = circle(0.5, 0.0, 0.0);
		b.state.v_WB = Eigen::Vector3d(moving ? -1.0 : 0.0, 0.0, 0.0);
		const int id = ibm.addBody(b);
		attachToSolver(s, ibm);
		std::vector<double> f;
		for (int n = 0; n < 40; ++n)
		{
			s.step(0.02);
			f.push_back(ibm.loads(id).F_W.x());
			f.push_back(ibm.loads(id).F_W.y());
		}
		EXPECT_NEAR(ibm.state(id).p_GB.norm(), 0.0, 1e-12);  // the frame follows the body
		return f;
	};
	const std::vector<double> a = run(false), b = run(true);
	ASSERT_EQ(a.size(), b.size());
	for (std::size_t i = 0; i < a.size(); ++i)
		EXPECT_NEAR(a[i], b[i], 1e-10 * std::fabs(a[i & ~std::size_t(1)]) + 1e-13) << "sample " << i;
}

// a body moving at -U through still air in a fixed periodic box versus the same body at rest in
// a wind U: Galilean invariance of the continuous problem; the discrete IBM differs only through
// the moving marker positions relative to the grid (grid-locking), so the drag histories agree
// within a few per cent after the start-up (D/dx = 16, 0.8 D of travel)
TEST(IbmSolver, MovingBodyInStillAirMatchesStaticBodyInWind)
{
	auto run = [](bool moving, std::vector<double>& drag)
	{
		SolverDef def;
		def.grid.dim = 2;
		def.grid.nx = 96;
		def.grid.ny = 64;
		def.grid.lx = 6.0;
		def.grid.ly = 4.0;
		for (auto& bc : def.bc)
			bc.type = BcType::Periodic;
		def.nu = 0.01;
		def.rho = 1.0;
		def.threads = 1;
		def.fft_measure = false;
		Solver s(def);
		uniformStart(s, moving ? 0.0 : 1.0);
		ImmersedBoundary ibm = makeImmersedBoundary(s);
		BodyDef b = circle(0.5, 3.0, 2.0);
		b.state.v_WB = Eigen::Vector3d(moving ? -1.0 : 0.0, 0.0, 0.0);
		const int id = ibm.addBody(b);
		attachToSolver(s, ibm);
		for (int n = 0; n < 40; ++n)
		{
			s.step(0.02);
			drag.push_back(ibm.loads(id).F_W.x());
		}
		return ibm.state(id).p_GB.x();
	};
	std::vector<double> a, b;
	run(false, a);
	const double xEnd = run(true, b);
	EXPECT_NEAR(xEnd, 3.0 - 0.8, 1e-12);
	double sa = 0.0, sb = 0.0;
	for (std::size_t i = 20; i < a.size(); ++i)
	{
		sa += a[i];
		sb += b[i];
		// measured: the moving body's drag oscillates by +-3 % as markers cross grid lines
		EXPECT_NEAR(b[i], a[i], 0.08 * std::fabs(a[i])) << "step " << i;
	}
	EXPECT_GT(sa, 0.0);
	// measured 1.027 (2.7 % higher for the moving body at D/dx = 16)
	EXPECT_NEAR(sb / sa, 1.0, 0.05);
	std::printf("moving/static mean drag ratio %.5f\n", sb / sa);
}

// a plate normal to the flow and a sphere in a 3D tunnel: drag along the wind, no lift, side
// force or torque at zero incidence (symmetry), Cd of the right size after a short start
TEST(IbmSolver, SymmetricBodiesHaveNoLift)
{
	for (ShapeKind kind : {ShapeKind::Plate, ShapeKind::Sphere})
	{
		SolverDef def;
		def.grid.dim = 3;
		def.grid.nx = 40;
		def.grid.ny = 24;
		def.grid.nz = 24;
		def.grid.lx = 5.0;
		def.grid.ly = 3.0;
		def.grid.lz = 3.0;
		def.grid.origin_F = {-2.0, -1.5, -1.5};
		for (auto& bc : def.bc)
			bc.type = BcType::FreeSlip;
		def.bc[0].type = BcType::Inflow;
		def.bc[0].inflow_velocity_W = {1.0, 0.0, 0.0};
		def.bc[1].type = BcType::Outflow;
		def.nu = 0.01;
		def.rho = 1.2;
		def.threads = 1;
		def.fft_measure = false;
		Solver s(def);
		uniformStart(s, 1.0);
		ImmersedBoundary ibm = makeImmersedBoundary(s);
		BodyDef b;
		b.shape.kind = kind;
		b.shape.size = Eigen::Vector3d(1.0, 0.0, 1.0);
		b.shape.radius = 0.5;
		// plate normal (body y) along the wind; the markers sit symmetrically about y = 0, z = 0
		if (kind == ShapeKind::Plate)
			b.state.R_WB = Eigen::AngleAxisd(-0.5 * kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
		const int id = ibm.addBody(b);
		attachToSolver(s, ibm);
		for (int n = 0; n < 20; ++n)
			s.step(0.05);
		const BodyLoads& L = ibm.loads(id);
		const double q = 0.5 * def.rho;
		const double cd = L.F_W.x() / (q * (kind == ShapeKind::Plate ? 1.0 : kPi * 0.25));
		EXPECT_GT(cd, 0.5);
		EXPECT_LT(cd, 4.0);
		// the plate's markers and the grid are mirror symmetric about y = 0 and z = 0: round-off;
		// the sphere's golden-angle lattice is not exactly symmetric: measured 1.4e-4
		const double tol = kind == ShapeKind::Plate ? 1e-12 : 1e-3;
		EXPECT_LT(std::fabs(L.F_W.y()), tol * L.F_W.x());
		EXPECT_LT(std::fabs(L.F_W.z()), tol * L.F_W.x());
		EXPECT_LT(L.M_W.norm(), tol * L.F_W.x());
		std::printf("%s: cd %.4f after t = 1, F %.3e %.3e %.3e M %.3e %.3e %.3e\n", kind == ShapeKind::Plate ? "plate" : "sphere", cd,
		            L.F_W.x(), L.F_W.y(), L.F_W.z(), L.M_W.x(), L.M_W.y(), L.M_W.z());
	}
}

// a restarted run with a spinning body matches the uninterrupted run bit for bit
TEST(IbmSolver, CheckpointRestartIsBitForBit)
{
	const std::string path = ::testing::TempDir() + "ibm_restart.ckpt";
	auto make = [](Solver& s, ImmersedBoundary& ibm)
	{
		BodyDef b;
		b.shape.size = Eigen::Vector3d(1.0, 0.0, 1.0);
		b.state.w_WB = Eigen::Vector3d(0.0, 0.0, 0.8);
		const int id = ibm.addBody(b);
		attachToSolver(s, ibm);
		return id;
	};
	const SolverDef def = tunnel2d(80, 48, 10.0, 6.0, -3.0, 1.0, 1e-3);
	Solver a(def);
	uniformStart(a, 1.0);
	ImmersedBoundary ia = makeImmersedBoundary(a);
	const int id = make(a, ia);
	for (int n = 0; n < 10; ++n)
		a.step();
	a.saveCheckpoint(path);
	for (int n = 0; n < 10; ++n)
		a.step();

	Solver b(def);
	ImmersedBoundary ib = makeImmersedBoundary(b);
	make(b, ib);
	b.loadCheckpoint(path);
	for (int n = 0; n < 10; ++n)
		b.step();
	EXPECT_EQ(a.time(), b.time());
	EXPECT_EQ(ia.loads(id).F_W, ib.loads(id).F_W);
	EXPECT_EQ(ia.loads(id).M_W, ib.loads(id).M_W);
	EXPECT_EQ(ia.state(id).R_WB, ib.state(id).R_WB);
	EXPECT_EQ(a.u().raw(), b.u().raw());
	std::remove(path.c_str());
}

// coarse cylinder at Re 100 (D/dx = 10, 16 x 12 D box, 6 % blockage): vortex shedding with a
// Strouhal number and mean drag near the unconfined references St 0.164-0.167 and Cd 1.33-1.35
// (Park, Kwon & Choi 1998; Williamson 1996). Loose bounds for the coarse grid; the full-resolution numbers are
// in docs/validation/cylinder.md.
TEST(IbmSolver, CoarseCylinderShedsAtTheRightStrouhalNumber)
{
	const int n = 10;
	Solver s(tunnel2d(16 * n, 12 * n, 16.0, 12.0, -5.0, 1.0, 0.01));
	uniformStart(s, 1.0);
	ImmersedBoundary ibm = makeImmersedBoundary(s);
	BodyDef b = circle(0.5, 0.0, 0.0, 0.3 / n);
	b.state.w_WB = Eigen::Vector3d(0.0, 0.0, 1.0);  // spin for t < 5 to trigger the shedding
	const int id = ibm.addBody(b);
	attachToSolver(s, ibm);
	std::vector<double> t, cd, cl;
	bool spinning = true;
	while (s.time() < 90.0)
	{
		if (spinning && s.time() > 5.0)
		{
			RigidState st = ibm.state(id);
			st.w_WB.setZero();
			ibm.updateBody(id, st);
			spinning = false;
		}
		s.step();
		t.push_back(s.time());
		cd.push_back(2.0 * ibm.loads(id).F_W.x());
		cl.push_back(2.0 * ibm.loads(id).F_W.y());
	}
	int crossings = 0;
	const double T = period(t, cl, 50.0, crossings);
	double m = 0.0, w = 0.0, mx = -1e9, mn = 1e9;
	for (std::size_t i = 1; i < t.size(); ++i)
		if (t[i] >= 50.0)
		{
			m += cd[i] * (t[i] - t[i - 1]);
			w += t[i] - t[i - 1];
			mx = std::max(mx, cl[i]);
			mn = std::min(mn, cl[i]);
		}
	const double st = 1.0 / T, cdMean = m / w, clAmp = 0.5 * (mx - mn);
	std::printf("coarse cylinder: St %.4f, Cd %.4f, Cl amplitude %.4f, %d crossings\n", st, cdMean, clAmp, crossings);
	EXPECT_GE(crossings, 4);
	EXPECT_NEAR(st, 0.165, 0.02);
	EXPECT_GT(cdMean, 1.2);
	EXPECT_LT(cdMean, 1.65);
	EXPECT_GT(clAmp, 0.15);
	EXPECT_LT(clAmp, 0.6);
}

// a static obstacle (a 2D building, a Box standing on the no-slip ground) uses the same
// mechanism: markers on the ground face are allowed, the kernel nodes outside the box are skipped,
// and the building takes a positive drag of the bluff-body size after the start
TEST(IbmSolver, BuildingOnTheGroundTakesDrag)
{
	SolverDef def = tunnel2d(96, 48, 12.0, 6.0, -4.0, 1.0, 0.01);
	def.grid.origin_F = {-4.0, 0.0, 0.0};
	def.bc[2].type = BcType::Wall;  // the ground, y = 0
	Solver s(def);
	uniformStart(s, 1.0);
	ImmersedBoundary ibm = makeImmersedBoundary(s);
	BodyDef b;
	b.name = "building";
	b.shape.kind = ShapeKind::Box;
	b.shape.size = Eigen::Vector3d(1.0, 1.0, 1.0);
	b.state.p_GB = Eigen::Vector3d(0.0, 0.5, 0.0);  // bottom face on the ground
	const int id = ibm.addBody(b);
	attachToSolver(s, ibm);
	double cd = 0.0;
	for (int n = 0; n < 60; ++n)
	{
		s.step(0.02);
		if (n >= 40)
			cd += 2.0 * ibm.loads(id).F_W.x() / 20.0;
	}
	EXPECT_TRUE(std::isfinite(cd));
	EXPECT_GT(cd, 0.5);
	EXPECT_LT(cd, 4.0);
	EXPECT_LT(projectedSlip(s, ibm, id), 0.1);
	std::printf("building: Cd %.3f, slip %.4f\n", cd, projectedSlip(s, ibm, id));
}
