// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/analysis/din4150.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <railvib/core/error.hpp>
#include <railvib/analysis/fft.hpp>
#include <railvib/analysis/metrics.hpp>

#include "bandlimited.hpp"

namespace railvib::analysis {

namespace {
// H at x = f/f0: ix/(1 + ix) = (x² + ix)/(1 + x²), without a complex division.
std::complex<double> kb_response_normalised(double x) {
  const double d = 1.0 / (1.0 + x * x);
  return {x * x * d, x * d};
}

// v zero-padded to the transform's length, transformed and multiplied by
// H(k·r_per_bin)/M (FFTW's unscaled round trip folded into the same pass).
std::span<std::complex<double>> kb_weighted_spectrum(RealFft& fft, std::span<const double> v, double r_per_bin) {
  auto X = detail::padded_forward(fft, v);
  const double inv_m = 1.0 / static_cast<double>(fft.size());
  for (std::size_t k = 0; k < X.size(); ++k) X[k] *= kb_response_normalised(static_cast<double>(k) * r_per_bin) * inv_m;
  return X;
}
}  // namespace

std::complex<double> kb_weighting_response(double f_hz) { return kb_response_normalised(f_hz / kKbCornerHz); }

double kb_weighting_magnitude(double f_hz) {
  if (f_hz == 0) return 0;
  const double r = kKbCornerHz / f_hz;
  return 1.0 / std::sqrt(1.0 + r * r);
}

std::vector<double> kb_weighted(std::span<const double> v_mm_s, double dt_s) {
  if (v_mm_s.size() < 2) throw InputError("", "KB weighting: need at least 2 samples");
  if (!(dt_s > 0)) throw InputError("", "KB weighting: time step must be > 0");
  const std::size_t n = v_mm_s.size();
  const auto pad = std::max<std::size_t>(4096, static_cast<std::size_t>(std::ceil(2.0 / dt_s)));
  RealFft fft(next_fast_size(n + pad));
  const double df = 1.0 / (static_cast<double>(fft.size()) * dt_s);
  kb_weighted_spectrum(fft, v_mm_s, df / kKbCornerHz);
  fft.inverse();
  auto buf = fft.real_buffer();
  return {buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n)};
}

KbResult din4150_kb(std::span<const double> v_mm_s, double dt_s, const KbOptions& options) {
  if (v_mm_s.size() < 2) throw InputError("", "KB: need at least 2 samples");
  if (!(dt_s > 0)) throw InputError("", "KB: time step must be > 0");
  if (!(options.tau_s > 0)) throw InputError("", "KB: time constant must be > 0");
  if (!(options.cycle_s > 0)) throw InputError("", "KB: cycle length must be > 0");
  if (!(options.threshold >= 0)) throw InputError("", "KB: threshold must be >= 0");
  const std::size_t n = v_mm_s.size();
  // Padding: the weighting's memory (2 s) then the running mean's (40τ).
  RealFft fft(next_fast_size(n + detail::running_mean_padding(dt_s, options.tau_s, 2.0)));
  const std::size_t m = fft.size();
  auto X = kb_weighted_spectrum(fft, v_mm_s, 1.0 / (static_cast<double>(m) * dt_s * kKbCornerHz));
  auto bl = detail::bandlimited_running_rms(X, m, n, dt_s, options.tau_s);
  KbResult r;
  r.kb = std::move(bl.signal);
  r.kb_f = std::move(bl.rms);
  const auto it = std::max_element(r.kb_f.begin(), r.kb_f.end());
  r.kb_fmax = *it;
  r.kb_fmax_time_s = static_cast<double>(it - r.kb_f.begin()) * dt_s;

  // Samples per cycle, an integer when the cycle is a whole number of steps
  // (the usual case) so that rounding of i·Δt cannot move a sample across.
  const double spc = options.cycle_s / dt_s;
  const double spc_round = std::round(spc);
  const bool whole = std::abs(spc - spc_round) <= 1e-9 * spc && spc_round >= 1;
  auto cycle_of = [&](std::size_t i) {
    return whole ? i / static_cast<std::size_t>(spc_round)
                 : static_cast<std::size_t>(std::floor(static_cast<double>(i) / spc));
  };
  const std::size_t cycles = cycle_of(n - 1) + 1;
  r.kb_fti.assign(cycles, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double& c = r.kb_fti[cycle_of(i)];
    c = std::max(c, r.kb_f[i]);
  }
  double sum = 0;
  for (double& c : r.kb_fti) {
    if (c <= options.threshold) c = 0;
    sum += c * c;
  }
  r.kb_ftm = std::sqrt(sum / static_cast<double>(cycles));
  return r;
}

}  // namespace railvib::analysis
