// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The two norms the tests compare series in: the largest magnitude, and the
// largest difference sample by sample (the series must be of one length).
#include <algorithm>
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

namespace railvib::testing {

inline double max_abs(const std::vector<double>& x) {
  double m = 0;
  for (double u : x) m = std::max(m, std::abs(u));
  return m;
}

inline double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace railvib::testing
