// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/soil/greens.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <railvib/core/error.hpp>
#include <railvib/core/parallel.hpp>

#include <railvib/core/cpu_features.hpp>
#include "bessel.hpp"
#include "hankel_rows.hpp"
#include "quadrature.hpp"

namespace railvib::soil {

namespace {

using detail::bessel_j0;
using detail::bessel_j1;
constexpr double kPi = std::numbers::pi;

double disc_factor(double k, double a) {
  const double x = k * a;
  if (x < 1e-4) return 1 - x * x / 8;
  return 2 * bessel_j1(x) / x;
}

// Static field of the top layer for a unit total load (zz = (1 − ν)/μ*).
Complex static_uz(const Source& s, Complex zz, double r) {
  switch (s.shape) {
    case LoadShape::point: return zz / (2 * kPi * r);
    case LoadShape::disc: {
      const double a = s.radius_m;
      const double q = 1 / (kPi * a * a);
      if (r <= a) return 2.0 * zz * q * a * std::comp_ellint_2(r / a) / kPi;
      const double m = a / r;
      return 2.0 * zz * q * r * (std::comp_ellint_2(m) - (1 - m * m) * std::comp_ellint_1(m)) / kPi;
    }
    case LoadShape::disc_mean: {
      const double x = s.radius_m * s.radius_m / (r * r);
      return zz / (2 * kPi * r) * (1 + x / 4 + 15 * x * x / 64);
    }
  }
  return 0;
}

Complex static_ur(const Source& s, Complex rz, double r) {
  if (s.shape == LoadShape::disc && r < s.radius_m) {
    const double q = 1 / (kPi * s.radius_m * s.radius_m);
    return rz * q * r / 2.0;
  }
  return rz / (2 * kPi * r);
}

// Mean of e^{−α|x − c|} over a disc of radius a at distance r from c
// (Gauss–Legendre in radius and angle); the spatial field of the second
// subtracted term c3 k (k² + α²)^{-3/2} S(k) is c3/(2πα) times this.
double disc_mean_exp(double alpha, double a, double r) {
  static constexpr double x8[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static constexpr double w8[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  double sum = 0;
  for (int i = 0; i < 8; ++i) {
    const double xr = i < 4 ? -x8[3 - i] : x8[i - 4];
    const double wr = i < 4 ? w8[3 - i] : w8[i - 4];
    const double rho = 0.5 * a * (1 + xr);
    for (int j = 0; j < 16; ++j) {
      const int jj = j % 8;
      const double xt = jj < 4 ? -x8[3 - jj] : x8[jj - 4];
      const double wt = jj < 4 ? w8[3 - jj] : w8[jj - 4];
      const double th = 0.5 * kPi * (1 + xt) * 0.5 + (j >= 8 ? 0.5 * kPi : 0.0);
      const double d = std::sqrt(r * r + rho * rho - 2 * r * rho * std::cos(th));
      sum += wr * wt * std::exp(-alpha * d) * rho;
    }
  }
  // ∫0^a 2ρ/a² dρ ∫0^π dθ/π with the two Jacobians (a/2, π/4).
  return sum * (a / 2) * (kPi / 4) * 2 / (a * a) / kPi;
}

// The grid's Hankel rows (hankel_rows.hpp), built twice, default and AVX2
// (no FMA: the same arithmetic lane by lane, so the same bits): from
// x = 16 with P, Q to a₁₃, from x = 35 to a₇.
void hankel_row_default(const detail::HankelRow& h, std::size_t begin, std::size_t mid, std::size_t end) {
  detail::hankel_row<detail::kHankelLongTerms, detail::kHankelShortTerms>(h, begin, mid, end);
}
RAILVIB_TARGET("avx2") void hankel_row_avx2(const detail::HankelRow& h, std::size_t begin, std::size_t mid, std::size_t end) {
  detail::hankel_row<detail::kHankelLongTerms, detail::kHankelShortTerms>(h, begin, mid, end);
}

// Coefficient of k⁻³ in G_zz(k) − zz/k at large k (top layer), by
// Richardson extrapolation of two evaluations beyond the layering's reach.
Complex tail_coefficient(const LayeredSoil& soil, double k0) {
  const Complex zs = soil.zz_static();
  auto c = [&](double k) { return (soil.kernel(k).zz - zs / k) * k * k * k; };
  return (4.0 * c(2 * k0) - c(k0)) / 3.0;
}

}  // namespace

SurfaceResponse surface_response(const LayeredSoil& soil, const Source& source, const std::vector<double>& radii,
                                 bool radial, double tolerance) {
  const bool disc = source.shape != LoadShape::point;
  const double a = source.radius_m;
  if (disc && !(a > 0)) throw InputError("", "surface_response: disc radius must be > 0");
  if (!(tolerance > 0)) throw InputError("", "surface_response: tolerance must be > 0");
  if (radial && source.shape == LoadShape::disc_mean)
    throw InputError("", "surface_response: no radial component for a disc-to-disc mean");
  for (double r : radii) {
    if (!(r >= 0) || !std::isfinite(r) || (source.shape == LoadShape::point && r == 0))
      throw InputError("", "surface_response: distances must be > 0 for a point load, >= 0 for a disc");
  }
  SurfaceResponse out;
  out.uz.assign(radii.size(), 0.0);
  if (radial) out.ur.assign(radii.size(), 0.0);
  if (radii.empty()) return out;

  const double ks = soil.max_shear_wavenumber();
  const double h = soil.top_thickness_m();
  const double k_c = std::max(2 * ks, h > 0 ? 8 / h : 0.0);
  const Complex zs = soil.zz_static(), rs = soil.rz_static();

  std::vector<std::size_t> far, near;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    if (source.shape == LoadShape::disc_mean && radii[i] < 6 * a) near.push_back(i);
    else far.push_back(i);
  }

  auto shape = [&](double k) {
    switch (source.shape) {
      case LoadShape::point: return 1.0;
      case LoadShape::disc: return disc_factor(k, a);
      case LoadShape::disc_mean: {
        const double s = disc_factor(k, a);
        return s * s;
      }
    }
    return 1.0;
  };

  if (!far.empty()) {
    double r_min = radii[far[0]], r_max = r_min;
    for (auto i : far) {
      r_min = std::min(r_min, radii[i]);
      r_max = std::max(r_max, radii[i]);
    }
    // Second subtracted term c3 k (k² + α²)^{-3/2}: the remainder then decays
    // like k⁻⁵, so 6 k_s (and 10/h for the layering) is far enough.
    // α well below k_s so that c3 (k² + α²)^{-3/2} matches c3/k³ closely
    // (their difference is itself a k⁻⁵ term ∝ α²).
    const double alpha = 0.5 * ks;
    const double k0 = std::max(50 * ks, h > 0 ? 20 / h : 0.0);
    const Complex c3 = tail_coefficient(soil, k0);
    // The remainder is ~ (k_s/k)⁴ of the static kernel; cut where that,
    // reduced by the J0 oscillation at the smallest distance, is below the
    // tolerance. The layering's own terms decay like e^{−2kh}: 10/h.
    double m = 6;
    while (m * m * m * m * std::sqrt(std::max(1.0, m * ks * r_min)) < 1 / tolerance && m < 1e3) m *= 1.1;
    double k_end = std::max(m * ks, h > 0 ? 10 / h : 0.0);
    if (source.shape == LoadShape::disc && r_min < 4 * a) k_end = std::max(k_end, 10 / a);
    if (radial) k_end = std::max(k_end, 30 * ks);
    const double k_adapt = std::min(k_c, k_end);
    const detail::Nodes nodes = detail::wavenumber_nodes(soil, k_adapt, k_end, 4 * kPi / std::max(r_max, 1e-3));
    const std::size_t n = nodes.k.size();
    std::vector<Complex> fz(n), fr(radial ? n : 0);
    for (std::size_t j = 0; j < n; ++j) {
      const double k = nodes.k[j];
      const double wt = nodes.w[j] * shape(k) * k / (2 * kPi);
      const double q = k * k + alpha * alpha;
      fz[j] = (nodes.g[j].zz - zs / k - c3 / (q * std::sqrt(q))) * wt;
      if (radial) fr[j] = (nodes.g[j].rz - rs / k) * wt;
    }
    for (auto i : far) {
      const double r = radii[i];
      Complex sz = 0, sr = 0;
      for (std::size_t j = 0; j < n; ++j) {
        const double kr = nodes.k[j] * r;
        sz += fz[j] * bessel_j0(kr);
        if (radial) sr += fr[j] * bessel_j1(kr);
      }
      double e = 0;
      switch (source.shape) {
        case LoadShape::point: e = std::exp(-alpha * r); break;
        case LoadShape::disc: e = disc_mean_exp(alpha, a, r); break;
        case LoadShape::disc_mean: e = disc_mean_exp(alpha, a * std::numbers::sqrt2, r); break;
      }
      out.uz[i] = sz + static_uz(source, zs, r) + c3 * e / (2 * kPi * alpha);
      if (radial) out.ur[i] = sr + static_ur(source, rs, r);
    }
  }

  if (!near.empty()) {
    double r_max = 0;
    for (auto i : near) r_max = std::max(r_max, radii[i]);
    const double k_end = 80 / a;
    const detail::Nodes nodes =
        detail::wavenumber_nodes(soil, std::min(k_c, k_end), k_end, 4 * kPi / std::max(r_max, 2 * a));
    const std::size_t n = nodes.k.size();
    std::vector<Complex> fz(n);
    for (std::size_t j = 0; j < n; ++j) {
      const double k = nodes.k[j];
      fz[j] = nodes.g[j].zz * nodes.w[j] * shape(k) * k / (2 * kPi);
    }
    // Tail beyond k_end at r = 0: G k → zs and S² → 4/(π (ka)³) on average.
    const Complex tail = zs / (kPi * kPi * a * a * a * k_end * k_end);
    for (auto i : near) {
      const double r = radii[i];
      Complex sz = 0;
      for (std::size_t j = 0; j < n; ++j) sz += fz[j] * bessel_j0(nodes.k[j] * r);
      out.uz[i] = sz + (r == 0 ? tail : Complex(0));
    }
  }
  return out;
}

std::vector<Complex> surface_response_grid(const LayeredSoil& soil, const Source& source, double r0, double dr,
                                           std::size_t count, double tolerance) {
  if (source.shape == LoadShape::disc_mean) throw InputError("", "surface_response_grid: point or disc loads only");
  if (!(r0 > 0) || !(dr > 0) || count == 0) throw InputError("", "surface_response_grid: needs r0 > 0, dr > 0, count > 0");
  const double a = source.radius_m;
  if (source.shape == LoadShape::disc && !(a > 0)) throw InputError("", "surface_response_grid: disc radius must be > 0");
  const double ks = soil.max_shear_wavenumber();
  const double h = soil.top_thickness_m();
  const double k_c = std::max(2 * ks, h > 0 ? 8 / h : 0.0);
  const Complex zs = soil.zz_static();
  const double r_min = r0, r_max = r0 + dr * static_cast<double>(count - 1);
  const double alpha = 0.5 * ks;
  const Complex c3 = tail_coefficient(soil, std::max(50 * ks, h > 0 ? 20 / h : 0.0));
  double m = 6;
  while (m * m * m * m * std::sqrt(std::max(1.0, m * ks * r_min)) < 1 / tolerance && m < 1e3) m *= 1.1;
  double k_end = std::max(m * ks, h > 0 ? 10 / h : 0.0);
  if (source.shape == LoadShape::disc && r_min < 4 * a) k_end = std::max(k_end, 10 / a);
  const detail::Nodes nodes = detail::wavenumber_nodes(soil, std::min(k_c, k_end), k_end, 5 * kPi / r_max);

  std::vector<double> inv_r(count), inv_sqrt_r(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double r = r0 + dr * static_cast<double>(i);
    inv_r[i] = 1 / r;
    inv_sqrt_r[i] = 1 / std::sqrt(r);
  }
  std::vector<Complex> sum(count, 0.0);
  std::vector<double> sum_re(count, 0.0), sum_im(count, 0.0);
  for (std::size_t j = 0; j < nodes.k.size(); ++j) {
    const double k = nodes.k[j];
    const double q = k * k + alpha * alpha;
    const double shape = source.shape == LoadShape::disc ? disc_factor(k, a) : 1.0;
    const Complex f = (nodes.g[j].zz - zs / k - c3 / (q * std::sqrt(q))) * (nodes.w[j] * shape * k / (2 * kPi));
    // J0(x) by Boost's kernel below x = 16, then by the vectorised Hankel
    // rows: x grows with i, so each form takes one contiguous run.
    auto x_at = [&](std::size_t i) { return k * (r0 + dr * static_cast<double>(i)); };
    std::size_t i = 0;
    for (; i < count && x_at(i) < detail::kHankelLongFrom; ++i) sum[i] += f * bessel_j0(x_at(i));
    if (i == count) continue;
    std::size_t i_short = i;
    while (i_short < count && x_at(i_short) < detail::kHankelShortFrom) ++i_short;
    const detail::HankelRow row{k, r0, dr, f.real(), f.imag(), inv_r.data(), inv_sqrt_r.data(), sum_re.data(), sum_im.data()};
    if (numeric::cpu_has_avx2()) hankel_row_avx2(row, i, i_short, count);
    else hankel_row_default(row, i, i_short, count);
  }
  for (std::size_t i = 0; i < count; ++i) {
    sum[i] += Complex(sum_re[i], sum_im[i]);
    const double r = r0 + dr * static_cast<double>(i);
    // Disc mean of e^{−αρ} beyond 3a: f + (a²/8)∇²f, ∇²f = (α² − α/r) f in the plane.
    double e = std::exp(-alpha * r);
    if (source.shape == LoadShape::disc) e = r > 3 * a ? e * (1 + a * a / 8 * (alpha * alpha - alpha / r)) : disc_mean_exp(alpha, a, r);
    sum[i] += static_uz(source, zs, r) + c3 * e / (2 * kPi * alpha);
  }
  return sum;
}

double evaluated_frequency_hz(double f_hz) { return std::max(f_hz, 1e-3); }

std::vector<Complex> point_greens_table(const std::vector<Layer>& layers, const std::vector<double>& f_hz,
                                        const std::vector<double>& r, int threads) {
  std::vector<Complex> out(f_hz.size() * r.size());
  if (out.empty()) return out;
  // Interleaved: the cost grows with frequency.
  parallel_for(f_hz.size(), worker_count(threads, f_hz.size()), Schedule::interleaved, [&](std::size_t i, int) {
    const LayeredSoil soil(layers, 2 * kPi * evaluated_frequency_hz(f_hz[i]));
    // Tighter than the default: the table is cheap and its far, damped
    // values are small against the near-field scale the tolerance measures.
    const auto u = surface_response(soil, Source{}, r, false, 1e-7).uz;
    std::copy(u.begin(), u.end(), out.begin() + static_cast<std::ptrdiff_t>(i * r.size()));
  });
  return out;
}

}  // namespace railvib::soil
