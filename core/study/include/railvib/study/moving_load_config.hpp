// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// [moving_load] of a study (docs/study-file.md, docs/moving-load.md): the
// options of `railvib moving-load`, the 2.5-D track–soil model under moving
// axle loads. Every key is optional; an unset value (0 / empty) resolves
// from the rest of the study (study/moving_load_study.hpp).
//
//   speed_kmh    km/h   train speed (default: [vehicle] speed, else 300)
//   f_max        Hz     highest frequency of the time series (250)
//   wavenumbers         N, wavenumbers of the grid (default: the smallest fast
//                       FFT size the grid rule accepts)
//   window       m      L, period of the fields along the track (train length
//                       + 2 × clearance)
//   clearance    m      free track ahead of and behind the train (max(150 m,
//                       4 × the farthest receiver))
//   strip               "mean" (uniform traction, mean displacement across
//                       the sleeper length; default) or "centre"
//   tolerance           relative accuracy of the soil's k_y integrals (1e-5)
//   axles               static_loads.csv of `railvib vehicle` (default: the
//                       [vehicle]'s static wheelset loads, else a Thalys-like list)
//   dynamic             false; true: the wheel–rail contact forces of the
//                       study's simulation as moving loads of varying amplitude
//                       (study/dynamic_moving_load_study.hpp)
//   dynamic_step  Hz    frequency step of the transfer table for the dynamic
//                       loads (0: exact, every node of the lattice 1/T)
#include <cstddef>
#include <filesystem>
#include <string>

#include <railvib/core/error.hpp>

namespace railvib::study {

struct MovingLoadConfig {
  double speed_kmh = 0;  ///< 0: unset
  double f_max_hz = 250;
  std::size_t wavenumbers = 0;  ///< 0: automatic
  double window_m = 0;          ///< 0: automatic
  double clearance_m = 0;       ///< 0: automatic
  std::string strip = "mean";
  double tolerance = 1e-5;
  std::filesystem::path axles_file;  ///< resolved against the study's folder; empty: unset
  bool dynamic = false;
  double dynamic_step_hz = 0;
  SourceLocation where;  ///< of the [moving_load] table

  /// Throws InputError naming the field ("MovingLoadConfig.f_max_hz"):
  /// speed in [0, 1500] km/h, f_max > 0, window and clearance ≥ 0, an even
  /// wavenumber count, strip "mean" or "centre", 0 < tolerance < 0.1,
  /// dynamic_step ≥ 0.
  void validate() const;
};

}  // namespace railvib::study
