// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A train of constant axle loads moving at speed v along the infinite track
// of soil/track_soil.hpp (docs/moving-load.md).
//
// In the frame of the train, ξ = x − v t, the response is steady:
//   U(ξ) = (1/2π) ∫ H(k, ω = k v) P̃(k) e^{−ikξ} dk,   P̃(k) = Σ_a P_a e^{ik ξ_a},
// with H the track–soil transfer at (k, ω = kv) (a field e^{i(kvt − kx)}).
// The integral is a sum over N wavenumbers k_m = m·Δk, Δk = 2π/L, inverted by
// FFTW (real signal: only k ≥ 0 is computed, H(−k, −ω) = conj H(k, ω)); the
// fields are L-periodic in ξ. A receiver abreast of the observation section
// sees U(−vt): the time step is Δξ/v = L/(N v).
#include <cstddef>
#include <complex>
#include <vector>

#include <railvib/soil/track_soil.hpp>

namespace railvib::propagation {

/// An axle: position along the train [m] (leading axle at 0, the others
/// behind it, < 0) and its constant load on the rail [N, downward].
struct AxleLoad {
  double position_m = 0;
  double load_n = 0;
  bool operator==(const AxleLoad&) const = default;
};

/// The wavenumber grid and the passage.
struct MovingLoadOptions {
  double speed_m_s = 300 / 3.6;
  /// Highest frequency the time series must hold [Hz]; with ω = kv it sets
  /// the grid's reach (grid_problem).
  double f_max_hz = 250;
  /// N, the number of wavenumbers (real samples); 0: the smallest fast FFT
  /// size that satisfies the rule of grid_problem.
  std::size_t wavenumbers = 0;
  /// L = 2π/Δk, the period of the fields along the track [m]; 0: the train's
  /// length plus twice `clearance_m`.
  double window_m = 0;
  /// Distance kept free ahead of the leading axle and behind the last at
  /// the ends of the window [m]; 0: max(150 m, 4 × the farthest receiver).
  double clearance_m = 0;
  /// Receivers on the ground surface abreast of the observation section, m
  /// from the track centre line (needs a soil).
  std::vector<double> receivers_m;
  int threads = 0;  ///< ≤ 0: hardware concurrency
  bool operator==(const MovingLoadOptions&) const = default;
};

/// The grid a passage is computed on.
struct WavenumberGrid {
  std::size_t count = 0;   ///< N
  double window_m = 0;     ///< L
  double clearance_m = 0;  ///< free distance ahead of the train at t = 0
  [[nodiscard]] double dk_rad_m() const;
  [[nodiscard]] double k_max_rad_m() const;  ///< π N / L (Nyquist)
};

/// Fastest speed the moving-load model accepts [m/s] (1500 km/h).
inline constexpr double kMaxSpeed_m_s = 1500 / 3.6;

/// The grid for `options` (resolving the zeros). Throws InputError naming the
/// option ("MovingLoadOptions.wavenumbers", ".window_m", ".speed_m_s",
/// ".receivers_m", ".f_max_hz"): speed in (0, 1500 km/h]; f_max > 0; L longer
/// than the train; k_max = πN/L ≥ 2π f_max / min(v, c_slow), where c_slow is
/// the slowest Rayleigh speed of the soil's layers (the grid resolves the
/// trace wavenumber ω/v of every frequency up to f_max and the slowest soil
/// wave at f_max); receivers within L/2 of the track.
[[nodiscard]] WavenumberGrid wavenumber_grid(const soil::TrackSoilModel& model, const std::vector<AxleLoad>& axles,
                                             const MovingLoadOptions& options);

/// The passage's band limit at frequency f: a cosine taper over
/// [0.9, 1] f_max (1 below, 0 above), the free field's low-pass, so both
/// routes see the same band.
[[nodiscard]] double moving_load_low_pass(double f_hz, double f_max_hz);

/// False where the rail's bending stiffness |2EI k⁴ − 2ρA ω²| exceeds its
/// support (pads and ballast) 10⁴ times: such a wavenumber's response is
/// below 1e-4 of the static one and falls like k⁻⁴, so all of them together
/// add less than 1e-3 of the static deflection, and moving_load_response does
/// not solve them.
[[nodiscard]] bool wavenumber_reaches_support(const soil::TrackLine& track, double k_rad_m, double omega_rad_s);

/// The axle train's load spectrum Σ_a P_a e^{i k x_a} [N] at wavenumber k.
[[nodiscard]] std::complex<double> axle_train_spectrum(const std::vector<AxleLoad>& axles, double k_rad_m);

/// One passage: time series at the observation section; t = 0 when the
/// leading axle is `clearance_m` before it. Rail displacement positive down
/// (m), ground velocity positive up (m/s, as `freefield` writes it), both
/// low-passed by a cosine taper over [0.9, 1] f_max like the free field.
struct MovingLoadResponse {
  WavenumberGrid grid;
  double dt_s = 0;
  std::vector<double> time_s;
  std::vector<double> rail_displacement_m;
  std::vector<std::vector<double>> ground_velocity_m_s;  ///< [receiver][sample]
  std::vector<std::vector<double>> ground_displacement_m;  ///< [receiver][sample], positive down
  std::size_t wavenumbers_evaluated = 0;  ///< k ≥ 0 at which the model was solved
};
[[nodiscard]] MovingLoadResponse moving_load_response(const soil::TrackSoilModel& model,
                                                      const std::vector<AxleLoad>& axles,
                                                      const MovingLoadOptions& options);

/// The peaks of a passage against speed (critical_speed.csv).
struct SpeedPoint {
  double speed_m_s = 0;
  double rail_displacement_max_m = 0;  ///< max |rail displacement|
  std::vector<double> ppv_m_s;         ///< per receiver, max |ground velocity|
};
/// One passage per speed (options.speed_m_s ignored); each speed gets its
/// own grid from `options`.
[[nodiscard]] std::vector<SpeedPoint> critical_speed_curve(const soil::TrackSoilModel& model,
                                                           const std::vector<AxleLoad>& axles,
                                                           const MovingLoadOptions& options,
                                                           const std::vector<double>& speeds_m_s);

}  // namespace railvib::propagation
