// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The length of an integrator's next step: dt, or what is left before the
// end of the interval. One rule for every integrator of the SDK (the
// Newmark family, the Odeint ones, the template), so that they end an
// interval alike.
#include <algorithm>
#include <cmath>
#include <string>

namespace railvib::sdk {

/// Sets h to min(dt, t_end − t). With `snap_to_dt`, a remainder within
/// round-off (1e-9·dt) of dt is taken as dt: an implicit scheme then keeps
/// its factorised iteration matrix (sums of steps drift by ulps). Returns
/// false and says why when no time is left.
[[nodiscard]] inline bool next_step(double dt, double t, double t_end, bool snap_to_dt, double& h, std::string& why) {
  h = std::min(dt, t_end - t);
  if (snap_to_dt && std::abs(h - dt) <= 1e-9 * dt) h = dt;
  if (!(h > 0)) {
    why = "no time left to step (t_end <= t)";
    return false;
  }
  return true;
}

}  // namespace railvib::sdk

// The names before the SDK had one namespace (issue 22), for existing plugins and code.
namespace railvib::integrators {
using sdk::next_step;
}  // namespace railvib::integrators
