// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// [irregularity] of a study (DESIGN §5): the rail profile under the wheels.
//
//   kind = "none" | "fra" | "profile"
//   fra_class = 6                 FRA class 1..6 (kind "fra")
//   seed = 1                      phases of the random profile (same seed, same profile)
//   wavelength_min = 1.0          m (kind "fra")
//   wavelength_max = 100.0        m (kind "fra")
//   components = 1024             harmonics of the spectral representation
//   file = "profile.csv"          CSV x_m,h_m, relative to the study (kind "profile")
//   defects = [{ x = 30.0, length = 0.5, amplitude = -1e-3 }]   m; any kind
//   taper = true                  roughness tapered to zero off the flexible track
//                                 (rigid approach and transition zones, docs/simulation.md)
//   wheel_flats = [{ wheelset = 0, length = 0.05, depth = 1e-4 }]  m; depth L²/(16R) by default
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <railvib/irregularity/rail_profile.hpp>
#include <railvib/irregularity/wheel_flat.hpp>

namespace railvib::irregularity {

struct IrregularityConfig {
  enum class Kind { none, fra, profile };
  Kind kind = Kind::none;
  int fra_class = 6;
  unsigned long long seed = 1;
  double wavelength_min_m = 1.0;
  double wavelength_max_m = 100.0;
  int components = 1024;
  std::filesystem::path profile_file{};
  std::vector<LocalDefect> defects{};
  /// Taper the sampled roughness over the rigid approach and the transition
  /// zones (coupled::Problem::taper_irregularity).
  bool taper = true;
  /// Wheel flats; their wheel radius is the vehicle's (set by the study).
  std::vector<WheelFlat> wheel_flats{};

  /// Throws InputError naming the field ("IrregularityConfig.fra_class"):
  /// FRA class 1..6, 0 < λ_min < λ_max, 1 to 10⁶ components, a file for
  /// kind profile, defects of finite position and amplitude and length > 0,
  /// wheel flats of wheelset >= 0, length > 0 and depth (if given) > 0 (the
  /// checks against the wheel radius and the vehicle: coupled::Problem).
  void validate() const;
};

/// The checks of IrregularityConfig::validate on its wheel flats, naming
/// `field`[i].length_m etc.
void validate_wheel_flats(const std::vector<WheelFlat>& flats, const std::string& field);

/// The profile the config describes (checked first), covering [x_begin, x_end] (m).
[[nodiscard]] RailProfile make_rail_profile(const IrregularityConfig& c, double x_begin_m, double x_end_m);
/// The same, reading a measured profile (kind profile) through `read_measured`
/// instead of measured_profile() (a caller that runs many cases on one file
/// reads it once).
using MeasuredProfileReader = std::function<RailProfile(const std::filesystem::path&)>;
[[nodiscard]] RailProfile make_rail_profile(const IrregularityConfig& c, double x_begin_m, double x_end_m,
                                            const MeasuredProfileReader& read_measured);

}  // namespace railvib::irregularity
