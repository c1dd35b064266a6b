// SPDX-License-Identifier: BSD-3-Clause
// The soil side of the 2.5-D model at ω → 0 against the static closed
// forms: the layered soil's kernel against Boussinesq's, and a load moving
// slowly on the bare half-space (no track) against Boussinesq's point load
// and its mean over the strip; then the same steady field's growth as the
// load's speed approaches the Rayleigh speed (Eason 1965).
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <numbers>

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <railvib/soil/layered_soil.hpp>
#include <railvib/soil/track_soil.hpp>

#include "support/soil_layers.hpp"

using namespace railvib;
using railvib::testing::layer_of_shear_speed;
using soil::Complex;

namespace {

constexpr double kPi = std::numbers::pi;

// Shear modulus with the hysteretic damping, μ(1 + 2iβ) (DESIGN §3).
Complex complex_shear_modulus(const soil::Layer& l) {
  return l.E_pa / (2 * (1 + l.nu)) * Complex(1, 2 * l.damping);
}

// The steady vertical displacement abreast of a unit point load (b = 0) or
// a unit load spread over the strip's width b, moving at v along x on the
// bare soil: U(0, y) = (1/π) ∫_0^∞ Re H(k, kv; y) dk (real field, H(−k, −ω)
// = conj H). Boost's adaptive Gauss–Kronrod over panels [0, 60/y] (H ~
// e^{−ky}); the log-singular k → 0 end is not evaluated by the rule.
double steady_displacement(const std::vector<soil::Layer>& ground, double v, double b, double y, double tolerance = 1e-6) {
  auto h = [&](double k) {
    return soil::line_flexibility(ground, k, k * v, b, soil::StripCondition::mean, {y}, 1e-5).receivers[0].real();
  };
  using GK = boost::math::quadrature::gauss_kronrod<double, 15>;
  double u = 0, a = 0;
  for (double c : {0.01 / y, 0.1 / y, 1 / y, 4 / y, 15 / y, 60 / y}) {
    u += GK::integrate(h, a, c, 8, tolerance);
    a = c;
  }
  return u / kPi;
}

}  // namespace

TEST_CASE("layered soil kernel at omega to 0: Boussinesq's (1 - nu) / (mu k), also through identical layers", "[fast][moving_load]") {
  // Boussinesq: u_z(r) = (1 − ν) P / (2π μ r), whose Hankel transform in the
  // kernel's normalisation, u_z = (1/2π) ∫ G_zz J0(kr) k dk, is
  // G_zz = (1 − ν)/(μ k) (∫_0^∞ J0(kr) dk = 1/r); with hysteretic damping μ
  // is complex (correspondence principle). The same soil cut into identical
  // layers runs the layer matrices and their assembly, not just the
  // half-space's.
  const soil::Layer hs = layer_of_shear_speed(100, 1.0 / 3, 1800, 0.05);
  const std::vector<std::vector<soil::Layer>> soils{
      {hs}, {layer_of_shear_speed(100, 1.0 / 3, 1800, 0.05, 0.7), layer_of_shear_speed(100, 1.0 / 3, 1800, 0.05, 2.5), hs}};
  const Complex g_ref = (1 - hs.nu) / complex_shear_modulus(hs);
  const double omega = 2 * kPi * 0.01;
  for (const auto& ground : soils) {
    const soil::LayeredSoil s(ground, omega);
    for (double k : {0.05, 0.5, 5.0, 50.0}) {
      const Complex g = s.kernel(k).zz * k;
      const double dynamic = std::pow(omega / (k * 100), 2);  // O((ω/(k c_s))²), the terms ω adds
      INFO(ground.size() << " layers, k " << k << " rad/m: k G_zz " << g << ", Boussinesq " << g_ref << ", relative difference "
                         << std::abs(g - g_ref) / std::abs(g_ref) << ", (omega/(k c_s))^2 " << dynamic);
      // 3 (ω/(k c_s))² (1.6e-4 at k = 0.05 rad/m) plus 1e-5, the kernel's
      // rounding (measured 1.6e-6 at k = 50 rad/m); the measured differences at
      // small k are 0.73 (ω/(k c_s))², the expected order.
      CHECK(std::abs(g - g_ref) < (3 * dynamic + 1e-5) * std::abs(g_ref));
    }
  }
}

TEST_CASE("slow load on the bare half-space: Boussinesq's point load and its mean over the strip", "[fast][moving_load]") {
  // v = 0.01 c_R: quasi-static (the dynamic terms are O((v/c_s)²) = 1e-4).
  // Point load (b = 0) at y: (1 − ν) / (2π μ y); over the strip, the mean of
  // Boussinesq across |y'| < b/2: (1 − ν)/(2π μ b) · ln((y + b/2)/(y − b/2)).
  // The field is the real part of the complex-modulus answer, Re[1/μ*] at μ* =
  // μ(1 + 2iβ) (hysteretic damping holds at ω → 0).
  const soil::Layer hs = layer_of_shear_speed(100, 1.0 / 3, 1800, 0.05);
  const double cR = soil::rayleigh_speed_m_s(hs), y = 3.0, b = 2.6;
  const double mu_inverse = (1.0 / complex_shear_modulus(hs)).real();
  const double point = (1 - hs.nu) * mu_inverse / (2 * kPi * y);
  const double strip = (1 - hs.nu) * mu_inverse / (2 * kPi * b) * std::log((y + b / 2) / (y - b / 2));
  const double u_point = steady_displacement({hs}, 0.01 * cR, 0, y);
  const double u_strip = steady_displacement({hs}, 0.01 * cR, b, y);
  INFO("point: " << u_point << " against " << point << "; strip: " << u_strip << " against " << strip);
  // 3e-4 (measured 3e-5): k_y integrals at 1e-5, the k integral at 1e-6 (Boost's estimate),
  // the dynamic terms 1e-4, and the range beyond 60/y, e^{−60}.
  CHECK(u_point == Approx(point).epsilon(3e-4));
  CHECK(u_strip == Approx(strip).epsilon(3e-4));
}

TEST_CASE("load moving on the bare half-space: the steady displacement grows towards the Rayleigh speed", "[slow][moving_load]") {
  // Eason (1965, Int. J. Eng. Sci. 2) and Frýba (1972, ch. 18): the steady
  // surface displacement under a load moving below c_R grows with v and
  // becomes unbounded at c_R (undamped). Checked at 3 m from the path:
  // strictly increasing over 0.5–0.95 c_R, above the static value from the
  // start, and at 0.95 c_R at least twice the static value (the undamped
  // growth of Eason's solution is ∝ (1 − v²/c_R²)^{-1/2}-like near c_R;
  // damping β = 0.05 caps it, so the factor 2 is a floor, not a fit).
  const soil::Layer hs = layer_of_shear_speed(100, 1.0 / 3, 1800, 0.05);
  const double cR = soil::rayleigh_speed_m_s(hs), y = 3.0;
  const double u0 = steady_displacement({hs}, 0.01 * cR, 0, y);
  double last = u0;
  for (double ratio : {0.5, 0.8, 0.9, 0.95}) {
    // 1e-4 is enough here: neighbouring speeds differ by ≥ 15 %.
    const double u = steady_displacement({hs}, ratio * cR, 0, y, 1e-4);
    INFO("v/c_R " << ratio << ": " << u << " m/N (static " << u0 << ")");
    CHECK(u > last);
    last = u;
  }
  CHECK(last > 2 * u0);
}
