#pragma once
// Helpers for track tests: build a TrackModel through the real plugin host,
// as a study would.
#include <memory>
#include <string>

#include <railvib/host/plugin_loader.hpp>
#include <railvib/track/track_model.hpp>

namespace railvib::testing {

inline std::shared_ptr<const Foundation> make_foundation(const std::string& model, const Parameters& p) {
  return PluginLoader().make_foundation(model, p);
}

inline Parameters params(std::initializer_list<std::pair<const char*, double>> values) {
  Parameters p("foundation", {"test", 0, 0});
  for (const auto& [k, v] : values) p.set(k, v);
  return p;
}

/// The Mévergnies track of the paper's Table 3.
inline track::TrackConfig mevergnies_track() {
  track::TrackConfig c;
  c.sleepers = 160;
  c.spacing_m = 0.6;
  c.elements_per_bay = 2;
  c.rail = {210e9, 3055e-8, 7850, 63.9e-4};
  c.railpad = {120e6, 4e3};
  c.sleeper_mass_kg = 150;
  c.ballast = {47e6, 72e3};
  c.transition_sleepers = 10;
  return c;
}

inline Parameters mevergnies_clm() {
  return params({{"mass", 460}, {"k", 40e6}, {"c", 426e3}, {"k_coupling", 63e6}, {"c_coupling", -73e3}});
}

}  // namespace railvib::testing
