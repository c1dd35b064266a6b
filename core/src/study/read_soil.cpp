#include <railvib/study/sections.hpp>

#include <cmath>
#include <sstream>

namespace railvib::study {

using namespace railvib::soil;

namespace {

std::vector<double> positive_list(const Table& t, const std::string& key, bool allow_zero) {
  std::vector<double> v;
  if (!t.has(key)) return v;
  v = t.numbers(key);
  for (double x : v) {
    if (!std::isfinite(x) || (allow_zero ? x < 0 : x <= 0)) {
      std::ostringstream s;
      s << "every value must be " << (allow_zero ? ">= 0" : "> 0") << " (got " << x << ")";
      t.fail(key, s.str());
    }
  }
  return v;
}

}  // namespace

SoilConfig read_soil(const Table& t) {
  SoilConfig c;
  c.where = t.where("layers");
  const auto layers = t.tables("layers");
  if (layers.empty()) t.fail("layers", "needs at least the half-space (one layer without thickness)");
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto& lt = layers[i];
    const bool last = i + 1 == layers.size();
    Layer l;
    if (last && lt.has("thickness")) {
      lt.fail("thickness", "the last layer is the half-space and has no thickness (add a layer below it)");
    }
    if (!last) {
      if (!lt.has("thickness")) {
        lt.fail("thickness", "missing: only the last layer (the half-space) has no thickness; a layer above it needs one");
      }
      l.thickness_m = lt.number("thickness");
    }
    l.E_pa = lt.number("E");
    l.nu = lt.number("nu");
    l.rho_kg_m3 = lt.number("rho");
    l.damping = lt.number_or("damping", 0.0);
    lt.finish();
    const std::string r = layer_problem(l, i, layers.size());
    if (!r.empty()) {
      std::string key = "thickness";
      if (r.find(": E ") != std::string::npos) key = "E";
      else if (r.find(": nu ") != std::string::npos) key = "nu";
      else if (r.find(": rho ") != std::string::npos) key = "rho";
      else if (r.find(": damping ") != std::string::npos) key = "damping";
      throw InputError(lt.where(key), lt.qualified(key), r);
    }
    c.layers.push_back(l);
  }
  c.receivers_m = positive_list(t, "receivers", false);
  c.greens_frequencies_hz = positive_list(t, "greens_frequencies", true);
  c.greens_distances_m = positive_list(t, "greens_distances", false);
  t.finish();
  return c;
}

}  // namespace railvib::study
