// SPDX-License-Identifier: BSD-3-Clause
// The decoupled route without track ends (sleeper_force_passage: one
// sleeper's force in time, applied to every sleeper with the delay n d / v,
// through the frequency domain) against the coupled 2.5-D passage
// (moving_load_response, through the wavenumber domain). Fed with the
// coupled model's own sleeper force, the route must give back the coupled
// model's ground velocity: a second path through the convention chain (the
// time record of the force, its FFT, the trace wavenumber k = ω/v, the
// division by the spacing, the upward sign, the time origin), which shares
// only the soil's line flexibility with the first.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <boost/math/quadrature/gauss.hpp>

#include <railvib/analysis/fft.hpp>
#include <railvib/core/error.hpp>
#include <railvib/soil/greens.hpp>
#include <railvib/soil/moving_load.hpp>
#include <railvib/soil/sleeper_force_passage.hpp>
#include <railvib/soil/track_soil.hpp>

using namespace railvib;
using soil::Complex;

namespace {

constexpr double kPi = std::numbers::pi;

soil::Layer layer(double E, double nu, double rho, double beta, double h = 0) {
  soil::Layer l;
  l.thickness_m = h;
  l.nu = nu;
  l.rho_kg_m3 = rho;
  l.E_pa = E;
  l.damping = beta;
  return l;
}

// The coupled model's ground force of one sleeper during the passage [N],
// on the passage's own time grid: d · f(ξ = −vt), f the force per unit
// length into the ground, (1/2π) ∫ F_g(k, kv) P̃(k) e^{−ikξ} dk.
std::vector<double> coupled_sleeper_force(const soil::TrackSoilModel& m, const std::vector<propagation::AxleLoad>& axles,
                                          const propagation::MovingLoadOptions& o, double spacing) {
  const auto g = propagation::wavenumber_grid(m, axles, o);
  const std::size_t N = g.count, bins = N / 2 + 1;
  std::vector<Complex> X(bins, 0.0);
  for (std::size_t i = 1; i < bins; ++i) {  // k = 0 carries the mean, which a constant-free record drops
    const double k = g.dk_rad_m() * static_cast<double>(i);
    if (!propagation::wavenumber_reaches_support(m.track, k, k * o.speed_m_s)) continue;
    X[i] = std::conj(soil::track_soil_transfer(m, k, k * o.speed_m_s).ground_force *
                     propagation::axle_train_spectrum(axles, k));
  }
  analysis::RealFft fft(N);
  const auto f = fft.inverse(X);
  const auto lead = static_cast<long long>(std::llround(g.clearance_m / (g.window_m / static_cast<double>(N))));
  std::vector<double> s(N);
  for (std::size_t j = 0; j < N; ++j) {
    long long n = (lead - static_cast<long long>(j)) % static_cast<long long>(N);
    if (n < 0) n += static_cast<long long>(N);
    s[j] = spacing * f[static_cast<std::size_t>(n)] / g.window_m;
  }
  return s;
}

}  // namespace

TEST_CASE("sleeper-force passage fed with the coupled model's own sleeper force gives back the coupled ground velocity", "[fast][moving_load]") {
  // Two sites and speeds: the Mévergnies profile at 300 km/h (v ≈ 0.5 c_R,
  // evanescent field) and a soft half-space at 1.3 c_R (the Mach cone
  // radiates: the pole is on the k_y path, the far field is waves).
  struct Case {
    std::vector<soil::Layer> soil;
    double speed_m_s;
    double f_max_hz;
  };
  const std::vector<Case> cases{
      {{layer(129e6, 0.3, 1600, 0.025, 2.7), layer(227e6, 0.3, 2000, 0.025, 3.9), layer(659e6, 0.3, 2000, 0.025)}, 300 / 3.6, 40},
      {{layer(2 * (1 + 1.0 / 3) * 1800 * 60 * 60, 1.0 / 3, 1800, 0.05)}, 1.3 * 56.0, 30},
  };
  const double d = 0.6;
  const std::vector<propagation::AxleLoad> axles{{0.0, 85e3}, {-3.0, 85e3}, {-17.0, 85e3}, {-20.0, 85e3}};
  for (const auto& c : cases) {
    soil::TrackSoilModel m;
    m.soil = c.soil;
    propagation::MovingLoadOptions o;
    o.speed_m_s = c.speed_m_s;
    o.f_max_hz = c.f_max_hz;
    o.receivers_m = {9.0, 18.0};
    o.clearance_m = 600;  // see the tolerance below
    const auto coupled = propagation::moving_load_response(m, axles, o);
    const auto force = coupled_sleeper_force(m, axles, o, d);

    propagation::SleeperForcePassageOptions so;
    so.speed_m_s = o.speed_m_s;
    so.sleeper_spacing_m = d;
    so.receivers_m = o.receivers_m;
    so.f_max_hz = o.f_max_hz;
    const auto route = propagation::sleeper_force_passage(m, force, coupled.dt_s, so);
    const auto zero = static_cast<std::size_t>(std::find_if(route.time_s.begin(), route.time_s.end(), [](double t) { return t > -1e-12; }) -
                                               route.time_s.begin());
    REQUIRE(route.time_s[zero] == Approx(0).margin(1e-12));
    for (std::size_t j = 0; j < o.receivers_m.size(); ++j) {
      const auto& a = coupled.ground_velocity_m_s[j];
      double ppv = 0, err = 0, ppv_route = 0;
      for (double x : a) ppv = std::max(ppv, std::abs(x));
      for (std::size_t i = 0; i < a.size(); ++i) err = std::max(err, std::abs(route.ground_velocity_m_s[j][zero + i] - a[i]));
      for (double x : route.ground_velocity_m_s[j]) ppv_route = std::max(ppv_route, std::abs(x));
      INFO("v " << c.speed_m_s << " m/s, receiver " << o.receivers_m[j] << " m: coupled PPV " << ppv << ", route PPV " << ppv_route
                << ", max sample difference " << err);
      // Both routes sample the same spectra, on two grids: the coupled
      // passage's Δk·v (window L) and the padded record's Δω (L + 2 × 150 m).
      // Their difference is the grids' sampling of the log-singular low-k
      // flexibility (a − b ln k): the same absolute value at 9 and 18 m, it
      // shrinks as the windows grow (5e-7 m/s at the default 150 m
      // clearance, 2.3e-8 m/s at 600 m, Mévergnies). Measured at 600 m:
      // PPV within 4e-5 relative, samples within 1.8e-3 of the PPV; checked
      // against 1e-3 and 3e-3 (k_y integrals at 1e-5, TrackSoilModel.tolerance).
      CHECK(err < 3e-3 * ppv);
      CHECK(ppv_route == Approx(ppv).epsilon(1e-3));
    }
  }
}

TEST_CASE("sleeper-force passage refuses bad input with the field named", "[fast][moving_load]") {
  soil::TrackSoilModel m;
  m.soil = {layer(129e6, 0.3, 1600, 0.025)};
  propagation::SleeperForcePassageOptions o;
  o.receivers_m = {9.0};
  const std::vector<double> f{0, 1, 0, 0};
  auto message = [&](const soil::TrackSoilModel& mm, const std::vector<double>& ff, double dt,
                     const propagation::SleeperForcePassageOptions& oo) {
    try {
      (void)propagation::sleeper_force_passage(mm, ff, dt, oo);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  soil::TrackSoilModel winkler;
  winkler.bed.rigid = true;
  CHECK_THAT(message(winkler, f, 1e-3, o), Catch::Contains("TrackSoilModel.soil"));
  CHECK_THAT(message(m, {1.0}, 1e-3, o), Catch::Contains("force_n"));
  CHECK_THAT(message(m, {0, NAN, 0}, 1e-3, o), Catch::Contains("force_n"));
  CHECK_THAT(message(m, f, 0, o), Catch::Contains("dt_s"));
  CHECK_THAT(message(m, f, 1e-2, o), Catch::Contains("f_max_hz"));  // Nyquist 50 Hz < 250 Hz
  auto bad = o;
  bad.speed_m_s = 2000 / 3.6;
  CHECK_THAT(message(m, f, 1e-3, bad), Catch::Contains("speed_m_s"));
  bad = o;
  bad.sleeper_spacing_m = 0;
  CHECK_THAT(message(m, f, 1e-3, bad), Catch::Contains("sleeper_spacing_m"));
  bad = o;
  bad.receivers_m = {-1.0};
  CHECK_THAT(message(m, f, 1e-3, bad), Catch::Contains("receivers_m"));
  bad = o;
  bad.discrete = true;
  bad.receivers_m = {1.0};  // inside the 2.6 m strip's half-width
  CHECK_THAT(message(m, f, 1e-3, bad), Catch::Contains("receivers_m"));
}

TEST_CASE("discrete sleepers near the sleeper-passing frequency: the Poisson images against the direct sum over sleepers", "[fast][moving_load]") {
  // Σ_n H(n d, y, ω) e^{−iω n d / v} summed sleeper by sleeper, H the mean
  // over the strip's width of the point-load Green's function of greens.hpp
  // (Hankel route, 10-point Gauss–Legendre across the strip), against
  // moving_sleeper_flexibility's images (1/d) Σ_m H̃(ω/v + 2πm/d) of the
  // k_y integrals. At f = 80 Hz, v = 50 m/s, d = 0.6 m (v/d = 83 Hz) the
  // image m = −1 sits at k = −0.42 rad/m, inside the Rayleigh wavenumber
  // (5.4 rad/m): the sleepers radiate in near-unison, which the smeared
  // line (k = ω/v = 10 rad/m, evanescent) does not.
  soil::TrackSoilModel m;
  m.soil = {layer(2 * (1 + 1.0 / 3) * 1800 * 100 * 100, 1.0 / 3, 1800, 0.05)};
  propagation::SleeperForcePassageOptions o;
  o.speed_m_s = 50;
  o.sleeper_spacing_m = 0.6;
  o.receivers_m = {4.0};
  const double omega = 2 * kPi * 80, y = 4.0, b = m.strip_width_m, d = o.sleeper_spacing_m;
  o.discrete = true;
  const Complex images = propagation::moving_sleeper_flexibility(m, omega, o)[0];
  o.discrete = false;
  const Complex smeared = propagation::moving_sleeper_flexibility(m, omega, o)[0];

  const soil::LayeredSoil s(m.soil, omega);
  const double kR = soil::rayleigh_wavenumber(m.soil[0], omega);
  const int n_max = static_cast<int>(30 / (m.soil[0].damping * kR) / d);  // the Rayleigh wave's e^{−30}
  const boost::math::quadrature::gauss<double, 10> gl;
  std::vector<double> radii;
  for (int n = 0; n <= n_max; ++n)
    for (double xi : gl.abscissa())
      for (double sgn : {-1.0, 1.0}) {
        if (xi == 0 && sgn > 0) continue;
        radii.push_back(std::hypot(n * d, y + sgn * xi * b / 2));
      }
  const auto g = soil::surface_response(s, {}, radii, false, 1e-8).uz;
  Complex direct = 0;
  std::size_t i = 0;
  for (int n = 0; n <= n_max; ++n) {
    Complex h = 0;
    for (std::size_t q = 0; q < gl.abscissa().size(); ++q)
      for (double sgn : {-1.0, 1.0}) {
        if (gl.abscissa()[q] == 0 && sgn > 0) continue;
        h += 0.5 * gl.weights()[q] * g[i++];  // mean over the width: (1/2) Σ w G
      }
    direct += (n == 0 ? 1.0 : 2.0) * h * std::cos(omega * n * d / o.speed_m_s);  // ±n alike
  }
  INFO("direct sum " << direct << ", images " << images << ", smeared " << smeared << ", " << n_max << " sleepers each side");
  // 1e-4 (measured 2.6e-5): the k_y integrals are set to 1e-5 and the
  // Hankel route's far field carries ~1e-5 of the near-field scale at every
  // distance (docs/soil.md); the few images and sleepers that carry the sum
  // add these up to a few 1e-5.
  CHECK(std::abs(images - direct) < 1e-4 * std::abs(direct));
  // The images are the answer here: the smeared line misses most of it.
  CHECK(std::abs(smeared - direct) > 0.5 * std::abs(direct));
}
