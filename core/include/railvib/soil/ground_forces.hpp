#pragma once
// Ground forces: per-sleeper time histories of the ballast's action on the
// soil (DESIGN §3, positive downward), as `railvib simulate` writes them
// (ground_forces.csv: time_s, sleeper_<index>), plus:
//   - a synthetic passage until coupled runs exist: quasi-static moving
//     axle loads spread over the sleepers by the track's static influence
//     line (ground force under every sleeper for a unit load above the
//     central one, from the very K of the TrackModel; translation invariance
//     is assumed, exact away from the transition zones);
//   - exports for an external FE code (the paper's own second step, §6): a
//     plain per-sleeper CSV and an ABAQUS include with one *AMPLITUDE and one
//     *CLOAD per sleeper.
#include <filesystem>
#include <string>
#include <vector>

#include <railvib/track/track_model.hpp>

namespace railvib::soil {

struct GroundForces {
  std::vector<double> time_s;               ///< uniform, strictly increasing
  std::vector<int> sleeper;                 ///< sleeper index of each column
  std::vector<std::vector<double>> force_n;  ///< [column][sample], positive downward
  [[nodiscard]] double dt_s() const { return time_s.size() > 1 ? time_s[1] - time_s[0] : 0.0; }
};

/// Reads ground_forces.csv; checks a uniform time step (relative 1e-6) and
/// sleeper_<index> column names. Errors are InputError naming the file.
[[nodiscard]] GroundForces read_ground_forces(const std::filesystem::path& file);
void write_ground_forces(const GroundForces& f, const std::filesystem::path& file);

/// ABAQUS include: per sleeper `*AMPLITUDE, NAME=SLEEPER_<i>` (time, N) and
/// `*CLOAD, AMPLITUDE=SLEEPER_<i>` on node set `<prefix><i>` (a reference
/// node of the sleeper's rigid footprint), DOF 3 with magnitude −1: the
/// model's z is upward and the forces are positive downward.
void write_abaqus_loads(const GroundForces& f, const std::filesystem::path& file, const std::string& node_set_prefix = "SLEEPER_");

/// An axle of the passing train: position at t = 0 along +x [m] and its
/// static load on the rail [N, downward].
struct Axle {
  double x0_m = 0;
  double load_n = 0;
};

/// An illustrative Thalys-like axle list (DESIGN §4 geometry: power cars with
/// bogies 14 m apart, 3 m wheelbase, 8 articulated carriages 18.7 m apart;
/// about 17 t per power-car axle and 15 t per carriage axle), leading axle
/// at x = 0 and the rest behind (x < 0).
[[nodiscard]] std::vector<Axle> thalys_like_axles();

/// Reads static_loads.csv of `railvib vehicle` (wheelset,x_m,load_n).
[[nodiscard]] std::vector<Axle> read_axles(const std::filesystem::path& file);

/// Quasi-static ground forces of `axles` moving at `speed` over the track,
/// sampled at dt for `duration` seconds. The train starts with its leading
/// axle `lead_in_m` before the first sleeper.
[[nodiscard]] GroundForces synthetic_ground_forces(const track::TrackModel& track, const std::vector<Axle>& axles,
                                                   double speed_m_s, double dt_s, double duration_s,
                                                   double lead_in_m = 10.0);

}  // namespace railvib::soil
