// One-sided spectra (fluid/src/spectrum.cpp): Welch's spectrum of a sine at its frequency with the
// sine's variance, white noise flat at its variance, bad segment lengths refused.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "windborne/fluid/errors.h"
#include "windborne/fluid/spectrum.h"

#include <random>

namespace wb::fluid {
namespace {

constexpr double kPi = 3.14159265358979323846;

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
	EXPECT_THROW(welchSpectrum(x, dt, 101), InputError);
	EXPECT_THROW(welchSpectrum(x, dt, 2 * n), InputError);
}

// unit-variance white noise sampled every dt: S = 2 sigma^2 dt at every inner frequency
TEST(Spectrum, WhiteNoiseIsFlatAtTwiceItsVarianceTimesDt)
{
	const double dt = 0.02;
	const std::size_t m = 128, n = 400 * m;
	std::mt19937_64 gen(7);
	std::vector<double> x(n);
	for (auto& v : x)
	{
		// uniform on [-sqrt 3, sqrt 3]: variance 1 (own transform: std distributions are implementation-defined)
		v = (double(gen() >> 11) * 0x1.0p-53 * 2.0 - 1.0) * std::sqrt(3.0);
	}
	const std::vector<double> S = welchSpectrum(x, dt, m);
	double mean = 0;
	for (std::size_t k = 1; k < m / 2; ++k) mean += S[k];
	mean /= double(m / 2 - 1);
	EXPECT_NEAR(mean, 2.0 * dt, 0.02 * 2.0 * dt);
	EXPECT_THROW(welchSpectrum(x, 0.0, m), InputError);
}

}  // namespace
}  // namespace wb::fluid
