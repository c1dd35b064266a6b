// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The time half of the hybrid (docs/moving-load.md, "Dynamic axle loads"):
// `[moving_load] dynamic = true` runs the study's coupled vehicle/track
// simulation (study/simulation.hpp: [vehicle] over the [track] with its
// [irregularity]) and hands its wheel–rail contact forces to the 2.5-D
// passage (soil/dynamic_moving_load.hpp) as moving loads of varying
// amplitude.
//
// The observation section of the passage is the middle of the simulated
// flexible track, so an axle at distance s from it in the passage carries
// the force its wheelset had at s in the simulation. The dynamic part
// F_a − P_a (P_a the static wheel load) acts over the stretch |s| ≤ S, the
// flexible track without its transition zones and one bay at each end,
// with a cosine taper over its outer min(10 m, S/2); elsewhere the axle
// carries P_a.
#include <cstddef>
#include <vector>

#include <railvib/soil/dynamic_moving_load.hpp>
#include <railvib/study/moving_load_study.hpp>

namespace railvib::propagation {

struct SimulatedAxleLoads {
  std::vector<AxleLoadHistory> histories;  ///< one per axle of the setup, leading first
  double stretch_half_m = 0;               ///< S
  double taper_m = 0;
  std::size_t samples = 0;                 ///< of the simulation
  double mean_dynamic_n = 0;               ///< mean of F_a − P_a over the stretch, all axles
  double rms_dynamic_n = 0;                ///< rms of F_a − P_a over the stretch, all axles
};

/// Runs the simulation of `study` and cuts its contact forces to the
/// passage of `setup` (setup.dynamic). Throws InputError at the study's
/// key: no [vehicle] or no [irregularity] ("moving_load.dynamic"; a smooth
/// rail's dynamic loads are the finite track's sleeper passing and ends,
/// not the line's), moving_load.axles given (the loads are the vehicle's
/// wheelsets), moving_load.speed_kmh other than the vehicle's, a track
/// without a stretch past its transition zones (track.sleepers), a run
/// that does not carry every wheelset over the whole stretch
/// (simulation.start_x / simulation.duration).
[[nodiscard]] SimulatedAxleLoads simulated_axle_loads(const Study& study, const MovingLoadSetup& setup);

}  // namespace railvib::propagation
