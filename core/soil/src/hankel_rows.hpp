// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The Hankel branch of the uniform-distance grid (greens.cpp,
// surface_response_grid): for one wavenumber k and the distances
// r_i = r0 + i dr, sum[i] += f J0(k r_i), with
// J0(x) = √(2/(πx)) (P cos φ − Q sin φ), φ = x − π/4 (A&S 9.2.5, 9.2.9–10;
// P, Q from bessel.hpp, truncated at a_NLong on the first rows, where x is
// small, and at a_NShort from row `mid` on).
// The phase is carried by a rotation by 4 k dr in four interleaved chains
// (i mod 4), four lanes wide in a GCC vector: two SSE2 halves in the default
// build, one AVX register in the AVX2 clone, the same IEEE operations lane by
// lane and no FMA, so the two builds give the same bits. Every
// kHankelAnchorBlocks steps the chains restart from sin and cos, so the
// rotation's rounding accumulates over at most that many steps (it stays
// near 1e-14 in J0 even over 15 000 steps without a restart; the rows are
// tested to 1e-12 in tests/soil/bessel_test.cpp).
#include <cmath>
#include <cstddef>
#include <cstring>
#include <numbers>

#include "bessel.hpp"

namespace railvib::soil::detail {

/// One wavenumber's row of the grid; the sums are separate real and
/// imaginary arrays so that the lanes load and store them directly.
struct HankelRow {
  double k, r0, dr;   ///< x_i = k (r0 + i dr)
  double f_re, f_im;  ///< the weight of J0(x_i)
  const double* inv_r;
  const double* inv_sqrt_r;
  double* sum_re;
  double* sum_im;
};

inline constexpr std::size_t kHankelAnchorBlocks = 256;

/// sum[i] += f J0(x_i) for begin ≤ i < end, with P, Q to a_NLong for the
/// blocks of four that start before `mid`, to a_NShort after (x_begin and
/// x_mid must be past the two truncations' branch points, bessel.hpp).
/// Always inlined: a clone compiled for AVX2 must get its own copy, not a
/// call to the default build.
template <int NLong, int NShort>
[[gnu::always_inline]] inline void hankel_row(const HankelRow& h, std::size_t begin, std::size_t mid, std::size_t end) {
  typedef double v4 __attribute__((vector_size(32)));
  const double amp = std::sqrt(2 / (std::numbers::pi * h.k));
  const double f_re = h.f_re * amp, f_im = h.f_im * amp, inv_k = 1 / h.k;
  const double c4 = std::cos(4 * h.k * h.dr), s4 = std::sin(4 * h.k * h.dr);
  const double* __restrict inv_r = h.inv_r;
  const double* __restrict inv_sqrt_r = h.inv_sqrt_r;
  double* __restrict sum_re = h.sum_re;
  double* __restrict sum_im = h.sum_im;
  v4 c, s;
  auto anchor = [&](std::size_t i) {
    for (std::size_t l = 0; l < 4; ++l) {
      const double phi = h.k * (h.r0 + h.dr * static_cast<double>(i + l)) - std::numbers::pi / 4;
      c[l] = std::cos(phi), s[l] = std::sin(phi);
    }
  };
  std::size_t i = begin;
  anchor(i);
  for (std::size_t b = 0; i + 4 <= end; i += 4, ++b) {
    if (b == kHankelAnchorBlocks) anchor(i), b = 0;
    v4 ir, isr, sr, si;
    std::memcpy(&ir, inv_r + i, sizeof ir);
    std::memcpy(&isr, inv_sqrt_r + i, sizeof isr);
    std::memcpy(&sr, sum_re + i, sizeof sr);
    std::memcpy(&si, sum_im + i, sizeof si);
    v4 p, q;
    if (i < mid) hankel_pq<0, NLong>(inv_k * ir, p, q);
    else hankel_pq<0, NShort>(inv_k * ir, p, q);
    const v4 j0 = isr * (p * c - q * s);
    sr += f_re * j0;
    si += f_im * j0;
    std::memcpy(sum_re + i, &sr, sizeof sr);
    std::memcpy(sum_im + i, &si, sizeof si);
    const v4 t = c * c4 - s * s4;
    s = c * s4 + s * c4;
    c = t;
  }
  for (std::size_t l = 0; i < end; ++i, ++l) {
    double p, q;
    if (i < mid) hankel_pq<0, NLong>(inv_k * inv_r[i], p, q);
    else hankel_pq<0, NShort>(inv_k * inv_r[i], p, q);
    const double j0 = inv_sqrt_r[i] * (p * c[l] - q * s[l]);
    sum_re[i] += f_re * j0;
    sum_im[i] += f_im * j0;
  }
}

}  // namespace railvib::soil::detail
