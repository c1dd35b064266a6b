// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Private: the exponential running RMS of a band-limited signal given by its
// spectrum, computed exactly (up to the circular wrap-around that the caller's
// zero padding makes negligible). Shared by running_rms_bandlimited and KB_F.
//
// x(t) band-limited to f_s/2 has x² band-limited to f_s: on the grid Δt/2 it
// is sampled without aliasing. So: spectrum -> x on the Δt/2 grid (zero
// padding of the spectrum, the Nyquist line split between ±f_N) -> square ->
// spectrum -> times 1/(1 + i2πfτ) (the running mean (1/τ)∫e^{−(t−ξ)/τ}·dξ)
// -> back, every other sample.
#include <algorithm>
#include <complex>
#include <cstddef>
#include <span>
#include <vector>

#include <railvib/analysis/fft.hpp>

namespace railvib::analysis::detail {

struct BandlimitedRms {
  std::vector<double> signal;  ///< x(t_i), i < n
  std::vector<double> rms;     ///< running RMS at t_i
};

/// X: the m1/2+1 bins of the r2c transform (length m1) of the zero-padded
/// record, already divided by m1 (so that c2r returns the samples).
[[nodiscard]] BandlimitedRms bandlimited_running_rms(std::span<const std::complex<double>> X, std::size_t m1, std::size_t n,
                                                     double dt_s, double tau_s);

/// Zero padding (samples) that keeps the wrap-around of a running mean of
/// time constant tau below e^{−40}, after a filter memory of `memory_s`.
[[nodiscard]] std::size_t running_mean_padding(double dt_s, double tau_s, double memory_s);

/// x into the transform's real buffer, zero-padded to its length, and the
/// forward transform (unscaled): the spectrum the callers weight in place.
inline std::span<std::complex<double>> padded_forward(RealFft& fft, std::span<const double> x) {
  auto buf = fft.real_buffer();
  std::copy(x.begin(), x.end(), buf.begin());
  std::fill(buf.begin() + static_cast<std::ptrdiff_t>(x.size()), buf.end(), 0.0);
  fft.forward();
  return fft.complex_buffer();
}

}  // namespace railvib::analysis::detail
