// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The decoupled route without track ends (docs/moving-load.md): the ground
// force F_s(t) that one sleeper passes to the ground during a passage (e.g.
// a sleeper far from the ends of a `railvib simulate` run), applied by the
// track's invariance to every sleeper n of an unbounded track with the delay
// n d / v, on the layered soil of the 2.5-D model (track_soil.hpp).
//
// At the receiver abreast of sleeper 0, with H(x, y, ω) the soil's response
// at (0, y) to a unit load on the strip at x,
//   U(y, ω) = F_s(ω) Σ_n H(n d, y, ω) e^{−iω n d / v}
//           = (F_s(ω) / d) Σ_m H̃(ω/v + 2π m/d, y, ω)     (Poisson)
// with H̃(k, y, ω) = ∫ H e^{ikx} dx the line flexibility of line_flexibility.
// Smeared (`discrete = false`): only m = 0, the moving line load
// F_s/d · δ(k + ω/v) on the soil flexibility the coupled model uses, so the
// two routes differ only in the force (coupling, vehicle, supports), not in
// the ground. Discrete: the images m ≠ 0 too (k = ω/v + 2πm/d; near the
// sleeper-passing frequency v/d an image reaches k ≈ 0 and radiates); an
// image whose field has decayed like e^{−40} across the gap between the
// strip's edge and the nearest receiver is left out (its k lies beyond the
// slowest shear wave, so the field is evanescent across the surface).
#include <cstddef>
#include <span>
#include <vector>

#include <railvib/soil/track_soil.hpp>

namespace railvib::propagation {

struct SleeperForcePassageOptions {
  double speed_m_s = 300 / 3.6;
  double sleeper_spacing_m = 0.6;
  /// Receivers on the ground surface abreast of the sleeper, m from the track centre line.
  std::vector<double> receivers_m;
  /// Band of the result [Hz]: the cosine taper over [0.9, 1] f_max of
  /// moving_load_low_pass (the same low-pass as the coupled passage); at
  /// most the force's Nyquist frequency.
  double f_max_hz = 250;
  /// Zero padding before and after the force record, as a distance along
  /// the track [m] (the time is this over v): the response of the line of
  /// sleepers outlasts the force by the time its field takes to pass; 0:
  /// max(150 m, 4 × the farthest receiver), the coupled passage's clearance.
  double clearance_m = 0;
  /// Sum the Poisson images (sleepers at their positions) instead of the
  /// smeared line load.
  bool discrete = false;
  int threads = 0;  ///< ≤ 0: hardware concurrency
};

/// Σ_n H(n d, y_j, ω) e^{−iω n d / v} at the receivers [m/N] (the Poisson
/// sum above: H̃(ω/v)/d smeared, with the images when `options.discrete`),
/// for ω > 0; the displacement of a unit force history's component ω.
/// Throws InputError like sleeper_force_passage.
[[nodiscard]] std::vector<soil::Complex> moving_sleeper_flexibility(const soil::TrackSoilModel& model, double omega_rad_s,
                                                                    const SleeperForcePassageOptions& options);

/// Ground velocity at the receivers (m/s, upward, as `freefield` writes
/// it), on the force's time step; time_s[j] is the force record's time (the
/// padding before its first sample has t < 0).
struct SleeperForcePassage {
  double dt_s = 0;
  std::vector<double> time_s;
  std::vector<std::vector<double>> ground_velocity_m_s;  ///< [receiver][sample]
  std::size_t frequencies_evaluated = 0;                  ///< ω > 0 below f_max at which the soil was solved
};

/// `force_n`: the sleeper's ground force (N, positive downward) sampled at
/// `dt_s`; its first sample is taken as the force before the train (the
/// track's own weight) and removed: a constant moves nothing, and the
/// padding would otherwise make it a step. Uses model.soil, strip_width_m,
/// strip and tolerance (the track's own values do not enter). Throws
/// InputError naming the field: model without soil, fewer than 2 samples or
/// a non-finite one, dt ≤ 0, speed outside (0, 1500 km/h], spacing ≤ 0,
/// receivers ≤ 0, f_max ≤ 0 or above 1/(2 dt).
[[nodiscard]] SleeperForcePassage sleeper_force_passage(const soil::TrackSoilModel& model, std::span<const double> force_n,
                                                        double dt_s, const SleeperForcePassageOptions& options);

}  // namespace railvib::propagation
