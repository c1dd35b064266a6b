// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/soil/dynamic_moving_load.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <string>

#include <railvib/analysis/fft.hpp>
#include <railvib/core/checks.hpp>
#include <railvib/core/error.hpp>
#include <railvib/core/parallel.hpp>

namespace railvib::propagation {

namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;

// Lagrange weights of the nodes −1, 0, 1, 2 at t ∈ [0, 1).
std::array<double, 4> cubic_weights(double t) {
  return {-t * (t - 1) * (t - 2) / 6, (t + 1) * (t - 1) * (t - 2) / 2, -(t + 1) * t * (t - 2) / 2,
          (t + 1) * t * (t - 1) / 6};
}

void check_histories(const std::vector<AxleLoad>& axles, const std::vector<AxleLoadHistory>& histories, double T) {
  if (!histories.empty() && histories.size() != axles.size())
    throw InputError("dynamic_moving_load_response.histories", "one record per axle or none: got " +
                                                                  std::to_string(histories.size()) + " for " +
                                                                  std::to_string(axles.size()) + " axles");
  for (std::size_t a = 0; a < histories.size(); ++a) {
    const AxleLoadHistory& h = histories[a];
    if (h.force_n.empty()) continue;
    const std::string axle = "axle " + std::to_string(a) + ": ";
    if (!(h.dt_s > 0) || !std::isfinite(h.dt_s))
      throw InputError("AxleLoadHistory.dt_s", axle + "must be > 0 (got " + checks::show(h.dt_s) + ")");
    checks::finite("AxleLoadHistory.t0_s", h.t0_s);
    for (double f : h.force_n) checks::finite("AxleLoadHistory.force_n", f);
    const double t1 = h.t0_s + static_cast<double>(h.force_n.size() - 1) * h.dt_s;
    const double slack = 1e-9 * T + 1e-6 * h.dt_s;
    if (h.t0_s < -slack || t1 > T + slack)
      throw InputError("AxleLoadHistory.t0_s",
                       axle + "the record [" + checks::show(h.t0_s) + ", " + checks::show(t1) +
                           "] s is not within the passage [0, " + checks::show(T) +
                           "] s (the grid's period L/v; shorten the record or lengthen the window)");
  }
}

}  // namespace

WavenumberGrid dynamic_wavenumber_grid(const soil::TrackSoilModel& model, const std::vector<AxleLoad>& axles,
                                       const MovingLoadOptions& o) {
  WavenumberGrid g = wavenumber_grid(model, axles, o);
  const double w = 2 * kPi * o.f_max_hz;
  const double k_needed = std::max(2 * w / o.speed_m_s, w / soil::slowest_wave_speed_m_s(model));
  const auto n_needed = static_cast<std::size_t>(std::ceil(k_needed * g.window_m / kPi));
  if (o.wavenumbers > 0) {
    if (g.k_max_rad_m() < k_needed)
      throw InputError("MovingLoadOptions.wavenumbers",
                       std::to_string(g.count) + " wavenumbers over " + checks::show(g.window_m) + " m reach k_max = " +
                           checks::show(g.k_max_rad_m()) + " rad/m; dynamic loads need 2 x 2 pi f_max / v = " +
                           checks::show(k_needed) + " rad/m (a load harmonic up to f_max, seen from the moving axle, "
                           "lands on an output frequency up to f_max): at least " +
                           std::to_string(n_needed + n_needed % 2) + " are needed");
  } else {
    g.count = analysis::next_fast_size(std::max(n_needed, g.count));
    while (g.count % 2 != 0) g.count = analysis::next_fast_size(g.count + 1);
  }
  if (g.count > (std::size_t{1} << 24)) throw InputError("MovingLoadOptions.wavenumbers", "more than 2^24 wavenumbers");
  return g;
}

DynamicMovingLoadResponse dynamic_moving_load_response(const soil::TrackSoilModel& model,
                                                       const std::vector<AxleLoad>& axles,
                                                       const std::vector<AxleLoadHistory>& histories,
                                                       const MovingLoadOptions& o, const DynamicLoadOptions& d) {
  model.validate();
  if (!(d.table_step_hz >= 0) || !std::isfinite(d.table_step_hz))
    throw InputError("DynamicLoadOptions.table_step_hz", "must be >= 0 (got " + checks::show(d.table_step_hz) + ")");
  if (!(d.significance >= 0 && d.significance < 1))
    throw InputError("DynamicLoadOptions.significance", "must be in [0, 1) (got " + checks::show(d.significance) + ")");
  DynamicMovingLoadResponse out;
  MovingLoadResponse& r = out.passage;
  r.grid = dynamic_wavenumber_grid(model, axles, o);
  const std::size_t N = r.grid.count, bins = N / 2 + 1, nr = o.receivers_m.size(), na = axles.size();
  const double v = o.speed_m_s, L = r.grid.window_m, dk = r.grid.dk_rad_m(), dxi = L / static_cast<double>(N);
  const double T = L / v, w_max = 2 * kPi * o.f_max_hz, dw_harmonic = 2 * kPi / T;
  const soil::TrackLine& track = model.track;
  check_histories(axles, histories, T);
  out.harmonic_step_hz = 1 / T;

  // The loads' Fourier coefficients at ω̃_p = 2πp/T (trapezoid rule on the
  // record's own samples: no resampling, so nothing above the passage's
  // Nyquist frequency folds back), low-passed like the outputs.
  // The series' frame puts the leading axle lead·Δξ before the section at
  // t = 0 (the clearance rounded to the grid, as moving_load_response); the
  // records, given with the clearance itself, are shifted to it so that each
  // force stays at its position along the track.
  const auto lead = static_cast<long long>(std::llround(r.grid.clearance_m / dxi));
  const double shift_s = (static_cast<double>(lead) * dxi - r.grid.clearance_m) / v;
  std::size_t P = 0;
  while (static_cast<double>(P + 1) / T < o.f_max_hz) ++P;
  std::vector<std::vector<Complex>> g(na, std::vector<Complex>(P + 1, 0.0));
  for (std::size_t a = 0; a < na; ++a) {
    g[a][0] = axles[a].load_n;
    if (histories.empty()) continue;
    const AxleLoadHistory& h = histories[a];
    const double scale = h.dt_s / T;
    for (std::size_t p = 0; p <= P; ++p) {
      const double wp = dw_harmonic * static_cast<double>(p);
      Complex sum = 0;
      for (std::size_t i = 0; i < h.force_n.size(); ++i)
        sum += h.force_n[i] * std::polar(1.0, -wp * (h.t0_s + shift_s + static_cast<double>(i) * h.dt_s));
      g[a][p] += scale * moving_load_low_pass(static_cast<double>(p) / T, o.f_max_hz) * sum;
    }
    g[a][0] = g[a][0].real();  // the mean of a real load
  }
  // Significance against the largest coefficient, the mean included: the
  // round-off harmonics of a constant record are not solved.
  double g_max = 0;
  for (const auto& ga : g)
    for (const Complex& x : ga) g_max = std::max(g_max, std::abs(x));
  std::vector<std::size_t> harmonics;
  for (std::size_t p = 1; p <= P && g_max > 0; ++p) {
    double m = 0;
    for (const auto& ga : g) m = std::max(m, std::abs(ga[p]));
    if (m > d.significance * g_max) harmonics.push_back(p);
  }
  out.harmonics = harmonics.size();

  // The k = 0 cell on a soil stands for its mean (moving_load.cpp).
  auto k_at = [&](std::size_t m) {
    return m == 0 ? (model.soil.empty() ? 0.0 : dk / (2 * std::numbers::e)) : dk * static_cast<double>(m);
  };
  auto source_index = [&](std::size_t j) {
    long long n = (lead - static_cast<long long>(j)) % static_cast<long long>(N);
    return static_cast<std::size_t>(n < 0 ? n + static_cast<long long>(N) : n);
  };
  const std::size_t n_out = 1 + 2 * nr;  // rail, ground displacement, ground velocity
  std::vector<std::vector<double>> series(n_out, std::vector<double>(N, 0.0));
  analysis::RealFft fft(N);
  std::vector<Complex> Y(bins);
  std::vector<double> y(N);
  auto field = [&](const std::vector<Complex>& hermitian, std::vector<double>& x) {
    for (std::size_t m = 0; m < bins; ++m) Y[m] = std::conj(hermitian[m]);
    fft.inverse(Y, x);
    for (auto& u : x) u /= L;
  };

  // p = 0: the mean loads on the exact line ω = kv (the quasi-static route).
  {
    std::vector<AxleLoad> mean = axles;
    for (std::size_t a = 0; a < na; ++a) mean[a].load_n = g[a][0].real();
    std::vector<std::vector<Complex>> X(n_out, std::vector<Complex>(bins, 0.0));
    std::vector<char> solved(bins, 0);
    parallel_for(bins, worker_count(o.threads, bins, 16), Schedule::interleaved, [&](std::size_t m, int) {
      const double k = k_at(m), w = k * v;
      const double lp = moving_load_low_pass(w / (2 * kPi), o.f_max_hz);
      if (lp == 0 || !wavenumber_reaches_support(track, k, w)) return;
      const Complex load = lp * axle_train_spectrum(mean, k);
      const auto h = soil::track_soil_transfer(model, k, w, o.receivers_m);
      X[0][m] = h.rail * load;
      for (std::size_t j = 0; j < nr; ++j) {
        X[1 + j][m] = h.receivers[j] * load;
        X[1 + nr + j][m] = -Complex(0, dk * static_cast<double>(m) * v) * h.receivers[j] * load;
      }
      solved[m] = 1;
    });
    r.wavenumbers_evaluated = static_cast<std::size_t>(std::count(solved.begin(), solved.end(), 1));
    for (std::size_t c = 0; c < n_out; ++c) {
      field(X[c], y);
      for (std::size_t j = 0; j < N; ++j) series[c][j] += y[source_index(j)];
    }
  }

  if (!harmonics.empty()) {
    // Every line point sits on the lattice ω = n·2π/T (Δk·v = 2π/T). The
    // table H(k_m, ω_q), ω_q = q Δω, Δω = K·2π/T, holds the lattice nodes
    // the significant harmonics' lines fall on (K = 1) or come within the
    // cubic stencil of (K > 1).
    const auto K = d.table_step_hz > 0 ? std::max<long long>(1, std::llround(d.table_step_hz * T)) : 1LL;
    out.table_step_hz = static_cast<double>(K) / T;
    const double dw = dw_harmonic * static_cast<double>(K);
    const auto Q = static_cast<std::size_t>(std::floor(w_max / dw)) + 3;
    const double w_top = dw_harmonic * static_cast<double>(harmonics.back());
    const auto M = std::min<std::size_t>(bins - 2, static_cast<std::size_t>(std::ceil((w_max + w_top) / (v * dk))));
    const std::size_t stride = 1 + nr;
    auto line_omega = [&](std::size_t p, long long m) {
      return dw_harmonic * static_cast<double>(p) + dk * static_cast<double>(m) * v;
    };
    auto on_line = [&](std::size_t mk, double w) {
      return std::abs(w) < w_max && wavenumber_reaches_support(track, k_at(mk), std::abs(w));
    };
    std::vector<char> needed((M + 1) * Q, 0);
    for (std::size_t p : harmonics)
      for (long long m = -static_cast<long long>(M); m <= static_cast<long long>(M); ++m) {
        const double w = line_omega(p, m);
        const auto mk = static_cast<std::size_t>(std::llabs(m));
        if (!on_line(mk, w)) continue;
        const double x = std::abs(w) / dw;
        const auto node = std::llround(x);
        if (std::abs(x - static_cast<double>(node)) < 1e-6) {
          needed[mk * Q + static_cast<std::size_t>(node)] = 1;
          continue;
        }
        const auto q = static_cast<long long>(std::floor(x));
        for (long long s = q - 1; s <= q + 2; ++s) needed[mk * Q + static_cast<std::size_t>(std::llabs(s))] = 1;
      }
    std::vector<std::size_t> cells;
    for (std::size_t c = 0; c < needed.size(); ++c)
      if (needed[c]) cells.push_back(c);
    out.table_cells = cells.size();
    if (cells.size() > (std::size_t{1} << 31))
      throw InputError("MovingLoadOptions.f_max_hz", "dynamic loads would need " + std::to_string(cells.size()) +
                                                         " transfers: lower f_max or the window");
    // Only the solved cells are stored (at 250 Hz the full (k, ω) table of
    // Mévergnies would take 0.4 GB); slot[] maps a cell to its row.
    std::vector<std::uint32_t> slot(needed.size(), 0);
    for (std::size_t i = 0; i < cells.size(); ++i) slot[cells[i]] = static_cast<std::uint32_t>(i);
    std::vector<Complex> table(cells.size() * stride, 0.0);
    parallel_for(cells.size(), worker_count(o.threads, cells.size(), 16), Schedule::interleaved, [&](std::size_t i, int) {
      const std::size_t mk = cells[i] / Q, q = cells[i] % Q;
      const auto h = soil::track_soil_transfer(model, k_at(mk), dw * static_cast<double>(q), o.receivers_m);
      Complex* cell = &table[i * stride];
      cell[0] = h.rail;
      for (std::size_t j = 0; j < nr; ++j) cell[1 + j] = h.receivers[j];
    });
    // H(|k_m|, ω) for either sign of ω into h[0..stride).
    std::vector<Complex> h(stride);
    auto interpolate = [&](std::size_t mk, double w) {
      const double s = std::abs(w) / dw;
      const auto node = std::llround(s);
      if (std::abs(s - static_cast<double>(node)) < 1e-6) {
        const Complex* cell = &table[slot[mk * Q + static_cast<std::size_t>(node)] * stride];
        for (std::size_t j = 0; j < stride; ++j) h[j] = w < 0 ? std::conj(cell[j]) : cell[j];
        return;
      }
      const auto q = static_cast<long long>(std::floor(s));
      const auto wt = cubic_weights(s - static_cast<double>(q));
      std::fill(h.begin(), h.end(), Complex(0));
      for (int i = 0; i < 4; ++i) {
        const long long n = q - 1 + i;
        const Complex* cell = &table[slot[mk * Q + static_cast<std::size_t>(std::llabs(n))] * stride];
        for (std::size_t j = 0; j < stride; ++j) h[j] += wt[i] * (n < 0 ? std::conj(cell[j]) : cell[j]);
      }
      if (w < 0)
        for (auto& x : h) x = std::conj(x);
    };

    const std::size_t span = 2 * M + 1;  // m = −M..M at index m + M
    std::vector<std::vector<Complex>> phase(na, std::vector<Complex>(span));
    for (std::size_t a = 0; a < na; ++a)
      for (std::size_t i = 0; i < span; ++i)
        phase[a][i] = std::polar(1.0, (static_cast<double>(i) - static_cast<double>(M)) * dk * axles[a].position_m);
    std::vector<Complex> roots(N);
    for (std::size_t i = 0; i < N; ++i) roots[i] = std::polar(1.0, 2 * kPi * static_cast<double>(i) / static_cast<double>(N));

    std::vector<std::vector<Complex>> X(n_out, std::vector<Complex>(span));
    std::vector<Complex> A(bins), B(bins);
    std::vector<double> a_part(N), b_part(N);
    for (std::size_t p : harmonics) {
      for (auto& x : X) std::fill(x.begin(), x.end(), Complex(0));
      for (std::size_t i = 0; i < span; ++i) {
        const long long m = static_cast<long long>(i) - static_cast<long long>(M);
        const auto mk = static_cast<std::size_t>(std::llabs(m));
        const double w = line_omega(p, m);
        if (!on_line(mk, w)) continue;
        Complex load = 0;
        for (std::size_t a = 0; a < na; ++a) load += g[a][p] * phase[a][i];
        load *= moving_load_low_pass(std::abs(w) / (2 * kPi), o.f_max_hz);
        interpolate(mk, w);
        X[0][i] = h[0] * load;
        for (std::size_t j = 0; j < nr; ++j) {
          X[1 + j][i] = h[1 + j] * load;
          X[1 + nr + j][i] = -Complex(0, w) * h[1 + j] * load;
        }
      }
      // W(ξ_n) = (1/L) Σ_m X_m e^{−ik_m ξ_n} through two real transforms of
      // the Hermitian parts A = (X_m + conj X_−m)/2, B = (X_m − conj X_−m)/2i.
      for (std::size_t c = 0; c < n_out; ++c) {
        std::fill(A.begin(), A.end(), Complex(0));
        std::fill(B.begin(), B.end(), Complex(0));
        for (std::size_t m = 0; m <= M; ++m) {
          const Complex xp = X[c][M + m], xm = std::conj(X[c][M - m]);
          A[m] = 0.5 * (xp + xm);
          B[m] = (xp - xm) / Complex(0, 2);
        }
        field(A, a_part);
        field(B, b_part);
        for (std::size_t j = 0; j < N; ++j) {
          const std::size_t n = source_index(j);
          series[c][j] += 2 * (roots[(p * j) % N] * Complex(a_part[n], b_part[n])).real();
        }
      }
    }
  }

  r.dt_s = dxi / v;
  r.time_s.resize(N);
  for (std::size_t j = 0; j < N; ++j) r.time_s[j] = static_cast<double>(j) * r.dt_s;
  r.rail_displacement_m = std::move(series[0]);
  for (std::size_t j = 0; j < nr; ++j) {
    r.ground_displacement_m.push_back(std::move(series[1 + j]));
    r.ground_velocity_m_s.push_back(std::move(series[1 + nr + j]));
  }
  return out;
}

}  // namespace railvib::propagation
