// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Moving axle loads of varying amplitude on the infinite track of
// soil/track_soil.hpp: the frequency half of the time/frequency hybrid
// (docs/moving-load.md, "Dynamic axle loads"; Sheng et al. 2004, JSV 272;
// Lombaert & Degrande 2009, JSV 319).
//
// Axle a sits at x_a(t) = ξ_a − c + v t (c: the grid's clearance, so the
// leading axle is c before the observation section x = 0 at t = 0) and
// carries g_a(t) = P_a + d_a(t). Over the passage T = L/v (the period of the
// wavenumber grid), g_a(t) = Σ_p ĝ_ap e^{iω̃_p t}, ω̃_p = 2πp/T, and
//   u(0, t) = Σ_p e^{iω̃_p t} W_p(c − v t),
//   W_p(ξ) = (1/2π) ∫ H(k, ω̃_p + k v) Σ_a ĝ_ap e^{ikξ_a} e^{−ikξ} dk:
// each harmonic is a moving-load field on its own line ω = ω̃_p + kv of the
// (k, ω) plane; p = 0 is moving_load.hpp's quasi-static route. With
// k_m = mΔk and Δk·v = 2π/T every line point lies on the lattice
// (k_m, ω_n = n·2π/T), and H(k, ω) = H(−k, ω) = conj H(k, −ω): the transfer
// is solved once per lattice node (|m|, |n|) that a significant harmonic's
// line falls on, not once per (m, p). Optionally only every K-th ω node is
// solved and the others interpolated in ω (cubic Lagrange).
#include <cstddef>
#include <vector>

#include <railvib/soil/moving_load.hpp>

namespace railvib::propagation {

/// The varying part d_a(t) of one axle's load [N, downward], added to its
/// AxleLoad::load_n: samples force_n[i] at t = t0_s + i·dt_s in passage
/// time, when the axle is at ξ_a − c + v t (c the grid's clearance), 0
/// outside the record. (The series' t = 0 is that of moving_load_response,
/// c rounded to the grid step: the records are shifted by the difference.) The record
/// lies within the passage [0, T], T = L/v; it should start and end at 0
/// (a jump is a broadband load).
struct AxleLoadHistory {
  double t0_s = 0;
  double dt_s = 0;
  std::vector<double> force_n;
};

struct DynamicLoadOptions {
  /// Δf of the transfer's frequency table [Hz], rounded to K/T (K ≥ 1
  /// whole); 0: 1/T, every lattice node solved, no interpolation (exact).
  /// K > 1 solves every K-th ω node and interpolates the others: K times
  /// cheaper, but a soil's damped surface-wave peaks are 2βf wide in ω at
  /// fixed k, so it is only accurate where K/T ≪ 2βf (docs/moving-load.md).
  double table_step_hz = 0;
  /// Harmonics ω̃_p > 0 whose largest |ĝ_ap| is below this fraction of the
  /// largest coefficient (the mean loads included) are left out: their
  /// lines are neither tabulated nor summed.
  double significance = 1e-9;
};

struct DynamicMovingLoadResponse {
  MovingLoadResponse passage;        ///< the time series, as moving_load_response
  std::size_t harmonics = 0;         ///< ω̃_p > 0 solved (significant, below f_max)
  std::size_t table_cells = 0;       ///< transfers solved for p ≥ 1
  double harmonic_step_hz = 0;       ///< 1/T
  double table_step_hz = 0;          ///< K/T
};

/// The grid for dynamic loads: wavenumber_grid's rules, and k_max reaching
/// (2π f_max + 2π f_max)/v, where a harmonic up to f_max seen from the
/// moving axle lands on an output frequency up to f_max (twice the
/// quasi-static count). Throws InputError as wavenumber_grid.
[[nodiscard]] WavenumberGrid dynamic_wavenumber_grid(const soil::TrackSoilModel& model,
                                                     const std::vector<AxleLoad>& axles,
                                                     const MovingLoadOptions& options);

/// One passage under axle loads P_a + d_a(t). `histories` is empty (the
/// quasi-static passage on the dynamic grid) or one per axle. The loads are
/// low-passed like the outputs (cosine taper over [0.9, 1] f_max on ω̃).
/// Throws InputError naming the field ("AxleLoadHistory.dt_s", ".t0_s",
/// ".force_n", "DynamicLoadOptions.table_step_hz", "histories" count) and
/// those of dynamic_wavenumber_grid.
[[nodiscard]] DynamicMovingLoadResponse dynamic_moving_load_response(const soil::TrackSoilModel& model,
                                                                     const std::vector<AxleLoad>& axles,
                                                                     const std::vector<AxleLoadHistory>& histories,
                                                                     const MovingLoadOptions& options,
                                                                     const DynamicLoadOptions& dynamic = {});

}  // namespace railvib::propagation
