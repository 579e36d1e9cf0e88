// windborne fluid: one-sided power spectra of uniformly sampled records (Welch's method, on FFTW).
#ifndef WINDBORNE_FLUID_SPECTRUM_H
#define WINDBORNE_FLUID_SPECTRUM_H

#include <cstddef>
#include <vector>

namespace wb::fluid {

// One-sided spectrum S[k] [unit^2 / Hz] at frequency k / (m dt), k = 0 .. m/2, of x sampled every
// dt [s]: Hann-windowed segments of m samples (even, in [2, x.size()]) overlapping by half,
// averaged; sum_k S[k] / (m dt) is the variance of x (to the window's leakage). Throws
// wb::fluid::InputError for a bad m or dt.
std::vector<double> welchSpectrum(const std::vector<double>& x, double dt, std::size_t m);

}  // namespace wb::fluid

#endif
