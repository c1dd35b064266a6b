// SPDX-License-Identifier: BSD-3-Clause
// The wavenumber integrals' J0, J1 and J0's Hankel P, Q against Boost.Math's
// public cyl_bessel_j evaluated in long double (64-bit mantissa; its own
// error there is ~1e-18, far below the 1e-12 checked), over the arguments
// k r of greens.cpp: k up to ~1e3 k_s, r up to 100 m, so kr up to a few
// thousand; 2e4 leaves margin.
#include <cmath>
#include <numbers>

#include <boost/math/special_functions/bessel.hpp>
#include <catch2/catch.hpp>

#include <railvib/core/cpu_features.hpp>

#include "../../core/soil/src/bessel.hpp"
#include "../../core/soil/src/hankel_rows.hpp"

namespace {

long double reference_j(int n, double x) { return boost::math::cyl_bessel_j(n, static_cast<long double>(x)); }

// 1e-12 absolute: the requirement (the values are O(1) at most).
constexpr double kTolerance = 1e-12;

}  // namespace

TEST_CASE("J0, J1 of the wavenumber integrals agree with Boost.Math to 1e-12 absolute", "[fast][soil]") {
  using railvib::soil::detail::bessel_j0;
  using railvib::soil::detail::bessel_j1;
  double worst0 = 0, worst1 = 0;
  auto check = [&](double x) {
    worst0 = std::max(worst0, static_cast<double>(std::fabs(bessel_j0(x) - reference_j(0, x))));
    worst1 = std::max(worst1, static_cast<double>(std::fabs(bessel_j1(x) - reference_j(1, x))));
  };
  for (double x = 0; x < 100; x += 0.00731) check(x);  // the rational fits' ranges and their joins at 4 and 8
  for (double x = 100; x < 2e4; x += 0.0937) check(x);
  for (double x : {7.999999999, 8.0, 8.000000001, 1e-300, 1e-8, -3.5}) check(x);
  INFO("max |J0 error| " << worst0 << ", max |J1 error| " << worst1);
  CHECK(worst0 <= kTolerance);
  CHECK(worst1 <= kTolerance);
  // Odd and even parity (x < 0 occurs for no wavenumber, but the kernels define it).
  CHECK(bessel_j1(-2.5) == -bessel_j1(2.5));
  CHECK(bessel_j0(-2.5) == bessel_j0(2.5));
}

TEST_CASE("Hankel's P, Q of J0 give J0 to 1e-12 from their branch points (25, the grid's forms from 16 and 35)", "[fast][soil]") {
  using railvib::soil::detail::HankelPQ;
  auto worst_from = [](double x0, HankelPQ (*pq_of)(double)) {
    double worst = 0;
    for (double x = x0; x < 2e4; x += 0.0613) {
      const auto pq = pq_of(1 / x);
      const double phi = x - std::numbers::pi / 4;
      const double j0 = std::sqrt(2 / (std::numbers::pi * x)) * (pq.p * std::cos(phi) - pq.q * std::sin(phi));
      worst = std::max(worst, static_cast<double>(std::fabs(j0 - reference_j(0, x))));
    }
    return worst;
  };
  const double full = worst_from(railvib::soil::detail::kHankelFrom, railvib::soil::detail::hankel_pq_j0);
  const double short_form = worst_from(railvib::soil::detail::kHankelShortFrom, railvib::soil::detail::hankel_pq_j0_short);
  const double long_form = worst_from(railvib::soil::detail::kHankelLongFrom, railvib::soil::detail::hankel_pq_j0_long);
  INFO("max |J0 error| " << full << " (to a9 from 25), " << short_form << " (to a7 from 35), " << long_form << " (to a13 from 16)");
  CHECK(full <= kTolerance);
  CHECK(short_form <= kTolerance);
  CHECK(long_form <= kTolerance);
  // Below 25 the truncated series is not good to 1e-12: the branch point is needed.
  const double x = 12;
  const auto pq = railvib::soil::detail::hankel_pq_j0(1 / x);
  const double j0 = std::sqrt(2 / (std::numbers::pi * x)) * (pq.p * std::cos(x - std::numbers::pi / 4) - pq.q * std::sin(x - std::numbers::pi / 4));
  CHECK(std::fabs(j0 - reference_j(0, x)) > kTolerance);
}

namespace {

using railvib::soil::detail::HankelRow;
using railvib::soil::detail::kHankelLongTerms;
using railvib::soil::detail::kHankelShortTerms;

// The grid's two builds, as greens.cpp makes them.
void rows_default(const HankelRow& h, std::size_t i_long, std::size_t i_short, std::size_t end) {
  railvib::soil::detail::hankel_row<kHankelLongTerms, kHankelShortTerms>(h, i_long, i_short, end);
}
RAILVIB_TARGET("avx2") void rows_avx2(const HankelRow& h, std::size_t i_long, std::size_t i_short, std::size_t end) {
  railvib::soil::detail::hankel_row<kHankelLongTerms, kHankelShortTerms>(h, i_long, i_short, end);
}

}  // namespace

TEST_CASE("The grid's Hankel rows give f J0(k r) to 1e-12 over long rows, the same bits in both builds", "[fast][soil]") {
  using railvib::soil::detail::kHankelLongFrom;
  using railvib::soil::detail::kHankelShortFrom;
  // Distances to 120 m in 1 cm steps (the footprint tables: dr ≤ λ/20, a
  // few thousand rows; this is longer, so the phase rotation runs through
  // re-anchorings); k from the branch point near the far end to
  // k dr = 2.5 rad a step.
  const double r0 = 0.05, dr = 0.01;
  const std::size_t count = 12'001;
  std::vector<double> inv_r(count), inv_sqrt_r(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double r = r0 + dr * static_cast<double>(i);
    inv_r[i] = 1 / r;
    inv_sqrt_r[i] = 1 / std::sqrt(r);
  }
  const double f_re = 0.8, f_im = -0.6;  // |f| = 1: the error is J0's
  for (double k : {0.21, 1.3, 7.77, 41.3, 250.0}) {
    auto x_at = [&](std::size_t i) { return k * (r0 + dr * static_cast<double>(i)); };
    std::size_t i_long = 0;
    while (i_long < count && x_at(i_long) < kHankelLongFrom) ++i_long;
    std::size_t i_short = i_long;
    while (i_short < count && x_at(i_short) < kHankelShortFrom) ++i_short;
    std::vector<double> re(count, 0.0), im(count, 0.0);
    const HankelRow row{k, r0, dr, f_re, f_im, inv_r.data(), inv_sqrt_r.data(), re.data(), im.data()};
    rows_default(row, i_long, i_short, count);
    double worst = 0;
    for (std::size_t i = i_long; i < count; ++i) {
      const long double j0 = reference_j(0, x_at(i));
      worst = std::max({worst, static_cast<double>(std::fabs(re[i] - f_re * j0)), static_cast<double>(std::fabs(im[i] - f_im * j0))});
    }
    INFO("k = " << k << " rad/m: rows " << i_long << " to " << count << ", max |f J0 error| " << worst);
    CHECK(i_long < count);
    CHECK(worst <= kTolerance);
    if (railvib::numeric::cpu_has_avx2()) {
      std::vector<double> re2(count, 0.0), im2(count, 0.0);
      const HankelRow row2{k, r0, dr, f_re, f_im, inv_r.data(), inv_sqrt_r.data(), re2.data(), im2.data()};
      rows_avx2(row2, i_long, i_short, count);
      CHECK(re2 == re);
      CHECK(im2 == im);
    }
  }
}
