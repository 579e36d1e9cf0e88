// windborne fluid (private): exact FFT solve of the 2nd-order discrete Poisson equation on the
// cell centres of a uniform grid; each axis periodic (R2HC/HC2R) or Neumann (REDFT10/REDFT01).
#ifndef WINDBORNE_FLUID_SRC_POISSON_H
#define WINDBORNE_FLUID_SRC_POISSON_H

#include <string>
#include <vector>

namespace wb::fluid {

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
	double* buffer() { return m_buf; }
	void solve();
	std::size_t size() const { return m_size; }

	static std::string exportWisdom();
	static void importWisdom(const std::string& wisdom);

private:
	int m_dim;
	int m_n[3];
	std::size_t m_size;
	double* m_buf = nullptr;
	void* m_cbuf = nullptr;  // complex spectrum (all-periodic case: r2c/c2r, faster than R2HC)
	bool m_allPeriodic = false;
	void* m_fwd = nullptr;
	void* m_bwd = nullptr;
	std::vector<double> m_lam[3];  // eigenvalues per axis (1/m^2)
	double m_norm = 1.0;
	bool m_parallel = true;
};

}  // namespace wb::fluid

#endif
