// windborne fluid: the RK3 predictor kernel (predictor.h; docs/fluid-design.md sections 3-4).
//
// Every momentum component is a sum of flux differences through the six faces of its control
// volume: R = -sum_d (F+ - F-)_d / h_d with the advective flux a f and the viscous flux tau. The
// - face of an unknown is the + face of its neighbour below, so each flux is computed once: along
// x in a row loop of its own, along y and z kept from the row and the plane below (each thread
// walks one contiguous block of rows in order and computes a - face itself only at the start of
// its block, of a plane, or of the unknowns). Both ways evaluate the same expression, so the result
// does not depend on the thread count. The cell loops are branch-free and vectorise.
#include "predictor.h"

#include "row_kernel.h"

#include <omp.h>

namespace wb::fluid {

void PredictorScratch::resize(int nx, int ny, bool threeD)
{
	ax.assign(std::size_t(nx) + 1, 0.0);
	tx.assign(std::size_t(nx) + 1, 0.0);
	const std::size_t plane = threeD ? std::size_t(nx) * ny : 0;
	for (int c = 0; c < 3; ++c)
	{
		ay[c].assign(nx, 0.0);
		ty[c].assign(nx, 0.0);
		az[c].assign(plane, 0.0);
		tz[c].assign(plane, 0.0);
	}
}

namespace {

// Face value of the advected quantity between c0 and p1 (m1, p2 the next cells out), advecting
// velocity a. Central: the midpoint. Quick: QUICK (Leonard 1979) from the upwind side, bounded
// by the two neighbours (a median limiter: no new extrema). Both upwind candidates and a select.
// This and the two flux functions are always inlined, so that every row loop vectorises.
template <bool Quick>
[[gnu::always_inline]] inline double face(double a, double m1, double c0, double p1, double p2)
{
	if (!Quick)
		return 0.5 * (c0 + p1);
	const double qp = 0.75 * c0 + 0.375 * p1 - 0.125 * m1;
	const double qm = 0.75 * p1 + 0.375 * c0 - 0.125 * p2;
	const double q = a >= 0.0 ? qp : qm;
	const double lo = c0 < p1 ? c0 : p1;
	const double hi = c0 < p1 ? p1 : c0;
	return q < lo ? lo : (q > hi ? hi : q);
}

// Advective flux a f of component Q through the + face, along stride sd, of its unknown i (sq: the
// stride of Q's own axis). Self (sd = sq): a is the mean of the two unknowns; otherwise the
// component D along sd averaged onto the face.
template <bool Self, bool Quick>
[[gnu::always_inline]] inline double advFlux(const double* Q, const double* D, std::ptrdiff_t i, std::ptrdiff_t sd,
	std::ptrdiff_t sq)
{
	const double a = Self ? 0.5 * (Q[i] + Q[i + sd]) : 0.5 * (D[i + sd] + D[i + sd - sq]);
	return a * face<Quick>(a, Q[i - sd], Q[i], Q[i + sd], Q[i + 2 * sd]);
}

// Viscous flux through the same face (idd = 1/h along sd, idq along Q's axis). Self: the normal
// stress 2 (nu + nu_t) dQ/dd at the cell centre; otherwise the shear stress (nu + nu_t) (dQ/dd +
// dD/dq) with nu_t averaged from the four cells around the edge.
template <bool Self>
[[gnu::always_inline]] inline double viscFlux(const double* Q, const double* D, const double* N, std::ptrdiff_t i,
	std::ptrdiff_t sd, std::ptrdiff_t sq, double nu, double idd, double idq)
{
	if (Self)
		return 2.0 * (nu + N[i]) * (Q[i + sd] - Q[i]) * idd;
	const double ne = nu + 0.25 * (N[i] + N[i - sq] + N[i + sd] + N[i + sd - sq]);
	return ne * ((Q[i + sd] - Q[i]) * idd + (D[i + sd] - D[i + sd - sq]) * idq);
}

// One row of component C (0 u, 1 v, 2 w): R and S at its unknowns. F: the row pointers of u, v,
// w; haveS / haveB: the - face fluxes along y / z are in the scratch rows (from the row / plane
// below), else they are computed here. Lap: lap(u) is needed (nu lap(u), or the explicit half of
// the implicit viscosity). One version per instruction set (row_kernel.h).
template <int C, bool First, bool VarNu, bool Lap, bool Force, bool ThreeD, bool Quick>
WB_FLUID_ROW_KERNEL void componentRow(const PredictorArgs& A, const double* const F[3], std::ptrdiff_t row,
	int j, PredictorScratch& W, bool haveS, bool haveB)
{
	const std::ptrdiff_t sy = A.sy, sz = ThreeD ? A.sz : 0;
	const std::ptrdiff_t sq = C == 0 ? 1 : (C == 1 ? sy : sz);
	const double idx = A.idx, idy = A.idy, idz = A.idz, nu = A.nu;
	const double idq = C == 0 ? idx : (C == 1 ? idy : idz);
	const double idx2 = idx * idx, idy2 = idy * idy, idz2 = idz * idz;
	const double dt = A.dt, gm = A.gamma, rh = A.rho, adt = A.adt, cn = A.cn;
	const double dV = C == 0 ? A.dVx : (C == 1 ? A.dVy : A.dVz);
	const int nx = A.nx, i0 = C == 0 ? A.iu0 : 0;
	const double* Q = F[C];
	const double* Du = F[0];
	const double* Dv = F[1];
	const double* Dw = F[2];
	const double* P = A.P + row;
	const double* N = A.N + row;
	const double* Qp = (C == 0 ? A.Qu : (C == 1 ? A.Qv : A.Qw)) + row;
	const double* Fc = Force ? (C == 0 ? A.Fx : (C == 1 ? A.Fy : A.Fz)) + row : nullptr;
	double* R = (C == 0 ? A.Ru : (C == 1 ? A.Rv : A.Rw)) + row;
	double* S = (C == 0 ? A.Su : (C == 1 ? A.Sv : A.Sw)) + row;
	double* ax = W.ax.data() + 1;  // index -1 is the - face of unknown 0
	double* tx = W.tx.data() + 1;
	double* ay = W.ay[C].data();
	double* ty = W.ty[C].data();
	double* az = ThreeD ? W.az[C].data() + std::size_t(j) * nx : nullptr;
	double* tz = ThreeD ? W.tz[C].data() + std::size_t(j) * nx : nullptr;
	// x: the + faces of unknowns i0 - 1 .. nx - 1
WB_OMP_SIMD()
	for (int i = i0 - 1; i < nx; ++i)
	{
		ax[i] = advFlux<C == 0, Quick>(Q, Du, i, 1, sq);
		if (VarNu)
			tx[i] = viscFlux<C == 0>(Q, Du, N, i, 1, sq, nu, idx, idq);
	}
	// y and z: the - faces where the row or plane below was not this thread's
	if (!haveS)
	{
WB_OMP_SIMD()
		for (int i = i0; i < nx; ++i)
		{
			ay[i] = advFlux<C == 1, Quick>(Q, Dv, i - sy, sy, sq);
			if (VarNu)
				ty[i] = viscFlux<C == 1>(Q, Dv, N, i - sy, sy, sq, nu, idy, idq);
		}
	}
	if (ThreeD && !haveB)
	{
WB_OMP_SIMD()
		for (int i = i0; i < nx; ++i)
		{
			az[i] = advFlux<C == 2, Quick>(Q, Dw, i - sz, sz, sq);
			if (VarNu)
				tz[i] = viscFlux<C == 2>(Q, Dw, N, i - sz, sz, sq, nu, idz, idq);
		}
	}
	// the unknowns: the + faces along y and z replace the - faces in the scratch rows
WB_OMP_SIMD()
	for (int i = i0; i < nx; ++i)
	{
		const double aN = advFlux<C == 1, Quick>(Q, Dv, i, sy, sq);
		double adv = (ax[i] - ax[i - 1]) * idx + (aN - ay[i]) * idy;
		ay[i] = aN;
		if (ThreeD)
		{
			const double aT = advFlux<C == 2, Quick>(Q, Dw, i, sz, sq);
			adv += (aT - az[i]) * idz;
			az[i] = aT;
		}
		double lap = 0.0;
		if (Lap)
		{
			lap = (Q[i + 1] - 2.0 * Q[i] + Q[i - 1]) * idx2 + (Q[i + sy] - 2.0 * Q[i] + Q[i - sy]) * idy2;
			if (ThreeD)
				lap += (Q[i + sz] - 2.0 * Q[i] + Q[i - sz]) * idz2;
		}
		double visc;
		if (!VarNu)
			visc = nu * lap;
		else
		{
			const double tN = viscFlux<C == 1>(Q, Dv, N, i, sy, sq, nu, idy, idq);
			visc = (tx[i] - tx[i - 1]) * idx + (tN - ty[i]) * idy;
			ty[i] = tN;
			if (ThreeD)
			{
				const double tT = viscFlux<C == 2>(Q, Dw, N, i, sz, sq, nu, idz, idq);
				visc += (tT - tz[i]) * idz;
				tz[i] = tT;
			}
		}
		const double r = visc - adv;
		R[i] = r;
		double s = Q[i] + dt * (First ? gm * r : gm * r + rh * Qp[i]) - adt * (P[i] - P[i - sq]) * idq - dV;
		if (Lap)
			s += cn * lap;
		if (Force)
			s += adt * Fc[i];
		S[i] = s;
	}
}

template <bool First, bool VarNu, bool Lap, bool Force, bool ThreeD, bool Quick>
void predictor(const PredictorArgs& A)
{
	const long long ny = A.ny, rows = ny * A.nz;
#pragma omp parallel if (A.par)
	{
		// one contiguous block of rows (k, j), j fastest, per thread, walked in order
		const int nt = omp_get_num_threads(), t = omp_get_thread_num();
		const long long r0 = rows * t / nt, r1 = rows * (t + 1) / nt;
		PredictorScratch& W = (*A.scratch)[t];
		for (long long r = r0; r < r1; ++r)
		{
			const int j = int(r % ny), k = int(r / ny);
			const std::ptrdiff_t row = A.origin + j * A.sy + k * A.sz;
			const double* F[3] = {A.U + row, A.V + row, A.W + row};
			const bool rowBelow = r > r0 && j > 0;  // row (j - 1, k) was this thread's
			const bool planeBelow = r - ny >= r0;   // row (j, k - 1) was this thread's
			componentRow<0, First, VarNu, Lap, Force, ThreeD, Quick>(A, F, row, j, W, rowBelow, planeBelow);
			if (j >= A.jv0)
				componentRow<1, First, VarNu, Lap, Force, ThreeD, Quick>(A, F, row, j, W, rowBelow && j > A.jv0, planeBelow);
			if (ThreeD && k >= A.kw0)
				componentRow<2, First, VarNu, Lap, Force, ThreeD, Quick>(A, F, row, j, W, rowBelow, planeBelow && k > A.kw0);
		}
	}
}

template <bool First, bool VarNu, bool Lap, bool Force>
void predictorDim(const PredictorArgs& A)
{
	if (A.dim == 3)
		A.quick ? predictor<First, VarNu, Lap, Force, true, true>(A) : predictor<First, VarNu, Lap, Force, true, false>(A);
	else
		A.quick ? predictor<First, VarNu, Lap, Force, false, true>(A) : predictor<First, VarNu, Lap, Force, false, false>(A);
}

template <bool First, bool VarNu, bool Lap>
void predictorForce(const PredictorArgs& A)
{
	if (A.force)
		predictorDim<First, VarNu, Lap, true>(A);
	else
		predictorDim<First, VarNu, Lap, false>(A);
}

// lap(u) is needed for nu lap(u) (constant nu) and for the explicit half of the implicit viscosity
template <bool First>
void predictorVisc(const PredictorArgs& A)
{
	if (!A.varNu)
		predictorForce<First, false, true>(A);
	else if (A.cn != 0.0)
		predictorForce<First, true, true>(A);
	else
		predictorForce<First, true, false>(A);
}

}  // namespace

void runPredictor(const PredictorArgs& A)
{
	// one scratch per thread of the team, sized on the first call
	const std::size_t team = A.par ? std::size_t(omp_get_max_threads()) : 1;
	std::vector<PredictorScratch>& scratch = *A.scratch;
	if (scratch.size() < team)
	{
		scratch.resize(team);
		for (PredictorScratch& s : scratch)
			s.resize(A.nx, A.ny, A.dim == 3);
	}
	if (A.first)
		predictorVisc<true>(A);
	else
		predictorVisc<false>(A);
}

}  // namespace wb::fluid
