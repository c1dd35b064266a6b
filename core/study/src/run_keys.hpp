// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Where the library's names for a coupled run's fields (coupled::Problem,
// coupled::Options, simulate()) are written in a study, for errors raised
// while the problem is built (builders.cpp) and while it runs (simulation.cpp).
#include <vector>

#include "validated.hpp"

namespace railvib::study::detail {

inline const std::vector<FieldKeys>& run_keys() {
  static const std::vector<FieldKeys> k = {
      {"Problem",
       {{"track.foundation", "foundation.model"},
        {"vehicle.speed_m_s", "vehicle.speed_kmh"},
        {"hertz_constant_n_m1_5", "vehicle.hertz_constant"},
        {"wheel_flats[].wheelset", "irregularity.wheel_flats[].wheelset"},
        {"wheel_flats[].length_m", "irregularity.wheel_flats[].length"},
        {"wheel_flats[].depth_m", "irregularity.wheel_flats[].depth"},
        {"wheel_flats[].wheel_radius_m", "vehicle.wheel_radius"}}},
      {"Options",
       {{"dt_s", "simulation.dt"},
        {"output_dt_s", "simulation.output_dt"},
        {"start_x_m", "simulation.start_x"},
        {"duration_s", "simulation.duration"},
        {"max_steps", "simulation.max_steps"},
        {"max_output_mb", "simulation.max_output_mb"}}},
      {"simulate", {{"integrator", "simulation.integrator"}}},
  };
  return k;
}

}  // namespace railvib::study::detail
