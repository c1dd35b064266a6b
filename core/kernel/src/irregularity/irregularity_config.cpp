// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/irregularity/irregularity_config.hpp>

#include <railvib/core/checks.hpp>
#include <railvib/irregularity/fra_spectrum.hpp>

namespace railvib::irregularity {

void IrregularityConfig::validate() const {
  if (fra_class < 1 || fra_class > 6) throw InputError("IrregularityConfig.fra_class", "must be an FRA track class 1..6");
  checks::positive("IrregularityConfig.wavelength_min_m", wavelength_min_m);
  checks::positive("IrregularityConfig.wavelength_max_m", wavelength_max_m);
  if (!(wavelength_max_m > wavelength_min_m)) {
    throw InputError("IrregularityConfig.wavelength_max_m", "must be greater than wavelength_min");
  }
  checks::between("IrregularityConfig.components", components, 1, 1000000);
  if (kind == Kind::profile && profile_file.empty()) {
    throw InputError("IrregularityConfig.profile_file", "missing: kind profile needs a CSV file (x_m,h_m)");
  }
  for (std::size_t i = 0; i < defects.size(); ++i) {
    const std::string d = "IrregularityConfig.defects[" + std::to_string(i) + "].";
    checks::finite(d + "x_start_m", defects[i].x_start_m);
    checks::positive(d + "length_m", defects[i].length_m);
    checks::finite(d + "amplitude_m", defects[i].amplitude_m);
  }
  validate_wheel_flats(wheel_flats, "IrregularityConfig.wheel_flats");
}

void validate_wheel_flats(const std::vector<WheelFlat>& flats, const std::string& field) {
  for (std::size_t i = 0; i < flats.size(); ++i) {
    const std::string f = field + "[" + std::to_string(i) + "].";
    if (flats[i].wheelset < 0) throw InputError(f + "wheelset", "must be >= 0 (got " + std::to_string(flats[i].wheelset) + ")");
    checks::positive(f + "length_m", flats[i].length_m);
    if (flats[i].depth_m) checks::positive(f + "depth_m", *flats[i].depth_m);
  }
}

RailProfile make_rail_profile(const IrregularityConfig& c, double x_begin_m, double x_end_m) {
  return make_rail_profile(c, x_begin_m, x_end_m, [](const std::filesystem::path& f) { return measured_profile(f); });
}

RailProfile make_rail_profile(const IrregularityConfig& c, double x_begin_m, double x_end_m,
                              const MeasuredProfileReader& read_measured) {
  c.validate();
  RailProfile p;
  switch (c.kind) {
    case IrregularityConfig::Kind::none: break;
    case IrregularityConfig::Kind::fra: {
      const int cls = c.fra_class;
      p = random_profile([cls](double w) { return fra_psd(cls, w); }, c.wavelength_min_m, c.wavelength_max_m, c.seed,
                         x_begin_m, x_end_m, c.components);
      break;
    }
    case IrregularityConfig::Kind::profile: p = read_measured(c.profile_file); break;
  }
  for (const auto& d : c.defects) p.add_defect(d);
  return p;
}

}  // namespace railvib::irregularity
