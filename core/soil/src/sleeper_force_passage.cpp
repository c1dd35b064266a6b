// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/soil/sleeper_force_passage.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include <railvib/analysis/fft.hpp>
#include <railvib/core/checks.hpp>
#include <railvib/core/error.hpp>
#include <railvib/core/parallel.hpp>
#include <railvib/soil/moving_load.hpp>

namespace railvib::propagation {

namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;

double slowest_shear_speed_m_s(const std::vector<soil::Layer>& layers) {
  double c = std::numeric_limits<double>::infinity();
  for (const auto& l : layers) c = std::min(c, l.shear_speed_m_s());
  return c;
}

void check_inputs(const soil::TrackSoilModel& model, const SleeperForcePassageOptions& o) {
  model.validate();
  if (model.soil.empty()) throw InputError("TrackSoilModel.soil", "the sleeper-force passage needs a layered soil");
  const double v = o.speed_m_s;
  if (!(v > 0) || !(v <= kMaxSpeed_m_s))
    throw InputError("SleeperForcePassageOptions.speed_m_s",
                     "must be > 0 and at most 1500 km/h (got " + checks::show(v * 3.6) + " km/h)");
  checks::positive("SleeperForcePassageOptions.sleeper_spacing_m", o.sleeper_spacing_m);
  checks::positive("SleeperForcePassageOptions.f_max_hz", o.f_max_hz);
  checks::non_negative("SleeperForcePassageOptions.clearance_m", o.clearance_m);
  if (o.receivers_m.empty()) throw InputError("SleeperForcePassageOptions.receivers_m", "no receivers");
  double y_min = std::numeric_limits<double>::infinity();
  for (double y : o.receivers_m) {
    if (!(y > 0) || !std::isfinite(y))
      throw InputError("SleeperForcePassageOptions.receivers_m", "must be > 0 (got " + checks::show(y) + ")");
    y_min = std::min(y_min, y);
  }
  if (o.discrete && !(y_min > model.strip_width_m / 2))
    throw InputError("SleeperForcePassageOptions.receivers_m",
                     "the discrete sum needs every receiver beyond the strip's edge, " + checks::show(model.strip_width_m / 2) +
                         " m (got " + checks::show(y_min) + " m): there the images' fields do not decay");
}

// moving_sleeper_flexibility on checked inputs: the passage calls it once per
// frequency and checks its inputs once.
std::vector<Complex> sleeper_flexibility(const soil::TrackSoilModel& model, double w, const SleeperForcePassageOptions& o) {
  const std::size_t nr = o.receivers_m.size();
  const double v = o.speed_m_s, d = o.sleeper_spacing_m;
  double y_min = std::numeric_limits<double>::infinity();
  for (double y : o.receivers_m) y_min = std::min(y_min, y);
  const double c_s = slowest_shear_speed_m_s(model.soil), gap = y_min - model.strip_width_m / 2;
  std::vector<Complex> h(nr, 0.0);
  auto add = [&](double k) {
    const auto flex = soil::line_flexibility(model.soil, k, w, model.strip_width_m, model.strip, o.receivers_m, model.tolerance);
    for (std::size_t j = 0; j < nr; ++j) h[j] += flex.receivers[j];
  };
  const double k0 = w / v;
  add(k0);
  if (o.discrete) {
    // 1.2 ω/c_s above the slowest shear wave (its damping, the surface
    // waves below 1.1 k_s): the field decays like e^{−√(k² − k_w²) gap}.
    const double k_wave = 1.2 * w / c_s;
    auto far = [&](double k) {
      k = std::abs(k);
      return gap > 0 && k > k_wave && std::sqrt(k * k - k_wave * k_wave) * gap > 40;
    };
    const double step = 2 * kPi / d;
    for (int sign : {-1, 1})
      for (int i = 1; i <= 100000; ++i) {  // bounded: far() ends it long before
        const double k = k0 + sign * i * step;
        if (far(k)) {
          if (sign * k > 0) break;  // moving away from k = 0: every further image is farther
          continue;
        }
        add(k);
      }
  }
  for (auto& x : h) x /= d;
  return h;
}

}  // namespace

std::vector<Complex> moving_sleeper_flexibility(const soil::TrackSoilModel& model, double w, const SleeperForcePassageOptions& o) {
  check_inputs(model, o);
  return sleeper_flexibility(model, w, o);
}

SleeperForcePassage sleeper_force_passage(const soil::TrackSoilModel& model, std::span<const double> force,
                                          double dt, const SleeperForcePassageOptions& o) {
  check_inputs(model, o);
  if (force.size() < 2) throw InputError("sleeper_force_passage.force_n", "needs at least 2 samples");
  for (double f : force) checks::finite("sleeper_force_passage.force_n", f);
  checks::positive("sleeper_force_passage.dt_s", dt);
  if (o.f_max_hz > 0.5 / dt * (1 + 1e-12))
    throw InputError("SleeperForcePassageOptions.f_max_hz", "above the force record's Nyquist frequency " +
                                                                checks::show(0.5 / dt) + " Hz (got " + checks::show(o.f_max_hz) + " Hz)");
  const double v = o.speed_m_s;
  double y_max = 0;
  for (double y : o.receivers_m) y_max = std::max(y_max, y);
  const double clearance = o.clearance_m > 0 ? o.clearance_m : std::max(150.0, 4 * y_max);
  const auto lead = static_cast<std::size_t>(std::ceil(clearance / v / dt));
  const std::size_t N = analysis::next_fast_size(force.size() + 2 * lead), bins = N / 2 + 1, nr = o.receivers_m.size();
  std::vector<double> padded(N, 0.0);
  for (std::size_t i = 0; i < force.size(); ++i) padded[lead + i] = force[i] - force[0];
  analysis::RealFft fft(N);
  const auto F = fft.forward(padded);  // Σ f_n e^{−iω t_n}: e^{+iωt} spectrum times 1/dt

  const double dw = 2 * kPi / (static_cast<double>(N) * dt);
  std::vector<std::vector<Complex>> vel(nr, std::vector<Complex>(bins, 0.0));
  std::vector<char> solved(bins, 0);
  parallel_for(bins, worker_count(o.threads, bins, 16), Schedule::interleaved, [&](std::size_t m, int) {
    if (m == 0) return;  // a velocity has no ω = 0 term
    const double w = dw * static_cast<double>(m);
    const double lp = moving_load_low_pass(w / (2 * kPi), o.f_max_hz);
    if (lp == 0) return;
    const auto h = sleeper_flexibility(model, w, o);
    for (std::size_t j = 0; j < nr; ++j) vel[j][m] = -Complex(0, w) * lp * F[m] * h[j];  // upward: −iω U
    solved[m] = 1;
  });

  SleeperForcePassage r;
  r.dt_s = dt;
  r.frequencies_evaluated = static_cast<std::size_t>(std::count(solved.begin(), solved.end(), 1));
  r.time_s.resize(N);
  for (std::size_t i = 0; i < N; ++i) r.time_s[i] = (static_cast<double>(i) - static_cast<double>(lead)) * dt;
  for (std::size_t j = 0; j < nr; ++j) {
    auto u = fft.inverse(vel[j]);
    for (auto& x : u) x /= static_cast<double>(N);
    r.ground_velocity_m_s.push_back(std::move(u));
  }
  return r;
}

}  // namespace railvib::propagation
