// Coarse version of the forced-rotation validation (demos/fluid_cases/forced_rotation.cpp,
// docs/validation/forced-rotation.md): a 2D flat plate (the infinite strip) spun about its span
// axis in a uniform stream, at L/10 with the solver's default numerics (central advection, no-slip
// sheet, no retraction). It pins that discretisation's cycle-mean moment: driving at omega* = 0.4,
// braking at 1.2. That is a regression figure of this coarse grid, not the strip's converged flow:
// with refinement the 2D moment at 1.2 turns positive (L/48: +0.033), as in a body-fitted OpenFOAM
// reference (+0.06 to +0.08; data/validation/forced-rotation/runs.md, "2D: the no-slip moment is not
// grid-converged"); the square plate's 3D moment changes sign between 0.4 and 1.2 on every grid
// (the 3D cases of fluid_cli_test.cpp).
#include "windborne/fluid/ibm.h"
#include "windborne/fluid/les.h"
#include "windborne/fluid/solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace wb::fluid;

namespace {

const double kPi = 3.14159265358979323846;

struct Means
{
	double cd = 0.0, cl = 0.0, cm = 0.0;
};

// cycle means of C_D, C_L, C_M (docs/models/static-coefficients.md conventions, wind +X, omega > 0 about +Z)
Means spin(double omegaStar, int n, double transientCycles, double cycles)
{
	const double L = 1.0, U = 1.0;
	SolverDef def;
	def.grid.dim = 2;
	def.grid.nx = 14 * n;
	def.grid.ny = 10 * n;
	def.grid.lx = 14.0;
	def.grid.ly = 10.0;
	def.grid.origin_F = {-4.0, -5.0, 0.0};
	for (auto& bc : def.bc)
		bc.type = BcType::FreeSlip;
	def.bc[0].type = BcType::Inflow;
	def.bc[0].inflow_velocity_W = {U, 0.0, 0.0};
	def.bc[1].type = BcType::Outflow;
	def.nu = U * L / 1e5;
	def.rho = 1.0;
	def.threads = 1;
	def.fft_measure = false;
	Solver s(def);
	LesDef les;  // Vreman
	attachLes(s, les);
	s.u().fill(U);
	s.applyBoundaryConditions();
	s.projectInitial();
	s.applyBoundaryConditions();
	ImmersedBoundary ibm = makeImmersedBoundary(s);
	BodyDef b;
	b.shape.size = Eigen::Vector3d(L, 0.0254, L);  // the seed's t/L, below one cell: one sheet
	b.state.w_WB = Eigen::Vector3d(0.0, 0.0, omegaStar * U / L);
	const int id = ibm.addBody(b);
	attachToSolver(s, ibm);
	const double T = 2.0 * kPi * L / (omegaStar * U);
	const double tA = transientCycles * T, tB = tA + cycles * T;
	Means m;
	double w = 0.0;
	while (s.time() < tB - 1e-12)
	{
		double dt = s.adaptiveDt();
		const double t0 = s.time();
		if (t0 < tA && t0 + dt > tA)
			dt = tA - t0;
		else if (t0 + dt > tB)
			dt = tB - t0;
		s.step(dt);
		if (s.time() > tA + 1e-12)
		{
			const BodyLoads& ld = ibm.loads(id);
			m.cd += ld.F_W.x() / 0.5 * dt;
			m.cl += ld.F_W.y() / 0.5 * dt;
			m.cm += ld.M_W.z() / 0.5 * dt;
			w += dt;
		}
	}
	m.cd /= w;
	m.cl /= w;
	m.cm /= w;
	return m;
}

}  // namespace

TEST(ForcedRotation, StripAtL10CentralNoSlipDrivesAtOmegaStar04AndBrakesAt12)
{
	const Means slow = spin(0.4, 10, 1.0, 1.0);
	const Means fast = spin(1.2, 10, 1.0, 2.0);
	std::printf("omega* 0.4: CD %.3f CL %.3f CM %.4f; omega* 1.2: CD %.3f CL %.3f CM %.4f\n", slow.cd, slow.cl,
	            slow.cm, fast.cd, fast.cl, fast.cm);
	EXPECT_GT(slow.cm, 0.0);
	EXPECT_LT(fast.cm, 0.0);
	// mean lift in the Magnus sense (docs/models/static-coefficients.md): downward for a counter-clockwise
	// spin in a wind along +X, clearly so above autorotation
	EXPECT_LT(fast.cl, -0.1);
	// drag of the order of the plate's broadside and edgewise average, both runs
	EXPECT_GT(slow.cd, 0.6);
	EXPECT_LT(slow.cd, 2.5);
	EXPECT_GT(fast.cd, 0.6);
	EXPECT_LT(fast.cd, 2.5);
}
