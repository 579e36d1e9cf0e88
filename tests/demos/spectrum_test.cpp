// One-sided spectra (demos/common/spectrum.cpp): the FFT against the direct sum, Welch's spectrum
// of a sine at its frequency with the sine's variance, bad segment lengths refused.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "spectrum.h"
#include "windborne/errors.h"

namespace wb {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Spectrum, FftMatchesDirectSum)
{
	const std::size_t n = 64;
	std::vector<std::complex<double>> a(n);
	for (std::size_t j = 0; j < n; ++j) a[j] = {std::sin(0.3 * j) + 0.1 * j, std::cos(1.7 * j)};
	const std::vector<std::complex<double>> x = a;
	fftRadix2(a);
	for (std::size_t k = 0; k < n; ++k)
	{
		std::complex<double> s(0, 0);
		for (std::size_t j = 0; j < n; ++j) s += x[j] * std::polar(1.0, -2 * kPi * double(j * k) / double(n));
		EXPECT_LT(std::abs(a[k] - s), 1e-10) << k;
	}
}

// a sine of amplitude A at a bin frequency: the spectrum integrates to A^2 / 2 and peaks there
TEST(Spectrum, WelchOfSineIntegratesToItsVarianceAtItsFrequency)
{
	const double dt = 0.01, A = 3.0;
	const std::size_t m = 256, n = 16 * m;
	const double f0 = 20.0 / (m * dt);  // bin 20
	std::vector<double> x(n);
	for (std::size_t i = 0; i < n; ++i) x[i] = A * std::sin(2 * kPi * f0 * i * dt);
	const std::vector<double> S = welchSpectrum(x, dt, m);
	ASSERT_EQ(S.size(), m / 2 + 1);
	double total = 0;
	std::size_t peak = 0;
	for (std::size_t k = 0; k < S.size(); ++k)
	{
		total += S[k] / (m * dt);
		if (S[k] > S[peak]) peak = k;
	}
	EXPECT_NEAR(total, A * A / 2, 1e-9 * A * A);
	EXPECT_EQ(peak, 20u);
	EXPECT_THROW(welchSpectrum(x, dt, 100), InputError);
	EXPECT_THROW(welchSpectrum(x, dt, 2 * n), InputError);
}

}  // namespace
}  // namespace wb
