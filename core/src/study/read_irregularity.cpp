#include <railvib/study/sections.hpp>

namespace railvib::study {

using namespace railvib::irregularity;

IrregularityConfig read_irregularity(const Table& t, const Document& doc) {
  IrregularityConfig c;
  const std::string kind = t.string_or("kind", "none");
  if (kind == "none") c.kind = IrregularityConfig::Kind::none;
  else if (kind == "fra") c.kind = IrregularityConfig::Kind::fra;
  else if (kind == "profile") c.kind = IrregularityConfig::Kind::profile;
  else t.fail("kind", "must be \"none\", \"fra\" or \"profile\" (got \"" + kind + "\")");

  // Every key is read and checked whatever the kind, so that switching a
  // study between kinds (e.g. --set irregularity.kind=none) keeps it valid.
  const auto cls = t.integer_or("fra_class", 6);
  if (cls < 1 || cls > 6) t.fail("fra_class", "must be an FRA track class 1..6");
  c.fra_class = static_cast<int>(cls);
  c.wavelength_min_m = t.positive_or("wavelength_min", c.wavelength_min_m);
  c.wavelength_max_m = t.positive_or("wavelength_max", c.wavelength_max_m);
  if (!(c.wavelength_max_m > c.wavelength_min_m)) t.fail("wavelength_max", "must be greater than wavelength_min");
  const auto n = t.integer_or("components", c.components);
  if (n < 1 || n > 1000000) t.fail("components", "must be between 1 and 1000000");
  c.components = static_cast<int>(n);
  const auto seed = t.integer_or("seed", 1);
  if (seed < 0) t.fail("seed", "must be >= 0");
  c.seed = static_cast<unsigned long long>(seed);
  if (c.kind == IrregularityConfig::Kind::profile || t.has("file")) {
    c.profile_file = doc.resolve(t.string("file"));
    std::error_code ec;
    if (!std::filesystem::is_regular_file(c.profile_file, ec)) t.fail("file", "no such file: " + c.profile_file.string());
  }
  if (t.has("defects")) {
    for (const auto& d : t.tables("defects")) {
      LocalDefect def;
      def.x_start_m = d.number("x");
      def.length_m = d.positive("length");
      def.amplitude_m = d.number("amplitude");
      d.finish();
      c.defects.push_back(def);
    }
  }
  t.finish();
  return c;
}

}  // namespace railvib::study
