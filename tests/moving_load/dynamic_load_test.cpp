// SPDX-License-Identifier: BSD-3-Clause
// Moving loads of varying amplitude (soil/dynamic_moving_load.hpp) against
// independent references: the quasi-static route of moving_load.hpp for a
// constant record (a second implementation of the p = 0 line), the
// closed-form receptance of a beam on a damped Winkler bed for a slow
// harmonic load, and, at speed, the moving harmonic load's steady response
// under the load, (1/2π) ∫ H(k, Ω + kv) dk, integrated by Boost's
// Gauss–Kronrod (the Doppler-shifted frequencies Ω + kv of every wavenumber).
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <numbers>

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <railvib/analysis/fft.hpp>
#include <railvib/soil/dynamic_moving_load.hpp>

#include "support/input_errors.hpp"
#include "support/series_compare.hpp"

using namespace railvib;
using namespace railvib::propagation;
using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;

namespace {

using testing::max_abs;
using testing::max_abs_difference;

// A rail (2EI, 2ρA of two UIC60) on a damped bed k + iωc: the pads made
// rigid (1e14 N/m², 1e-6 of the bed's compliance) and no sleeper mass, so
// the chain of track_soil.hpp is the Euler–Bernoulli beam on a Winkler bed.
soil::TrackSoilModel beam_on_bed() {
  soil::TrackSoilModel m;
  m.track.pad_stiffness_n_m2 = 1e14;
  m.track.pad_damping_ns_m2 = 0;
  m.track.sleeper_mass_kg_m = 0;
  m.track.ballast_stiffness_n_m2 = 7.8e7;
  m.track.ballast_damping_ns_m2 = 1.2e5;
  m.bed.rigid = true;
  return m;
}

// A passage on the beam at 50 m/s to 20 Hz over a 100 m window, the train
// 40 m ahead of the section at t = 0.
MovingLoadOptions beam_passage_options() {
  MovingLoadOptions o;
  o.speed_m_s = 50;
  o.f_max_hz = 20;
  o.window_m = 100;
  o.clearance_m = 40;
  return o;
}

Complex bed_stiffness(const soil::TrackLine& t, double w) {
  const Complex kp = t.pad_stiffness_n_m2, kb(t.ballast_stiffness_n_m2, w * t.ballast_damping_ns_m2);
  return kp * kb / (kp + kb);
}

Complex beam_receptance_k(const soil::TrackLine& t, double k, double w) {
  return 1.0 / (t.bending_stiffness_nm2 * k * k * k * k - t.rail_mass_kg_m * w * w + bed_stiffness(t, w));
}

// (1/2π) ∫ dk/(EI k⁴ + z) = 1/(2√2 EI a³), a = (z/EI)^{1/4} (principal
// root: the residue result for a > 0 continued to Im z > 0).
Complex beam_receptance(const soil::TrackLine& t, double w) {
  const double EI = t.bending_stiffness_nm2;
  const Complex a = std::pow((bed_stiffness(t, w) - t.rail_mass_kg_m * w * w) / EI, 0.25);
  return 1.0 / (2 * std::sqrt(2.0) * EI * a * a * a);
}

// The rail's complex response under one axle carrying P cos Ωt and
// P sin Ωt (two real runs): u_c + i u_s = P e^{iΩt} W(c − vt).
Complex harmonic_response_under_load(const soil::TrackSoilModel& model, double v, double f_max, double L,
                                     double f_load, std::size_t samples) {
  MovingLoadOptions o;
  o.speed_m_s = v;
  o.f_max_hz = f_max;
  o.window_m = L;
  o.clearance_m = L / 2;
  const double T = L / v, W = 2 * kPi * f_load, P = 1e5;
  const std::vector<AxleLoad> axle{{0.0, 0.0}};
  auto run = [&](double phase) {
    AxleLoadHistory h;
    h.dt_s = T / static_cast<double>(samples);
    for (std::size_t i = 0; i < samples; ++i) h.force_n.push_back(P * std::cos(W * static_cast<double>(i) * h.dt_s - phase));
    return dynamic_moving_load_response(model, axle, {h}, o);
  };
  const auto c = run(0), s = run(kPi / 2);
  CHECK(c.harmonics == 1);  // one line: a harmonic on the grid T·f = integer
  const auto& g = c.passage.grid;
  const auto j = static_cast<std::size_t>(std::llround(g.clearance_m / (g.window_m / static_cast<double>(g.count))));
  const double t = c.passage.time_s[j];
  REQUIRE(t == Approx(L / 2 / v));
  return Complex(c.passage.rail_displacement_m[j], s.passage.rail_displacement_m[j]) * std::polar(1.0, -W * t) / P;
}

// One soil layer (c_S = 146 m/s), a receiver at 10 m, 80 m/s, and the
// dynamic rule's grid fixed in the options, so that every run on it
// (quasi-static or dynamic, with or without records) shares the samples.
struct SoilPassage {
  soil::TrackSoilModel model;
  MovingLoadOptions options;
  WavenumberGrid grid;
};

SoilPassage soil_passage(const std::vector<AxleLoad>& axles, double f_max_hz) {
  SoilPassage p;
  p.model.soil = {soil::Layer{0, 100e6, 0.3, 1800, 0.025}};
  p.options.speed_m_s = 80;
  p.options.f_max_hz = f_max_hz;
  p.options.receivers_m = {10.0};
  p.grid = dynamic_wavenumber_grid(p.model, axles, p.options);
  p.options.wavenumbers = p.grid.count;
  p.options.window_m = p.grid.window_m;
  p.options.clearance_m = p.grid.clearance_m;
  return p;
}

}  // namespace

TEST_CASE("dynamic moving loads: a constant record reproduces the quasi-static passage on a soil",
          "[fast][moving_load]") {
  const std::vector<AxleLoad> axles{{0.0, 1e5}, {-3.0, 8e4}};
  const auto [model, o, g] = soil_passage(axles, 30);
  const auto quasi = moving_load_response(model, axles, o);

  // The same loads given as records over the whole passage, static loads 0.
  const double T = g.window_m / o.speed_m_s;
  std::vector<AxleLoad> zero = axles;
  std::vector<AxleLoadHistory> records;
  for (auto& a : zero) {
    AxleLoadHistory h;
    h.dt_s = T / 1000;
    h.force_n.assign(1000, a.load_n);
    records.push_back(h);
    a.load_n = 0;
  }
  const auto dyn = dynamic_moving_load_response(model, zero, records, o);
  CHECK(dyn.harmonics == 0);  // a constant has no harmonic above round-off
  // Two implementations of the same sums: round-off only.
  CHECK(max_abs_difference(dyn.passage.rail_displacement_m, quasi.rail_displacement_m) <= 1e-9 * max_abs(quasi.rail_displacement_m));
  CHECK(max_abs_difference(dyn.passage.ground_displacement_m[0], quasi.ground_displacement_m[0]) <=
        1e-9 * max_abs(quasi.ground_displacement_m[0]));
  CHECK(max_abs_difference(dyn.passage.ground_velocity_m_s[0], quasi.ground_velocity_m_s[0]) <=
        1e-9 * max_abs(quasi.ground_velocity_m_s[0]));
  CHECK(dyn.passage.time_s.size() == quasi.time_s.size());
}

TEST_CASE("dynamic moving loads: a slow harmonic load gives the beam-on-Winkler receptance", "[fast][moving_load]") {
  const auto model = beam_on_bed();
  const double f = 10;
  const Complex u = harmonic_response_under_load(model, 2.0, 40, 64, f, 4096);
  const Complex ref = beam_receptance(model.track, 2 * kPi * f);
  INFO("u " << u << " closed form " << ref);
  // 2e-4: the wavenumbers past the rail's k^-4 skip rule (k_c ≈ 29 rad/m)
  // carry ∫_{k_c}^∞ dk/(π 2EI k⁴) ≈ 5e-5 of |H|; the O((kv/Ω)²) speed
  // effect at 2 m/s (1e-5), the cubic ω interpolation of a response whose
  // damping width is 1200 rad/s against a 3.1 rad/s step, and the
  // periodic images 32 m away (e^{-35}) are smaller.
  CHECK(std::abs(u - ref) <= 2e-4 * std::abs(ref));
}

TEST_CASE("dynamic moving loads: a harmonic load at speed sees every wavenumber at its Doppler frequency",
          "[fast][moving_load]") {
  const auto model = beam_on_bed();
  const double f = 10, v = 400, W = 2 * kPi * f;
  const Complex u = harmonic_response_under_load(model, v, 2100, 120, f, 2048);
  using GK = boost::math::quadrature::gauss_kronrod<double, 61>;
  const double inf = std::numeric_limits<double>::infinity();
  auto part = [&](bool imag) {
    return GK::integrate([&](double k) {
      const Complex h = beam_receptance_k(model.track, k, W + k * v);
      return imag ? h.imag() : h.real();
    }, -inf, inf, 15, 1e-12);
  };
  const Complex ref = Complex(part(false), part(true)) / (2 * kPi);
  const Complex standing = beam_receptance(model.track, W);
  INFO("u " << u << " moving-load integral " << ref << " standing load " << standing);
  // The speed matters here (half the beam's critical speed, 795 m/s: the
  // response moves by more than 10 times the tolerance, so the check tells a
  // moving harmonic from a standing one) ...
  CHECK(std::abs(ref - standing) > 10 * 2e-4 * std::abs(standing));
  // ... and 2e-4 as above (the k^-4 skip rule); the outputs' low pass does
  // not enter: f_max = 2100 Hz puts 0.9 f_max above Ω + k_c v (1860 Hz).
  CHECK(std::abs(u - ref) <= 2e-4 * std::abs(ref));
}

TEST_CASE("dynamic moving loads: bad records and options name the field", "[fast][moving_load]") {
  const auto model = beam_on_bed();
  const std::vector<AxleLoad> axle{{0.0, 1e5}};
  MovingLoadOptions o = beam_passage_options();
  const double T = o.window_m / o.speed_m_s;
  AxleLoadHistory h;
  h.dt_s = 1e-2;
  h.force_n.assign(static_cast<std::size_t>(T / h.dt_s) + 10, 1.0);  // longer than the passage
  using testing::input_error_key;
  CHECK(input_error_key([&] { (void)dynamic_moving_load_response(model, axle, {h}, o); }) == "AxleLoadHistory.t0_s");
  h.force_n.assign(10, 1.0);
  h.t0_s = -1;
  CHECK(input_error_key([&] { (void)dynamic_moving_load_response(model, axle, {h}, o); }) == "AxleLoadHistory.t0_s");
  h.t0_s = 0;
  h.dt_s = 0;
  CHECK(input_error_key([&] { (void)dynamic_moving_load_response(model, axle, {h}, o); }) == "AxleLoadHistory.dt_s");
  h.dt_s = 1e-2;
  h.force_n[3] = std::nan("");
  CHECK(input_error_key([&] { (void)dynamic_moving_load_response(model, axle, {h}, o); }) == "AxleLoadHistory.force_n");
  h.force_n[3] = 0;
  CHECK(input_error_key([&] { (void)dynamic_moving_load_response(model, axle, {h, h}, o); }) ==
        "dynamic_moving_load_response.histories");
  DynamicLoadOptions d;
  d.table_step_hz = -1;
  CHECK(input_error_key([&] { (void)dynamic_moving_load_response(model, axle, {h}, o, d); }) ==
        "DynamicLoadOptions.table_step_hz");
  // Enough wavenumbers for the quasi-static rule, too few for dynamic loads.
  const auto quasi = wavenumber_grid(model, axle, o);
  o.wavenumbers = quasi.count;
  CHECK(input_error_key([&] { (void)wavenumber_grid(model, axle, o); }) == "(no error)");
  CHECK(input_error_key([&] { (void)dynamic_moving_load_response(model, axle, {h}, o); }) ==
        "MovingLoadOptions.wavenumbers");
}

TEST_CASE("dynamic moving loads: the optional interpolation in omega converges at fourth order on the beam",
          "[fast][moving_load]") {
  // Every K-th ω node solved, the others interpolated by a cubic: the
  // error falls like (K/T)⁴ once the step is small against the distance of
  // H's poles from the real ω axis (c/2m = 600 rad/s on this beam). The
  // steps here, 168 and 335 rad/s, are still a fair fraction of it
  // (measured order 3.45), so the order asked is > 3: a linear
  // interpolation would give 2. K = 1 is the exact lattice of the other
  // checks.
  const auto model = beam_on_bed();
  MovingLoadOptions o;
  o.speed_m_s = 400;
  o.f_max_hz = 2100;
  o.window_m = 120;
  o.clearance_m = 60;
  const double T = o.window_m / o.speed_m_s;
  AxleLoadHistory h;
  h.dt_s = T / 2048;
  for (std::size_t i = 0; i < 2048; ++i) h.force_n.push_back(1e5 * std::cos(2 * kPi * 10 * static_cast<double>(i) * h.dt_s));
  auto rail = [&](double K) {
    DynamicLoadOptions d;
    d.table_step_hz = K / T;
    const auto r = dynamic_moving_load_response(model, {{0.0, 0.0}}, {h}, o, d);
    CHECK(r.table_step_hz == Approx(K / T));
    return r.passage.rail_displacement_m;
  };
  const auto exact = rail(1), coarse = rail(16), fine = rail(8);
  const double e_coarse = max_abs_difference(coarse, exact), e_fine = max_abs_difference(fine, exact);
  INFO("errors " << e_coarse / max_abs(exact) << " (K = 16), " << e_fine / max_abs(exact) << " (K = 8)");
  CHECK(e_fine > 0);
  CHECK(std::log2(e_coarse / e_fine) > 3);
}

TEST_CASE("dynamic moving loads: on a soil the ground velocity is minus the time derivative of the ground displacement",
          "[fast][moving_load]") {
  // The velocity channel is synthesised on its own (−iω Ũ, upward) while the
  // displacement is positive down: differentiated spectrally (the passage is
  // periodic over T = L/v, its frequencies lie on the bins j/T and below
  // Nyquist), −du/dt must give it back, for the mean load (p = 0) and for
  // the load harmonic (p > 0) alike. Tolerance 1e-9 of the peak: round-off of
  // two FFT sums; a sign, a factor or a frequency slip is of the order of 1.
  const std::vector<AxleLoad> axle{{0.0, 1e5}};
  const auto [model, o, g] = soil_passage(axle, 15);
  const double T = g.window_m / o.speed_m_s, f_load = std::round(6 * T) / T;  // a harmonic on the grid
  AxleLoadHistory h;
  h.dt_s = T / 2000;
  for (std::size_t i = 0; i < 2000; ++i) h.force_n.push_back(3e4 * std::cos(2 * kPi * f_load * static_cast<double>(i) * h.dt_s));
  const auto dyn = dynamic_moving_load_response(model, axle, {h}, o);
  REQUIRE(dyn.harmonics == 1);
  const auto& u = dyn.passage.ground_displacement_m[0];
  const auto& v = dyn.passage.ground_velocity_m_s[0];
  const std::size_t N = u.size();
  analysis::RealFft fft(N);
  auto U = fft.forward(u);
  for (std::size_t n = 0; n < U.size(); ++n) U[n] *= Complex(0, 2 * kPi * static_cast<double>(n) / T);
  if (N % 2 == 0) U.back() = 0;
  auto du = fft.inverse(U);
  std::vector<double> minus_du(N);
  for (std::size_t j = 0; j < N; ++j) minus_du[j] = -du[j] / static_cast<double>(N);
  CHECK(max_abs_difference(v, minus_du) <= 1e-9 * max_abs(v));
  // The harmonic carries a fair share of the field (else the check above
  // would not see a slip in its part): against the mean load alone.
  const auto mean_only = dynamic_moving_load_response(model, axle, {}, o);
  CHECK(max_abs_difference(v, mean_only.passage.ground_velocity_m_s[0]) > 0.1 * max_abs(v));
}

TEST_CASE("dynamic moving loads: a clearance off the grid delays the records, so each force stays at its place",
          "[fast][moving_load]") {
  // The series frame rounds the clearance c to the grid, lead·Δξ; a record
  // given with c is applied Δ = (lead·Δξ − c)/v later, so the force at
  // record time t acts where the axle is at t. So c = lead·Δξ − δ with the
  // record F(t) is c = lead·Δξ with the record F(t − δ/v). A harmonic on the
  // grid's bins is integrated exactly by the trapezoid rule at any sampling
  // phase: the two agree to round-off (1e-9 of the peak); a wrong sign of Δ
  // is a phase error 2ωδ/v = 0.5 rad here.
  const auto model = beam_on_bed();
  const std::vector<AxleLoad> axle{{0.0, 0.0}};
  MovingLoadOptions o = beam_passage_options();
  const WavenumberGrid g = dynamic_wavenumber_grid(model, axle, o);
  const double dxi = g.window_m / static_cast<double>(g.count), T = g.window_m / o.speed_m_s;
  const double on_grid = std::round(o.clearance_m / dxi) * dxi, delta = 0.4 * dxi;
  const double W = 2 * kPi * std::round(8 * T) / T;
  auto run = [&](double clearance, double delay_s) {
    o.clearance_m = clearance;
    AxleLoadHistory h;
    h.dt_s = T / 2000;
    for (std::size_t i = 0; i < 2000; ++i) h.force_n.push_back(1e5 * std::cos(W * (static_cast<double>(i) * h.dt_s - delay_s)));
    return dynamic_moving_load_response(model, axle, {h}, o).passage.rail_displacement_m;
  };
  const auto off = run(on_grid - delta, 0);
  const auto delayed = run(on_grid, delta / o.speed_m_s);
  CHECK(max_abs_difference(off, delayed) <= 1e-9 * max_abs(delayed));
  // And the delay matters at this size (the check sees a slip in it).
  CHECK(max_abs_difference(run(on_grid, 0), delayed) > 0.1 * max_abs(delayed));
}
