// SPDX-License-Identifier: BSD-3-Clause
// The soil side of the 2.5-D model, line_flexibility (a k_y integral of the
// layered soil's Hankel kernel), against a second method: the direct
// superposition along the line of the point-load Green's functions of
// greens.hpp (Hankel integrals with J0, another code path),
//   H(k_x, ω; y) = ∫ G(√(x² + y²), ω) e^{i k_x x} dx,
// the x integral done numerically here after subtracting the top layer's
// static 1/r field, whose transform is the textbook ∫ cos(kx)/√(x²+y²) dx =
// 2 K0(k y) (Gradshteyn & Ryzhik 3.754.2). For a moving load, ω = k_x v.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include <map>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/bessel.hpp>

#include <railvib/soil/greens.hpp>
#include <railvib/soil/moving_load.hpp>
#include <railvib/soil/track_soil.hpp>

#include "support/soil_layers.hpp"

using namespace railvib;
using railvib::testing::layer_of_shear_speed;
using soil::Complex;

namespace {

constexpr double kPi = std::numbers::pi;

// ∫ G(√(x²+y²)) cos(kx) dx over the whole line, point loads (strip width 0).
Complex superposition(const std::vector<soil::Layer>& layers, double k, double omega, double y, double x_max) {
  const soil::LayeredSoil s(layers, omega);
  const Complex zs = s.zz_static();
  const double dr = 0.02, r0 = y;
  const double r_max = std::hypot(x_max, y) + 4 * dr;
  const auto n = static_cast<std::size_t>((r_max - r0) / dr) + 4;
  const auto g = soil::surface_response_grid(s, {}, r0, dr, n, 1e-8);
  auto residual = [&](double r) {  // G − zs/(2πr), 4-point Lagrange in r
    const double t = (r - r0) / dr;
    const auto i = std::min(static_cast<std::size_t>(std::max(1.0, std::floor(t))), n - 3);
    const double u = t - static_cast<double>(i);
    const double w[4] = {-u * (u - 1) * (u - 2) / 6, (u + 1) * (u - 1) * (u - 2) / 2, -(u + 1) * u * (u - 2) / 2,
                         (u + 1) * u * (u - 1) / 6};
    Complex v = 0;
    for (int j = 0; j < 4; ++j) {
      const double rj = r0 + static_cast<double>(i + j - 1) * dr;
      v += w[j] * (g[i + j - 1] - zs / (2 * kPi * rj));
    }
    return v;
  };
  const double dx = 0.01;
  const auto m = static_cast<std::size_t>(x_max / dx);
  Complex sum = 0;
  for (std::size_t j = 0; j <= m; ++j) {  // Simpson on [0, x_max]
    const double x = static_cast<double>(j) * dx;
    const double wgt = (j == 0 || j == m) ? 1 : (j % 2 == 1 ? 4 : 2);
    sum += wgt * residual(std::hypot(x, y)) * std::cos(k * x);
  }
  return 2.0 * sum * dx / 3.0 + zs * boost::math::cyl_bessel_k(0, k * y) / kPi;
}

}  // namespace

TEST_CASE("line flexibility, inverse over k_x at a fixed frequency: the point and segment responses of greens.hpp", "[slow][moving_load]") {
  // (1/π) ∫_0^∞ H(k_x, ω; y) dk_x is the response at (0, y) to a unit load
  // at the origin (b = 0) or spread uniformly over the segment |y'| < b/2
  // across the track (b > 0): the Hankel route's point Green's function at
  // r = y, or its mean over the segment (Gauss–Legendre). The k_x integral
  // (Boost's adaptive Gauss–Kronrod) crosses the Rayleigh pole's square-root
  // peak at k_x = k_R and the body-wave branch points.
  const std::vector<soil::Layer> soils[2] = {{layer_of_shear_speed(100, 1.0 / 3, 1800, 0.05)},
                                            {layer_of_shear_speed(80, 0.3, 1800, 0.05, 3.0), layer_of_shear_speed(250, 0.3, 2000, 0.05)}};
  const double omega = 2 * kPi * 10;
  for (const auto& ground : soils) {
    const soil::LayeredSoil s(ground, omega);
    std::vector<double> breaks{0.0};
    for (double kb : s.branch_points()) breaks.push_back(kb);
    for (const auto& l : ground) breaks.push_back(soil::rayleigh_wavenumber(l, omega));
    // A point at 3 m on the half-space; a segment (the strip) to 10 m on the layers.
    for (double b : {ground.size() == 1 ? 0.0 : 2.6}) {
      for (double y : {ground.size() == 1 ? 3.0 : 10.0}) {
        std::map<double, Complex> memo;
        auto H = [&](double kx) {
          auto it = memo.find(kx);
          if (it != memo.end()) return it->second;
          const Complex v = soil::line_flexibility(ground, kx, omega, b, soil::StripCondition::mean, {y}, 1e-6).receivers[0];
          return memo[kx] = v;
        };
        auto edges = breaks;
        edges.push_back(60 / y);  // H ~ e^{−k_x y}
        std::sort(edges.begin(), edges.end());
        Complex u = 0;
        for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
          const double a = edges[i], c = edges[i + 1];
          if (!(c > a + 1e-12)) continue;
          using GK = boost::math::quadrature::gauss_kronrod<double, 15>;
          const double re = GK::integrate([&](double k) { return H(k).real(); }, a, c, 8, 1e-4);
          const double im = GK::integrate([&](double k) { return H(k).imag(); }, a, c, 8, 1e-4);
          u += Complex(re, im) / kPi;
        }
        Complex ref = 0;
        if (b == 0) {
          ref = soil::surface_response(s, {}, {y}, false, 1e-9).uz[0];
        } else {
          const boost::math::quadrature::gauss<double, 20> gl;
          std::vector<double> r;
          for (double x : gl.abscissa()) {
            r.push_back(y + b / 2 * x);
            if (x > 0) r.push_back(y - b / 2 * x);
          }
          const auto g = soil::surface_response(s, {}, r, false, 1e-9).uz;
          std::size_t j = 0;
          for (std::size_t i = 0; i < gl.abscissa().size(); ++i) {
            const double w = gl.weights()[i];
            ref += 0.5 * w * g[j++];
            if (gl.abscissa()[i] > 0) ref += 0.5 * w * g[j++];
          }
        }
        INFO("layers " << ground.size() << ", b " << b << " m, y " << y << " m: inverse " << u << ", greens " << ref);
        // 1e-3: the k_y integrals are set to 1e-6 and the k_x integral to
        // 1e-4 (Boost's estimate, pessimistic for smooth integrands), the Hankel route's accuracy near the source is ~1e-5 of the
        // near field (docs/soil.md), and the remainder beyond 60/y is e^{−60}.
        CHECK(std::abs(u - ref) < 1e-3 * std::abs(ref));
      }
    }
  }
}

TEST_CASE("line flexibility of a half-space under a fast moving load: k_y integral vs superposition of point Green's functions", "[fast][moving_load]") {
  // Above the Rayleigh speed the load radiates (the pole at k_y² = k_R² − k²
  // is on the k_y path); the damped waves decay within x_max, so the direct
  // superposition along the line converges.
  const std::vector<soil::Layer> hs{layer_of_shear_speed(100, 1.0 / 3, 1800, 0.05)};
  const double cR = soil::rayleigh_speed_m_s(hs[0]);
  const double k = 2.0, omega = k * 1.5 * cR;
  const double x_max = 20 / (0.05 * omega / cR) + 50;  // e^{−20} left
  const auto h = soil::line_flexibility(hs, k, omega, 0, soil::StripCondition::mean, {3.0}, 1e-8);
  const Complex ref = superposition(hs, k, omega, 3.0, x_max);
  INFO("k_y integral " << h.receivers[0] << ", superposition " << ref);
  // 1 %: the superposition integrates the Hankel route's far field, whose
  // error is ~1e-5 of the near-field scale at every distance (docs/soil.md),
  // over ~200 m (measured 0.44 %).
  CHECK(std::abs(h.receivers[0] - ref) < 1e-2 * std::abs(ref));
}


TEST_CASE("track on a soft half-space: the rail deflection grows as the train approaches the Rayleigh speed", "[fast][moving_load]") {
  // Dieterman & Metrikine (1996, Eur. J. Mech. A 15) and Sheng et al. (2004):
  // the steady deflection under a load moving along a track on a half-space
  // grows with v towards a critical speed just below c_R. Checked: strictly
  // increasing over 0.3–0.9 c_R, and at 0.9 c_R above the low-speed value by
  // more than the 5 % a quasi-static answer could drift by (grid, taper).
  propagation::MovingLoadOptions o;
  soil::TrackSoilModel m;
  m.soil = {layer_of_shear_speed(60, 1.0 / 3, 1800, 0.05)};  // peat-like, c_R ≈ 56 m/s
  const double cR = soil::rayleigh_speed_m_s(m.soil[0]);
  o.f_max_hz = 40;
  double last = 0, first = 0;
  for (double ratio : {0.3, 0.6, 0.8, 0.9}) {
    o.speed_m_s = ratio * cR;
    const auto r = propagation::moving_load_response(m, {{0.0, 100e3}}, o);
    double w = 0;
    for (double u : r.rail_displacement_m) w = std::max(w, std::abs(u));
    INFO("v/cR " << ratio << ": rail " << w << " m");
    CHECK(w > last);
    if (first == 0) first = w;
    last = w;
  }
  CHECK(last > 1.05 * first);
}
