// windborne fluid (private): exact solve of the 2nd-order discrete Poisson equation on the cell
// centres of a uniform grid, each axis periodic or Neumann. All periodic: one r2c/c2r FFT. Else
// (CaNS's method): the highest Neumann axis is kept, the others are diagonalised by FFTs (R2HC/HC2R
// periodic, REDFT10/REDFT01 Neumann), and each line along the kept axis is a tridiagonal system
// solved by Gaussian elimination with precomputed pivots.
#ifndef WINDBORNE_FLUID_SRC_POISSON_H
#define WINDBORNE_FLUID_SRC_POISSON_H

#include <mutex>
#include <string>
#include <vector>

namespace wb::fluid {

// FFTW's planner is not thread-safe: every plan in the library is made and destroyed under this lock.
std::mutex& planMutex();

// An FFTW plan pair (forward, backward) on one real buffer and, for the r2c/c2r transforms, a
// complex spectrum. Owns all four; they are made and destroyed under the one planner lock.
struct FftPlans
{
	FftPlans() = default;
	~FftPlans();
	FftPlans(const FftPlans&) = delete;
	FftPlans& operator=(const FftPlans&) = delete;
	void forward() const;
	void backward() const;

	double* buf = nullptr;
	void* cbuf = nullptr;  // fftw_complex*, only for r2c/c2r
	void* fwd = nullptr;   // fftw_plan
	void* bwd = nullptr;
};

class Poisson
{
public:
	// n[3] cells (n[2] = 1 in 2D), h[3] spacing (m), periodic[3]; threads for FFTW
	Poisson(int dim, const int n[3], const double h[3], const bool periodic[3], int threads, bool measure,
		bool parallel = true);
	~Poisson();
	Poisson(const Poisson&) = delete;
	Poisson& operator=(const Poisson&) = delete;

	// packed buffer of n[0] * n[1] * n[2] values, x fastest. solve() replaces the right-hand side b
	// by the zero-mean solution phi of L phi = b (L the discrete Laplacian; the mean of b, i.e. the
	// zero mode, is discarded).
	double* buffer() { return m_plans.buf; }
	void solve();
	std::size_t size() const { return m_size; }

	static std::string exportWisdom();
	static void importWisdom(const std::string& wisdom);

private:
	void solveLines();  // the tridiagonal systems along the kept axis, in place on the spectrum

	int m_dim;
	int m_n[3];
	std::size_t m_size;
	FftPlans m_plans;  // all-periodic case: r2c/c2r with a complex spectrum (faster than R2HC)
	bool m_allPeriodic = false;
	std::vector<double> m_lam[3];  // eigenvalues per axis (1/m^2); 0 for the kept axis
	double m_norm = 1.0;
	bool m_parallel = true;
	// kept (tridiagonal) axis t and the two others a1, a2 (a1 the smaller stride); strides
	int m_t = 2, m_a1 = 0, m_a2 = 1;
	std::ptrdiff_t m_stride[3] = {1, 1, 1};
	double m_offDiag = 0.0;        // 1/h_t^2 (1/m^2)
	std::vector<double> m_pivot;   // inverse pivots of the elimination, one per value (m^2)
};

}  // namespace wb::fluid

namespace wb::fluid {

// Exact FFT solve of (1 - c L) x = b for one velocity component: L the 2nd-order Laplacian on the
// component's unknown nodes, with per-axis boundary kinds (homogeneous; inhomogeneous boundary
// values are moved into b by the caller).
class Helmholtz
{
public:
	enum class Kind
	{
		Periodic,        // DFT (R2HC)
		FaceDirichlet,   // nodes on faces 1..n-1, both ends Dirichlet (DST-I)
		CellDD,          // cell-centred, Dirichlet at both faces (DST-II)
		CellNN,          // cell-centred, Neumann at both faces (DCT-II)
		CellDN,          // Dirichlet at the min face, Neumann at the max face (DST-IV)
		CellND,          // Neumann at the min face, Dirichlet at the max face (DCT-IV)
	};
	// n[a] cells along each axis, kinds per axis; m[a] (the unknown count) is n - 1 for
	// FaceDirichlet, else n
	Helmholtz(int dim, const int n[3], const double h[3], const Kind kinds[3], int threads, bool measure, bool parallel);
	~Helmholtz();
	Helmholtz(const Helmholtz&) = delete;
	Helmholtz& operator=(const Helmholtz&) = delete;
	double* buffer() { return m_plans.buf; }
	int m(int a) const { return m_m[a]; }
	void solve(double c);  // in place on buffer()

private:
	int m_dim;
	int m_m[3];
	std::size_t m_size;
	FftPlans m_plans;
	std::vector<double> m_lam[3];
	double m_norm = 1.0;
	bool m_parallel = true;
};

}  // namespace wb::fluid

#endif
