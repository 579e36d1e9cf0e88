#include "spectrum.h"

#include <cmath>

#include "windborne/errors.h"

namespace wb {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

void fftRadix2(std::vector<std::complex<double>>& a)
{
	const std::size_t n = a.size();
	// bit-reversal permutation, then butterflies
	for (std::size_t i = 1, j = 0; i < n; ++i)
	{
		std::size_t bit = n >> 1;
		for (; j & bit; bit >>= 1) j ^= bit;
		j ^= bit;
		if (i < j) std::swap(a[i], a[j]);
	}
	for (std::size_t len = 2; len <= n; len <<= 1)
	{
		const std::complex<double> w(std::cos(-2 * kPi / double(len)), std::sin(-2 * kPi / double(len)));
		for (std::size_t i = 0; i < n; i += len)
		{
			std::complex<double> wk(1, 0);
			for (std::size_t k = 0; k < len / 2; ++k, wk *= w)
			{
				const std::complex<double> u = a[i + k], v = a[i + k + len / 2] * wk;
				a[i + k] = u + v;
				a[i + k + len / 2] = u - v;
			}
		}
	}
}

std::vector<double> welchSpectrum(const std::vector<double>& x, double dt, std::size_t m)
{
	if (m < 2 || (m & (m - 1)) != 0 || m > x.size())
		throw InputError("segment = " + std::to_string(m) + " samples is out of range: must be a power of two in [2, " +
		                 std::to_string(x.size()) + "]");
	std::vector<double> S(m / 2 + 1, 0.0), w(m);
	double w2 = 0;
	for (std::size_t i = 0; i < m; ++i)
	{
		w[i] = 0.5 - 0.5 * std::cos(2 * kPi * double(i) / double(m));
		w2 += w[i] * w[i];
	}
	int segments = 0;
	std::vector<std::complex<double>> a(m);
	for (std::size_t s = 0; s + m <= x.size(); s += m / 2, ++segments)
	{
		for (std::size_t i = 0; i < m; ++i) a[i] = w[i] * x[s + i];
		fftRadix2(a);
		for (std::size_t k = 0; k <= m / 2; ++k)
			S[k] += ((k == 0 || k == m / 2) ? 1.0 : 2.0) * std::norm(a[k]) * dt / w2;
	}
	for (double& v : S) v /= segments;
	return S;
}

}  // namespace wb
