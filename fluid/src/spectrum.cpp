// windborne fluid: Welch spectra with FFTW's real-to-complex transform.
#include "windborne/fluid/spectrum.h"

#include "poisson.h"
#include "windborne/fluid/errors.h"

#include <fftw3.h>

#include <cmath>
#include <complex>
#include <string>

namespace wb::fluid {

std::vector<double> welchSpectrum(const std::vector<double>& x, double dt, std::size_t m)
{
	if (m < 2 || m % 2 != 0 || m > x.size())
		throw InputError("segment = " + std::to_string(m) + " samples is out of range: must be even and in [2, " +
		                 std::to_string(x.size()) + "]");
	if (!(dt > 0.0) || !std::isfinite(dt))
		throw InputError("dt = " + std::to_string(dt) + " s is out of range: must be > 0 s");
	constexpr double kPi = 3.14159265358979323846;
	std::vector<double> S(m / 2 + 1, 0.0), w(m), segment(m);
	std::vector<std::complex<double>> X(m / 2 + 1);
	double w2 = 0;
	for (std::size_t i = 0; i < m; ++i)
	{
		w[i] = 0.5 - 0.5 * std::cos(2 * kPi * double(i) / double(m));
		w2 += w[i] * w[i];
	}
	fftw_plan plan;
	{
		std::lock_guard<std::mutex> lock(planMutex());
		plan = fftw_plan_dft_r2c_1d(int(m), segment.data(), reinterpret_cast<fftw_complex*>(X.data()), FFTW_ESTIMATE);
	}
	int segments = 0;
	for (std::size_t s = 0; s + m <= x.size(); s += m / 2, ++segments)
	{
		for (std::size_t i = 0; i < m; ++i) segment[i] = w[i] * x[s + i];
		fftw_execute(plan);
		for (std::size_t k = 0; k <= m / 2; ++k)
			S[k] += ((k == 0 || k == m / 2) ? 1.0 : 2.0) * std::norm(X[k]) * dt / w2;
	}
	{
		std::lock_guard<std::mutex> lock(planMutex());
		fftw_destroy_plan(plan);
	}
	for (double& v : S) v /= segments;
	return S;
}

}  // namespace wb::fluid
