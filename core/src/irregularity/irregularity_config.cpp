#include <railvib/irregularity/irregularity_config.hpp>

#include <railvib/irregularity/fra_spectrum.hpp>

namespace railvib::irregularity {

RailProfile make_rail_profile(const IrregularityConfig& c, double x_begin_m, double x_end_m) {
  RailProfile p;
  switch (c.kind) {
    case IrregularityConfig::Kind::none: break;
    case IrregularityConfig::Kind::fra: {
      const int cls = c.fra_class;
      p = random_profile([cls](double w) { return fra_psd(cls, w); }, c.wavelength_min_m, c.wavelength_max_m, c.seed,
                         x_begin_m, x_end_m, c.components);
      break;
    }
    case IrregularityConfig::Kind::profile: p = measured_profile(c.profile_file); break;
  }
  for (const auto& d : c.defects) p.add_defect(d);
  return p;
}

}  // namespace railvib::irregularity
