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
#include <filesystem>
#include <vector>

#include <railvib/irregularity/rail_profile.hpp>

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

  /// Throws InputError naming the field ("IrregularityConfig.fra_class"):
  /// FRA class 1..6, 0 < λ_min < λ_max, 1 to 10⁶ components, a file for
  /// kind profile, defects of finite position and amplitude and length > 0.
  void validate() const;
};

/// The profile the config describes (checked first), covering [x_begin, x_end] (m).
[[nodiscard]] RailProfile make_rail_profile(const IrregularityConfig& c, double x_begin_m, double x_end_m);

}  // namespace railvib::irregularity
