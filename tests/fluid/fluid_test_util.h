// Shared helpers of the fluid solver tests (f1).
#ifndef WINDBORNE_TESTS_FLUID_TEST_UTIL_H
#define WINDBORNE_TESTS_FLUID_TEST_UTIL_H

#include "windborne/fluid/solver.h"

#include <random>

namespace wb::fluid::test {

// every face of the box the same type (2D: only the first four are used)
inline std::array<BoundaryDef, 6> allFaces(BcType t)
{
	std::array<BoundaryDef, 6> bc{};
	for (auto& b : bc)
		b.type = t;
	return bc;
}

inline SolverDef makeDef(int dim, int n, double l, BcType t)
{
	SolverDef d;
	d.grid.dim = dim;
	d.grid.nx = d.grid.ny = d.grid.nz = n;
	d.grid.lx = d.grid.ly = d.grid.lz = l;
	d.bc = allFaces(t);
	d.threads = 2;
	d.fft_measure = false;
	return d;
}

// uniform random values in [-1, 1] on every interior face of u, v, w (fixed seed)
inline void randomVelocity(Solver& s, unsigned seed)
{
	std::mt19937_64 rng(seed);
	std::uniform_real_distribution<double> d(-1.0, 1.0);
	const Grid& g = s.grid();
	for (int k = 0; k < g.nz; ++k)
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i < g.nx; ++i)
			{
				s.u()(i, j, k) = d(rng);
				s.v()(i, j, k) = d(rng);
				if (g.dim == 3)
					s.w()(i, j, k) = d(rng);
			}
}

}  // namespace wb::fluid::test

#endif
