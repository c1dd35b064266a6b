// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The vehicle of the coupled tests: the power car of the paper's Table 1
// alone (one carbody on two Y230A bogies, four wheelsets), in code and as a
// [vehicle] section of a study file with its composition inline.
#include <string>

#include <railvib/vehicle/composition.hpp>

#include "support/vehicle_toml.hpp"

namespace railvib::testing {

inline vehicle::Composition power_car() {
  vehicle::Composition c;
  c.name = "power car";
  c.bogie_types.push_back({"Y230A", 3261, 2870, 2009, {1.5, -1.5}, {2.09e6, 40e3}, {2.45e6, 40e3}, {}});
  c.carbodies.push_back({"car", 26721, 1.15e6, 0.0, {}});
  c.bogies.push_back({"front", 0, 7.0, {0}, {}});
  c.bogies.push_back({"rear", 0, -7.0, {0}, {}});
  return c;
}

/// [vehicle] with power_car() inline, model C, K_Hz = 1e11 N/m^1.5; the
/// bogie centres at ±bogie_x_m (the paper: 7 m).
inline std::string power_car_toml(const std::string& speed_kmh, double bogie_x_m = 7.0) {
  vehicle::Composition c = power_car();
  c.bogies[0].x_m = bogie_x_m;
  c.bogies[1].x_m = -bogie_x_m;
  return "[vehicle]\nmodel = \"C\"\nspeed_kmh = " + speed_kmh + "\nhertz_constant = 1.0e11\n" + composition_toml(c);
}

}  // namespace railvib::testing
