// The eddy-viscosity hook and the variable-viscosity stress form div(2 (nu + nu_t) S(u))
// (fluid/src/stepping.cpp, VarNu kernels).
#include "fluid_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace wb::fluid;
using namespace wb::fluid::test;

// A constant nu_t through the hook gives the same flow as nu + nu_t without it: for a
// divergence-free MAC field the transpose-gradient part of the stress form is the gradient of
// the (round-off) divergence, so the two kernels agree to round-off.
TEST(EddyViscosityHook, ConstantNuTMatchesLaplacian)
{
	SolverDef d = makeDef(3, 12, 1.0, BcType::Periodic);
	d.bc[2].type = d.bc[3].type = BcType::Wall;  // walls in y: the wall stress path too
	d.nu = 0.01;
	Solver a(d);
	d.nu = 0.014;
	Solver b(d);
	a.setEddyViscosity([](const Solver& s, const StageInfo&, Field& nut) {
		const Grid& g = s.grid();
		for (int k = 0; k < g.nz; ++k)
			for (int j = 0; j < g.ny; ++j)
				for (int i = 0; i < g.nx; ++i)
					nut(i, j, k) = 0.004;
	});
	randomVelocity(a, 9u);
	randomVelocity(b, 9u);
	a.projectInitial();
	b.projectInitial();
	for (int n = 0; n < 10; ++n)
		b.step(a.step());
	double diff = 0.0;
	for (std::size_t q = 0; q < a.u().size(); ++q)
		diff = std::max({diff, std::fabs(a.u().raw()[q] - b.u().raw()[q]), std::fabs(a.v().raw()[q] - b.v().raw()[q]),
			std::fabs(a.w().raw()[q] - b.w().raw()[q])});
	EXPECT_LT(diff, 1e-11);
	EXPECT_GT(a.maxSpeed(), 0.1);
	// the hook's nu_t enters the viscous dt limit: (0.01 + 0.004) sum 1/h^2 * dt <= 0.3
	EXPECT_LE(a.lastDt() * 0.014 * 3.0 * 144.0, 0.3 + 1e-12);
}

// With a random nu_t >= 0 (periodic box) the stress form conserves momentum exactly and only
// removes kinetic energy: nu = 0 and inviscid central advection conserve energy, so the energy
// drop over one small step is the (positive) subgrid dissipation.
TEST(EddyViscosityHook, RandomNuTConservesMomentumAndDissipates)
{
	SolverDef d = makeDef(3, 10, 1.0, BcType::Periodic);
	d.nu = 0.0;
	Solver s(d);
	std::mt19937_64 rng(4);
	std::uniform_real_distribution<double> r(0.0, 0.01);
	std::vector<double> nutValues(1000);
	for (double& x : nutValues)
		x = r(rng);
	int calls = 0;
	s.setEddyViscosity([&](const Solver& sv, const StageInfo& st, Field& nut) {
		EXPECT_EQ(st.stage, calls % 3);
		++calls;
		const Grid& g = sv.grid();
		for (int k = 0; k < g.nz; ++k)
			for (int j = 0; j < g.ny; ++j)
				for (int i = 0; i < g.nx; ++i)
					nut(i, j, k) = nutValues[std::size_t(i + 10 * (j + 10 * k))];
	});
	randomVelocity(s, 21u);
	s.projectInitial();
	auto momentum = [&](const Field& f) {
		double m = 0.0;
		for (int k = 0; k < 10; ++k)
			for (int j = 0; j < 10; ++j)
				for (int i = 0; i < 10; ++i)
					m += f(i, j, k);
		return m;
	};
	const double mu0 = momentum(s.u()), mv0 = momentum(s.v()), mw0 = momentum(s.w());
	const double e0 = s.kineticEnergy();
	s.step(1e-4);
	EXPECT_EQ(calls, 3);
	EXPECT_NEAR(momentum(s.u()), mu0, 1e-12);
	EXPECT_NEAR(momentum(s.v()), mv0, 1e-12);
	EXPECT_NEAR(momentum(s.w()), mw0, 1e-12);
	// energy drop ~ dt * <2 nu_t S:S> = O(1e-4 * 0.005 * 100) = 5e-5; advection error O(dt^3)
	const double drop = e0 - s.kineticEnergy();
	EXPECT_GT(drop, 1e-6);
	EXPECT_LT(drop, 1e-3);
}
