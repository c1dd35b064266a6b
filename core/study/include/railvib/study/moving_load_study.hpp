// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// From a study to the moving-load model (docs/moving-load.md): the track of
// [track] smeared per unit length, the ground (the [soil] when the study has
// one, whatever [foundation] says: that plugin is the time-domain route's
// approximation of the same ground; else a Winkler [foundation]), the axles
// and the options of [moving_load] with their defaults resolved.
#include <string>
#include <vector>

#include <railvib/soil/dynamic_moving_load.hpp>
#include <railvib/study/study.hpp>

namespace railvib::propagation {

struct MovingLoadSetup {
  soil::TrackSoilModel model;
  std::vector<AxleLoad> axles;
  MovingLoadOptions options;  ///< receivers from [soil], speed resolved
  std::string axle_source;    ///< where the axles came from, for messages
  /// Rayleigh speed of the top layer [m/s]; 0 on a Winkler bed.
  double rayleigh_speed_m_s = 0;
  /// [moving_load] dynamic: the contact forces of the study's simulation as
  /// moving loads (study/dynamic_moving_load_study.hpp); the grid is then
  /// dynamic_wavenumber_grid's.
  bool dynamic = false;
  DynamicLoadOptions dynamic_options;
};

/// The track per unit length: 2EI, 2ρA, 2k_p/d, 2c_p/d, m_s/d, k_b/d, c_b/d.
[[nodiscard]] soil::TrackLine smeared_track(const track::TrackConfig& track);

/// Throws InputError at the study's key: no [track]; neither [soil] nor a
/// `winkler` [foundation] (foundation.model, naming what the model takes);
/// bad [moving_load] values (also through wavenumber_grid: the grid rule,
/// receivers beyond L/2, the speed).
[[nodiscard]] MovingLoadSetup moving_load_setup(const Study& study);

/// The train's axles from the static wheelset loads of the study's
/// [vehicle] (vehicle::static_equilibrium), leading axle at 0.
[[nodiscard]] std::vector<AxleLoad> vehicle_axles(const Study& study);

}  // namespace railvib::propagation
