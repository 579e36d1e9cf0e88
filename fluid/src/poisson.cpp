// windborne fluid: FFT Poisson solver (the route of CaNS, Costa 2018), and the
// FFT Helmholtz solve of the implicit viscosity.
#include "poisson.h"
#include "row_kernel.h"

#include "windborne/fluid/errors.h"

#include <fftw3.h>
#include <omp.h>

#include <cmath>
#include <cstdlib>
#include <mutex>

namespace wb::fluid {

std::mutex& planMutex()
{
	static std::mutex m;
	return m;
}

namespace {

void initThreads()
{
	static bool done = false;
	if (!done)
	{
		fftw_make_planner_thread_safe();
		if (fftw_init_threads() == 0)
			throw SolverError("fftw_init_threads failed");
		done = true;
	}
}

using Kind = Helmholtz::Kind;

// eigenvalues (1/m^2) of the 1D second difference on the m unknowns of an axis of n cells of
// width h with boundary kind k, in the order of the transform's coefficients
void axisEigenvalues(Kind k, int n, int m, double h, std::vector<double>& lam)
{
	const double pi = 3.14159265358979323846;
	lam.resize(m);
	for (int l = 0; l < m; ++l)
	{
		double th = 0.0;
		switch (k)
		{
		// R2HC: index l holds frequency l (l <= n/2) or n - l (imaginary parts)
		case Kind::Periodic: th = pi * (l <= n / 2 ? l : n - l) / n; break;
		case Kind::FaceDirichlet: th = pi * (l + 1) / (2.0 * n); break;
		case Kind::CellDD: th = pi * (l + 1) / (2.0 * n); break;
		case Kind::CellNN: th = pi * l / (2.0 * n); break;
		case Kind::CellDN:
		case Kind::CellND: th = pi * (2 * l + 1) / (4.0 * n); break;
		}
		const double s = std::sin(th);
		lam[l] = -4.0 * s * s / (h * h);
	}
}

// the factor by which a forward and backward transform of kind k over n cells scale the data
double axisNorm(Kind k, int n)
{
	return k == Kind::Periodic ? double(n) : 2.0 * n;
}

// the FFTW r2r kinds (forward f, backward b) that diagonalise the second difference of kind k
void transformKinds(Kind k, fftw_r2r_kind& f, fftw_r2r_kind& b)
{
	switch (k)
	{
	case Kind::Periodic: f = FFTW_R2HC; b = FFTW_HC2R; break;
	case Kind::FaceDirichlet: f = FFTW_RODFT00; b = FFTW_RODFT00; break;
	case Kind::CellDD: f = FFTW_RODFT10; b = FFTW_RODFT01; break;
	case Kind::CellNN: f = FFTW_REDFT10; b = FFTW_REDFT01; break;
	case Kind::CellDN: f = FFTW_RODFT11; b = FFTW_RODFT11; break;
	case Kind::CellND: f = FFTW_REDFT11; b = FFTW_REDFT11; break;
	}
}

// Under the planner lock: allocates p.buf (size reals) and, if complexSize > 0, p.cbuf
// (complexSize complex values), then make(flags) sets p.fwd and p.bwd; throws SolverError naming
// `what` if FFTW gives no plan. The buffer is zeroed after planning (FFTW_MEASURE overwrites it).
template <class Make>
void makePlans(FftPlans& p, std::size_t size, std::size_t complexSize, int threads, bool measure, const char* what,
	Make make)
{
	std::lock_guard<std::mutex> lock(planMutex());
	initThreads();
	p.buf = static_cast<double*>(fftw_malloc(sizeof(double) * size));
	if (complexSize > 0)
		p.cbuf = fftw_malloc(sizeof(fftw_complex) * complexSize);
	fftw_plan_with_nthreads(threads);
	make(measure ? FFTW_MEASURE : FFTW_ESTIMATE);
	if (!p.fwd || !p.bwd)
		throw SolverError(std::string("FFTW could not plan the ") + what + " transforms");
	for (std::size_t q = 0; q < size; ++q)
		p.buf[q] = 0.0;
}

}  // namespace

FftPlans::~FftPlans()
{
	std::lock_guard<std::mutex> lock(planMutex());
	if (fwd)
		fftw_destroy_plan(static_cast<fftw_plan>(fwd));
	if (bwd)
		fftw_destroy_plan(static_cast<fftw_plan>(bwd));
	if (buf)
		fftw_free(buf);
	if (cbuf)
		fftw_free(cbuf);
}

void FftPlans::forward() const
{
	fftw_execute(static_cast<fftw_plan>(fwd));
}

void FftPlans::backward() const
{
	fftw_execute(static_cast<fftw_plan>(bwd));
}

Poisson::Poisson(int dim, const int n[3], const double h[3], const bool periodic[3], int threads, bool measure,
	bool parallel)
	: m_dim(dim), m_parallel(parallel)
{
	for (int a = 0; a < 3; ++a)
		m_n[a] = n[a];
	m_size = std::size_t(n[0]) * n[1] * n[2];
	m_stride[0] = 1;
	m_stride[1] = n[0];
	m_stride[2] = std::ptrdiff_t(n[0]) * n[1];
	m_allPeriodic = periodic[0] && periodic[1] && (dim == 2 || periodic[2]);
	FftPlans& p = m_plans;
	if (m_allPeriodic)
	{
		// a real-to-complex DFT; FFTW's arrays are row-major (slowest axis first) and the last (x)
		// dimension holds nx/2 + 1 frequencies
		int dims[3];
		for (int a = 0; a < dim; ++a)
		{
			axisEigenvalues(Kind::Periodic, n[a], n[a], h[a], m_lam[a]);
			dims[dim - 1 - a] = n[a];
		}
		if (dim == 2)
			m_lam[2].assign(1, 0.0);
		const std::size_t nc = m_size / std::size_t(n[0]) * std::size_t(n[0] / 2 + 1);
		makePlans(p, m_size, nc, threads, measure, "Poisson", [&](unsigned flags)
		{
			p.fwd = fftw_plan_dft_r2c(dim, dims, p.buf, static_cast<fftw_complex*>(p.cbuf), flags);
			p.bwd = fftw_plan_dft_c2r(dim, dims, static_cast<fftw_complex*>(p.cbuf), p.buf, flags);
		});
		m_norm = double(m_size);
		return;
	}
	// the highest Neumann axis is kept; the other axes of the grid are transformed, each line along
	// the kept axis being one transform of the batch
	m_t = !periodic[dim - 1] ? dim - 1 : (!periodic[1] ? 1 : 0);
	m_a1 = m_t == 0 ? 1 : 0;
	m_a2 = m_t == 2 ? 1 : 2;
	m_norm = 1.0;
	fftw_iodim dims[2], lines[1];
	fftw_r2r_kind kf[2], kb[2];
	int rank = 0;
	for (int a = dim - 1; a >= 0; --a)  // slowest first
	{
		if (a == m_t)
		{
			m_lam[a].assign(n[a], 0.0);
			continue;
		}
		const Kind k = periodic[a] ? Kind::Periodic : Kind::CellNN;
		axisEigenvalues(k, n[a], n[a], h[a], m_lam[a]);
		m_norm *= axisNorm(k, n[a]);
		dims[rank] = {n[a], int(m_stride[a]), int(m_stride[a])};
		transformKinds(k, kf[rank], kb[rank]);
		++rank;
	}
	if (dim == 2)
		m_lam[2].assign(1, 0.0);
	lines[0] = {n[m_t], int(m_stride[m_t]), int(m_stride[m_t])};
	makePlans(p, m_size, 0, threads, measure, "Poisson", [&](unsigned flags)
	{
		p.fwd = fftw_plan_guru_r2r(rank, dims, 1, lines, p.buf, p.buf, kf, flags);
		p.bwd = fftw_plan_guru_r2r(rank, dims, 1, lines, p.buf, p.buf, kb, flags);
	});
	// Gaussian elimination of each line: A phi_{l-1} + (lam - 2 A) phi_l + A phi_{l+1} = b_l with
	// A = 1/h_t^2, lam the eigenvalue of the transformed axes, and the Neumann ends
	// phi_{-1} = phi_0, phi_n = phi_{n-1}; the pivots d_l = diag_l - A^2 / d_{l-1} are stored inverted.
	// The line of the zero mode (lam = 0) is singular: its last pivot is taken as infinite, which
	// fixes phi_{n-1} = 0; solveLines then removes the line's mean.
	const int nt = n[m_t];
	const double A = 1.0 / (h[m_t] * h[m_t]);
	m_offDiag = A;
	m_pivot.assign(m_size, 0.0);
	for (int c2 = 0; c2 < n[m_a2]; ++c2)
		for (int c1 = 0; c1 < n[m_a1]; ++c1)
		{
			const double lam = m_lam[m_a1][c1] + m_lam[m_a2][c2];
			const std::ptrdiff_t base = c1 * m_stride[m_a1] + c2 * m_stride[m_a2];
			double inv = 0.0;
			for (int l = 0; l < nt; ++l)
			{
				const double diag = lam - (l == 0 || l == nt - 1 ? 1.0 : 2.0) * A;
				const double piv = l == 0 ? diag : diag - A * A * inv;
				inv = lam == 0.0 && l == nt - 1 ? 0.0 : 1.0 / piv;
				m_pivot[base + l * m_stride[m_t]] = inv;
			}
		}
}

Poisson::~Poisson() = default;

void Poisson::solveLines()
{
	const int nt = m_n[m_t], n1 = m_n[m_a1], n2 = m_n[m_a2];
	const std::ptrdiff_t st = m_stride[m_t], s1 = m_stride[m_a1], s2 = m_stride[m_a2];
	const double A = m_offDiag, scale = 1.0 / m_norm;
	double* b = m_plans.buf;
	const double* m = m_pivot.data();
	// the zero mode: its line's mean (the mean of the right-hand side) is discarded
	double mean = 0.0;
	for (int l = 0; l < nt; ++l)
		mean += b[l * st];
	mean /= nt;
	for (int l = 0; l < nt; ++l)
		b[l * st] -= mean;
	// forward elimination and back substitution, the lines of one c2 at a time (c1 innermost)
#pragma omp parallel for schedule(static) if (m_parallel)
	for (int c2 = 0; c2 < n2; ++c2)
	{
		double* B = b + c2 * s2;
		const double* M = m + c2 * s2;
		for (int c1 = 0; c1 < n1; ++c1)
			B[c1 * s1] *= scale * M[c1 * s1];
		for (int l = 1; l < nt; ++l)
		{
			double* cur = B + l * st;
			const double* prev = cur - st;
			const double* ml = M + l * st;
WB_OMP_SIMD()
			for (int c1 = 0; c1 < n1; ++c1)
				cur[c1 * s1] = (cur[c1 * s1] * scale - A * prev[c1 * s1]) * ml[c1 * s1];
		}
		for (int l = nt - 2; l >= 0; --l)
		{
			double* cur = B + l * st;
			const double* next = cur + st;
			const double* ml = M + l * st;
WB_OMP_SIMD()
			for (int c1 = 0; c1 < n1; ++c1)
				cur[c1 * s1] -= A * ml[c1 * s1] * next[c1 * s1];
		}
	}
	// the zero mode's solution is defined up to a constant: zero mean
	mean = 0.0;
	for (int l = 0; l < nt; ++l)
		mean += b[l * st];
	mean /= nt;
	for (int l = 0; l < nt; ++l)
		b[l * st] -= mean;
}

void Poisson::solve()
{
	m_plans.forward();
	if (!m_allPeriodic)
	{
		solveLines();
		m_plans.backward();
		return;
	}
	const int nx = m_n[0], ny = m_n[1], nz = m_n[2];
	const double* lx = m_lam[0].data();
	const double* ly = m_lam[1].data();
	const double* lz = m_lam[2].data();
	const double inv = 1.0 / m_norm;
	// complex layout (nz, ny, nx/2 + 1); frequency of index j along y/z is min(j, n - j), the same
	// map as the eigenvalue tables
	const int ncx = nx / 2 + 1;
	fftw_complex* c = static_cast<fftw_complex*>(m_plans.cbuf);
#pragma omp parallel for collapse(2) schedule(static) if (m_parallel)
	for (int k = 0; k < nz; ++k)
		for (int j = 0; j < ny; ++j)
		{
			fftw_complex* row = c + (std::size_t(k) * ny + j) * ncx;
			const double lyz = ly[j] + lz[k];
			for (int i = 0; i < ncx; ++i)
			{
				const double lam = lx[i] + lyz;
				const double f = lam != 0.0 ? inv / lam : 0.0;
				row[i][0] *= f;
				row[i][1] *= f;
			}
		}
	m_plans.backward();
}

std::string Poisson::exportWisdom()
{
	std::lock_guard<std::mutex> lock(planMutex());
	char* w = fftw_export_wisdom_to_string();
	std::string s = w ? w : "";
	std::free(w);
	return s;
}

void Poisson::importWisdom(const std::string& wisdom)
{
	if (wisdom.empty())
		return;
	std::lock_guard<std::mutex> lock(planMutex());
	fftw_import_wisdom_from_string(wisdom.c_str());
}

}  // namespace wb::fluid

namespace wb::fluid {

Helmholtz::Helmholtz(int dim, const int n[3], const double h[3], const Kind kinds[3], int threads, bool measure,
	bool parallel)
	: m_dim(dim), m_parallel(parallel)
{
	m_norm = 1.0;
	m_m[0] = m_m[1] = m_m[2] = 1;
	int dims[3];
	fftw_r2r_kind kf[3], kb[3];
	for (int a = 0; a < 3; ++a)
	{
		if (a >= dim)
		{
			m_lam[a].assign(1, 0.0);
			continue;
		}
		const Kind k = kinds[a];
		const int m = k == Kind::FaceDirichlet ? n[a] - 1 : n[a];
		m_m[a] = m;
		axisEigenvalues(k, n[a], m, h[a], m_lam[a]);
		m_norm *= axisNorm(k, n[a]);
		const int r = dim - 1 - a;
		dims[r] = m;
		transformKinds(k, kf[r], kb[r]);
	}
	m_size = std::size_t(m_m[0]) * m_m[1] * m_m[2];
	FftPlans& p = m_plans;
	makePlans(p, m_size, 0, threads, measure, "Helmholtz", [&](unsigned flags)
	{
		p.fwd = fftw_plan_r2r(dim, dims, p.buf, p.buf, kf, flags);
		p.bwd = fftw_plan_r2r(dim, dims, p.buf, p.buf, kb, flags);
	});
}

Helmholtz::~Helmholtz() = default;

void Helmholtz::solve(double c)
{
	m_plans.forward();
	const int mx = m_m[0], my = m_m[1], mz = m_m[2];
	const double* lx = m_lam[0].data();
	const double* ly = m_lam[1].data();
	const double* lz = m_lam[2].data();
	const double inv = 1.0 / m_norm;
	double* b = m_plans.buf;
#pragma omp parallel for collapse(2) schedule(static) if (m_parallel)
	for (int k = 0; k < mz; ++k)
		for (int j = 0; j < my; ++j)
		{
			double* row = b + (std::size_t(k) * my + j) * mx;
			const double lyz = ly[j] + lz[k];
			for (int i = 0; i < mx; ++i)
				row[i] *= inv / (1.0 - c * (lx[i] + lyz));
		}
	m_plans.backward();
}

}  // namespace wb::fluid
