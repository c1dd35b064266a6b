// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/analysis/metrics.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include <railvib/core/error.hpp>
#include <railvib/analysis/fft.hpp>

#include "bandlimited.hpp"

namespace railvib::analysis {

double peak_abs(std::span<const double> x) {
  if (x.empty()) throw InputError("", "peak: empty signal");
  double p = 0;
  for (double v : x) p = std::max(p, std::abs(v));
  return p;
}

double rms(std::span<const double> x) {
  if (x.empty()) throw InputError("", "rms: empty signal");
  double s = 0;
  for (double v : x) s += v * v;
  return std::sqrt(s / static_cast<double>(x.size()));
}

double level_db(double value, double reference) {
  if (!(reference > 0)) throw InputError("", "level: reference must be > 0");
  if (value == 0) return -std::numeric_limits<double>::infinity();
  return 20.0 * std::log10(value / reference);
}

std::vector<double> running_rms(std::span<const double> x, double dt_s, double tau_s) {
  if (!(dt_s > 0)) throw InputError("", "running RMS: time step must be > 0");
  if (!(tau_s > 0)) throw InputError("", "running RMS: time constant must be > 0");
  std::vector<double> r(x.size());
  if (x.empty()) return r;
  const double a = dt_s / tau_s;
  const double one_minus_alpha = -std::expm1(-a);
  const double alpha = 1.0 - one_minus_alpha;
  // c = 1 − (1−e^{−a})/a = Σ_{k≥1} (−1)^{k+1} a^k/(k+1)!; the series avoids the
  // cancellation of the closed form when Δt ≪ τ.
  double c = 1.0 - one_minus_alpha / a;
  if (a < 1e-2) {
    double term = a / 2.0;
    c = 0;
    for (int k = 1; k <= 6; ++k) {
      c += term;
      term *= -a / static_cast<double>(k + 2);
    }
  }
  const double d = one_minus_alpha - c;
  double y = 0;
  double prev = x[0] * x[0];
  r[0] = 0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double u = x[i] * x[i];
    y = alpha * y + c * u + d * prev;
    prev = u;
    r[i] = std::sqrt(y);
  }
  return r;
}

std::vector<double> running_rms_bandlimited(std::span<const double> x, double dt_s, double tau_s) {
  if (!(dt_s > 0)) throw InputError("", "running RMS: time step must be > 0");
  if (!(tau_s > 0)) throw InputError("", "running RMS: time constant must be > 0");
  if (x.empty()) return {};
  RealFft fft(next_fast_size(x.size() + detail::running_mean_padding(dt_s, tau_s, 0.0)));
  auto X = detail::padded_forward(fft, x);
  const double inv_m = 1.0 / static_cast<double>(fft.size());
  for (auto& v : X) v *= inv_m;
  return detail::bandlimited_running_rms(X, fft.size(), x.size(), dt_s, tau_s).rms;
}

}  // namespace railvib::analysis
