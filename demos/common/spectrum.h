// windborne demos: one-sided power spectra of uniformly sampled records (Welch's method).
#ifndef WINDBORNE_DEMOS_SPECTRUM_H
#define WINDBORNE_DEMOS_SPECTRUM_H

#include <complex>
#include <vector>

namespace wb {

// In-place radix-2 FFT, X[k] = sum_j x[j] exp(-2 pi i j k / n); n a power of two.
void fftRadix2(std::vector<std::complex<double>>& a);

// One-sided spectrum S[k] [unit^2 / Hz] at frequency k / (m dt), k = 0 .. m/2, of x sampled every
// dt [s]: Hann-windowed segments of m samples (a power of two) overlapping by half, averaged;
// sum_k S[k] / (m dt) is the variance of x (to the window's leakage).
std::vector<double> welchSpectrum(const std::vector<double>& x, double dt, std::size_t m);

}  // namespace wb

#endif
