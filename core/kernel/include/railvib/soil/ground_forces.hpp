// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Ground forces: per-sleeper time histories of the ballast's action on the
// soil (DESIGN §3, positive downward), the link between the track run and the
// free field, as `railvib simulate` writes them (ground_forces.csv or .npz:
// time_s, sleeper_<index>); read and written by io::read_ground_forces and
// io::write_ground_forces (<railvib/io/run_output.hpp>).
#include <filesystem>
#include <vector>

namespace railvib::soil {

struct GroundForces {
  std::vector<double> time_s;               ///< uniform, strictly increasing
  std::vector<int> sleeper;                 ///< sleeper index of each column
  std::vector<std::vector<double>> force_n;  ///< [column][sample], positive downward
  [[nodiscard]] double dt_s() const { return time_s.size() > 1 ? time_s[1] - time_s[0] : 0.0; }
};

}  // namespace railvib::soil
