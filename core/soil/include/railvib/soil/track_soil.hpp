// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The infinite, longitudinally invariant track on the ground in the
// frequency–wavenumber domain (the "2.5-D" model of Sheng, Jones & Petyt
// 1999, JSV 228; Lombaert et al. 2006, JSV 297), docs/moving-load.md.
//
// Convention: e^{+iωt} and, along the track, U(x) = (1/2π) ∫ Ũ(k) e^{−ikx} dk,
// so a field e^{i(ωt − kx)}; for a load moving at v, ω = k v (moving_load.hpp).
//
// Track per unit length (both rails condensed, sleepers smeared over the
// spacing d, DESIGN §3): rail Euler–Bernoulli 2EI k⁴ − 2ρA ω²; railpads
// (2k_p + iω 2c_p)/d; sleeper mass m_s/d; ballast (k_b + iω c_b)/d; below it
// the ground's flexibility H_g(k, ω) [m per N/m]:
//   - a layered soil through a strip of width b (the sleeper length) under
//     uniform traction: H_g = (1/2π) ∫ G_zz(√(k² + k_y²), ω) S(k_y) dk_y with
//     S = sinc²(k_y b/2) for the mean displacement across the strip (default)
//     or sinc(k_y b/2) for the displacement on the centre line; G_zz is the
//     Hankel kernel of LayeredSoil (u_z(r) = (1/2π) ∫ G_zz J0(kr) k dk);
//   - a Winkler bed (k_f + iω c_f − m_f ω²)/d, or a rigid subgrade.
// The chain rail – pad – sleeper – ballast – ground is solved in closed form
// per (k, ω). The ground response at a distance y from the centre line is
// (1/2π) ∫ G_zz sinc(k_y b/2) e^{i k_y y} dk_y times the force per unit
// length into the ground.
#include <complex>
#include <vector>

#include <railvib/soil/layer.hpp>

namespace railvib::soil {

using Complex = std::complex<double>;

/// The track per unit length (both rails, sleepers smeared).
struct TrackLine {
  double bending_stiffness_nm2 = 2 * 210e9 * 3055e-8;  ///< 2 E I
  double rail_mass_kg_m = 2 * 7850 * 63.9e-4;          ///< 2 ρ A
  double pad_stiffness_n_m2 = 2 * 120e6 / 0.6;         ///< 2 k_p / d
  double pad_damping_ns_m2 = 2 * 4e3 / 0.6;            ///< 2 c_p / d
  double sleeper_mass_kg_m = 150 / 0.6;                ///< m_s / d
  double ballast_stiffness_n_m2 = 47e6 / 0.6;          ///< k_b / d
  double ballast_damping_ns_m2 = 72e3 / 0.6;           ///< c_b / d
  bool operator==(const TrackLine&) const = default;

  /// Throws InputError naming the field: stiffnesses and the rail's mass > 0,
  /// damping and sleeper mass ≥ 0, all finite.
  void validate() const;
};

/// A Winkler bed per unit length under the ballast; `rigid` puts the
/// ballast on a rigid subgrade (the other values are then unused).
struct WinklerBed {
  bool rigid = false;
  double stiffness_n_m2 = 0;  ///< k_f / d
  double damping_ns_m2 = 0;   ///< c_f / d
  double mass_kg_m2 = 0;      ///< m_f / d (moves with the bed)
  bool operator==(const WinklerBed&) const = default;
};

/// What the strip's displacement means: uniform traction over the width,
/// and the mean displacement across it (default) or the displacement on
/// the centre line. (A rigid strip, not implemented, is 2–4 % stiffer than
/// the mean, docs/soil.md.)
enum class StripCondition { mean, centre };

/// The model: the track on either a layered soil (`soil` not empty) or a
/// Winkler bed.
struct TrackSoilModel {
  TrackLine track{};
  std::vector<Layer> soil;  ///< top to bottom, last = half-space; empty: `bed`
  WinklerBed bed{};
  double strip_width_m = 2.6;  ///< the sleeper length
  StripCondition strip = StripCondition::mean;
  /// Relative accuracy of the k_y integrals (adaptive Gauss–Kronrod).
  double tolerance = 1e-5;
  bool operator==(const TrackSoilModel&) const = default;

  /// Throws InputError naming the field ("TrackSoilModel.strip_width_m").
  void validate() const;
};

/// The soil's line flexibilities at one (k_x, ω) for a unit force per unit
/// length on the strip, Fourier domain along x [m per N/m]: `strip` under
/// the track (as the strip condition says) and `receivers[j]` at the surface
/// at distance receivers_y_m[j] from the centre line. A strip width 0 is a
/// line load (point loads along x): then `strip` is not computed (0) and
/// receivers must be at y > 0. ω < 0 is the complex conjugate of |ω|;
/// |ω| < 2π·1e-3 is evaluated at 2π·1e-3 rad/s (the static limit of
/// LayeredSoil is degenerate, greens.hpp).
struct LineFlexibility {
  Complex strip{};
  std::vector<Complex> receivers;
};
[[nodiscard]] LineFlexibility line_flexibility(const std::vector<Layer>& layers, double k_x, double omega_rad_s,
                                               double strip_width_m, StripCondition strip,
                                               const std::vector<double>& receivers_y_m, double tolerance = 1e-6);

/// The coupled track's answer at one (k, ω) for a unit rail load [per N]:
/// rail displacement (positive down), the force per unit length into the
/// ground (per N of rail load) and the ground's surface displacement at the
/// receivers (positive down).
struct TrackSoilTransfer {
  Complex rail{};
  Complex ground_force{};
  std::vector<Complex> receivers;
};
[[nodiscard]] TrackSoilTransfer track_soil_transfer(const TrackSoilModel& model, double k_x, double omega_rad_s,
                                                    const std::vector<double>& receivers_y_m = {});

/// Lowest speed at which a wave can travel in the ground: the Rayleigh speed
/// of the slowest layer's own half-space (m/s); for the track on a Winkler
/// bed, +∞. Guards the wavenumber grid (moving_load.hpp).
[[nodiscard]] double slowest_wave_speed_m_s(const TrackSoilModel& model);

/// Rayleigh-wave speed of a homogeneous half-space made of `layer` (m/s).
[[nodiscard]] double rayleigh_speed_m_s(const Layer& layer);

}  // namespace railvib::soil
