// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Bessel J0 and J1 of real argument for the wavenumber integrals
// (greens.cpp), to ≤ 1e-12 absolute against Boost.Math
// (tests/soil/bessel_test.cpp, 0 ≤ x ≤ 2e4):
//  - x < 25: Boost.Math's double-precision kernels (rational minimax fits),
//    called without the public cyl_bessel_j front end, which beyond x ≈ 50
//    switches to a generic asymptotic about 9x dearer;
//  - x ≥ 25: Hankel's asymptotic expansion, Abramowitz & Stegun 9.2.5 with
//    9.2.9–10, J_ν(x) = √(2/(πx)) (P cos χ − Q sin χ), χ = x − (ν/2 + 1/4)π,
//    P = Σ (−1)^k a_2k u^2k, Q = Σ (−1)^k a_2k+1 u^2k+1, u = 1/x,
//    a_k(ν) = Π_{j≤k} (4ν² − (2j−1)²) / (k! 8^k), terms to a_9: the first
//    omitted, a_10 u¹⁰ √(2/(πx)), is 1.8e-13 (ν = 0) and 2.0e-13 (ν = 1) at
//    x = 25 and smaller beyond. One sincos and a few multiply-adds: the cost
//    of the Numerical-Recipes fits this replaces, with Boost's kernels this
//    loop would be ~2x dearer at large x (docs/benchmarks.md).
// The a_k are generated from that formula (hankel_coefficients), not typed.
// The grid's vectorised loop (hankel_rows.hpp) takes the same series with
// other truncations: to a_13 from x = 16, to a_7 from x = 35.
#include <cmath>
#include <numbers>

#include <boost/math/special_functions/detail/bessel_j0.hpp>
#include <boost/math/special_functions/detail/bessel_j1.hpp>

namespace railvib::soil::detail {

/// The signed coefficients of P and Q in u² (A&S 9.2.9–10) to a_N:
/// p[m] = (−1)^m a_2m, q[m] = (−1)^m a_2m+1, by a_k = a_{k−1} (4ν² − (2k−1)²) / (8k).
template <int Nu, int N>
struct HankelCoefficients {
  double p[N / 2 + 1];
  double q[(N + 1) / 2];
};

template <int Nu, int N>
constexpr HankelCoefficients<Nu, N> hankel_coefficients() {
  HankelCoefficients<Nu, N> c{};
  double a = 1;
  for (int k = 0; k <= N; ++k) {
    if (k > 0) a *= (4.0 * Nu * Nu - (2.0 * k - 1) * (2.0 * k - 1)) / (8.0 * k);
    const double sign = (k / 2) % 2 == 0 ? 1.0 : -1.0;
    if (k % 2 == 0) c.p[k / 2] = sign * a;
    else c.q[k / 2] = sign * a;
  }
  return c;
}

/// P, Q of J_ν's Hankel expansion to a_N at u = 1/x, by Horner in u²; T is
/// double or a GCC vector of doubles (the same operations lane by lane).
template <int Nu, int N, class T>
inline void hankel_pq(const T& u, T& p, T& q) {
  static_assert(N >= 3);
  static constexpr auto c = hankel_coefficients<Nu, N>();
  constexpr int mp = N / 2, mq = (N - 1) / 2;
  const T u2 = u * u;
  p = u2 * c.p[mp] + c.p[mp - 1];
  for (int m = mp - 2; m >= 0; --m) p = p * u2 + c.p[m];
  q = u2 * c.q[mq] + c.q[mq - 1];
  for (int m = mq - 2; m >= 0; --m) q = q * u2 + c.q[m];
  q = q * u;
}

inline constexpr double kHankelFrom = 25;

struct HankelPQ {
  double p, q;
};

/// hankel_pq for one double.
template <int Nu, int N>
inline HankelPQ hankel_pq_at(double u) {
  HankelPQ r;
  hankel_pq<Nu, N>(u, r.p, r.q);
  return r;
}

/// P, Q of J0's Hankel expansion at u = 1/x (x ≥ 25 for 1e-12).
inline HankelPQ hankel_pq_j0(double u) { return hankel_pq_at<0, 9>(u); }

/// The same to a₇ only, for x ≥ 35 (the first omitted term, a₈ u⁸ √(2/(πx)),
/// is 3.6e-13 there): the grid's inner loop, where each term costs.
inline constexpr double kHankelShortFrom = 35;
inline constexpr int kHankelShortTerms = 7;
inline HankelPQ hankel_pq_j0_short(double u) { return hankel_pq_at<0, kHankelShortTerms>(u); }

/// The same to a₁₃, for x ≥ 16 (the first omitted term, a₁₄ u¹⁴ √(2/(πx)),
/// is 3.3e-13 there; 1.9e-13 measured): the grid's loop takes it over Boost's kernel on
/// 16 ≤ x < 35, where vectorised multiply-adds are cheaper than a call.
inline constexpr double kHankelLongFrom = 16;
inline constexpr int kHankelLongTerms = 13;
inline HankelPQ hankel_pq_j0_long(double u) { return hankel_pq_at<0, kHankelLongTerms>(u); }

/// P, Q of J1's Hankel expansion at u = 1/x (x ≥ 25 for 1e-12).
inline HankelPQ hankel_pq_j1(double u) { return hankel_pq_at<1, 9>(u); }

inline double bessel_j0(double x) {
  const double ax = std::fabs(x);
  if (ax < kHankelFrom) return boost::math::detail::bessel_j0(ax);
  // cos(x − π/4) = (cos x + sin x)/√2, sin(x − π/4) = (sin x − cos x)/√2.
  const double s = std::sin(ax), c = std::cos(ax);
  const double u = 1 / ax;
  const auto pq = hankel_pq_j0(u);
  return std::sqrt(u) * std::numbers::inv_sqrtpi * (pq.p * (c + s) - pq.q * (s - c));
}

inline double bessel_j1(double x) {
  const double ax = std::fabs(x);
  double r;
  if (ax < kHankelFrom) {
    r = boost::math::detail::bessel_j1(ax);
  } else {
    // cos(x − 3π/4) = (sin x − cos x)/√2, sin(x − 3π/4) = −(sin x + cos x)/√2.
    const double s = std::sin(ax), c = std::cos(ax);
    const double u = 1 / ax;
    const auto pq = hankel_pq_j1(u);
    r = std::sqrt(u) * std::numbers::inv_sqrtpi * (pq.p * (s - c) + pq.q * (s + c));
  }
  return x < 0 ? -r : r;
}

}  // namespace railvib::soil::detail
