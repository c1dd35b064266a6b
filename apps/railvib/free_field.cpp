#include "free_field.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include <railvib/analysis/fft.hpp>
#include <railvib/core/parallel.hpp>

namespace railvib::cli {

namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;

std::size_t even_fast_size(std::size_t n) {
  std::size_t m = analysis::next_fast_size(n);
  while (m % 2 != 0) m = analysis::next_fast_size(m + 1);
  return m;
}

}  // namespace

FreeFieldResult free_field_velocity(const soil::GroundForces& forces, const std::vector<soil::Layer>& layers,
                                    const soil::Footprint& footprint, double spacing, int central,
                                    const std::vector<double>& receivers, const FreeFieldOptions& o) {
  const std::size_t N = forces.time_s.size();
  const double dt = forces.dt_s();
  if (N < 2 || !(dt > 0)) throw InputError("", "free field: needs at least two uniform samples");
  if (receivers.empty()) throw InputError("", "free field: no receivers");
  const double f_max = std::min(o.f_max_hz, 0.5 / dt);
  const std::size_t n_fft = even_fast_size(N + static_cast<std::size_t>(std::ceil(o.impulse_s / dt)));
  const double df = 1.0 / (static_cast<double>(n_fft) * dt);
  const auto q = static_cast<std::size_t>(std::max(1.0, std::floor(static_cast<double>(n_fft) * dt / o.impulse_s)));
  const double dfc = static_cast<double>(q) * df;
  const auto M = static_cast<std::size_t>(std::ceil(1.05 * f_max / dfc));
  const std::size_t Lc = even_fast_size(2 * (M + 1));
  const std::size_t Lf = q * Lc;
  const auto K = static_cast<std::size_t>(std::floor(f_max / df));

  const std::size_t S = forces.sleeper.size(), R = receivers.size();
  std::vector<std::array<double, 2>> points;
  points.reserve(S * R);
  const double xc = central * spacing;
  for (std::size_t s = 0; s < S; ++s)
    for (std::size_t j = 0; j < R; ++j) points.push_back({xc - forces.sleeper[s] * spacing, receivers[j]});

  // 2. Coarse transfer functions, Hc[pair][m].
  std::vector<std::vector<Complex>> Hc(S * R, std::vector<Complex>(M + 1));
  parallel_for(M + 1, worker_count(o.threads, M + 1), Schedule::interleaved, [&](std::size_t m, int) {
    const double f = soil::evaluated_frequency_hz(static_cast<double>(m) * dfc);
    const soil::LayeredSoil ls(layers, 2 * kPi * f);
    const auto h = soil::footprint_to_points_table(ls, footprint, points, o.tolerance);
    for (std::size_t p = 0; p < h.size(); ++p) Hc[p][m] = h[p];
  });

  // 1. Force spectra (continuous-transform estimate, N·s).
  std::vector<std::vector<Complex>> F(S);
  for (std::size_t s = 0; s < S; ++s) {
    std::vector<double> x(forces.force_n[s]);
    const double x0 = x.front();
    for (double& v : x) v -= x0;
    F[s] = analysis::fourier_transform(x, dt, n_fft).values;
  }

  // 3. Interpolate each pair onto the fine grid and superpose.
  // Each worker sums its own pairs (interleaved) into its partial spectra;
  // the partials are added in worker order below.
  const int workers = worker_count(o.threads, S * R);
  std::vector<std::vector<std::vector<Complex>>> partial(
      static_cast<std::size_t>(workers), std::vector<std::vector<Complex>>(R, std::vector<Complex>(K + 1, 0.0)));
  struct Ffts {
    analysis::RealFft small, big;
  };
  std::vector<std::unique_ptr<Ffts>> ffts(static_cast<std::size_t>(workers));
  parallel_for(S * R, workers, Schedule::interleaved, [&](std::size_t p, int t) {
    auto& fw = ffts[static_cast<std::size_t>(t)];
    if (!fw) fw = std::make_unique<Ffts>(Ffts{analysis::RealFft(Lc), analysis::RealFft(Lf)});
    auto& small = fw->small;
    auto& big = fw->big;
    auto& U = partial[static_cast<std::size_t>(t)];
    {
      auto cb = small.complex_buffer();
      std::fill(cb.begin(), cb.end(), Complex(0));
      for (std::size_t m = 0; m <= M; ++m) cb[m] = Hc[p][m];
      small.inverse();
      const auto h = small.real_buffer();
      auto rb = big.real_buffer();
      std::fill(rb.begin(), rb.end(), 0.0);
      const double scale = 1.0 / static_cast<double>(Lc);
      for (std::size_t i = 0; i < Lc / 2; ++i) rb[i] = h[i] * scale;
      for (std::size_t i = Lc / 2; i < Lc; ++i) rb[Lf - Lc + i] = h[i] * scale;
      big.forward();
      const auto Hf = big.complex_buffer();
      const std::size_t s = p / R, j = p % R;
      for (std::size_t k = 0; k <= K; ++k) U[j][k] += Hf[k] * F[s][k];
    }
  });

  FreeFieldResult out;
  out.n_fft = n_fft;
  out.coarse_df_hz = dfc;
  out.coarse_frequencies = M + 1;
  out.time_s = forces.time_s;
  out.velocity_m_s.resize(R);
  for (std::size_t j = 0; j < R; ++j) {
    analysis::FourierTransform V;
    V.df_hz = df;
    V.n_fft = n_fft;
    V.values.assign(n_fft / 2 + 1, 0.0);
    for (std::size_t k = 1; k <= K; ++k) {
      Complex u = 0;
      for (const auto& part : partial) u += part[j][k];
      const double f = static_cast<double>(k) * df;
      const double w = f <= 0.9 * f_max ? 1.0 : 0.5 * (1 + std::cos(kPi * (f - 0.9 * f_max) / (0.1 * f_max)));
      V.values[k] = Complex(0, -2 * kPi * f) * u * w;
    }
    auto v = analysis::inverse_fourier_transform(V);
    v.resize(N);
    out.velocity_m_s[j] = std::move(v);
  }
  return out;
}

}  // namespace railvib::cli
