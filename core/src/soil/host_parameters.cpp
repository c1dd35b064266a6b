#include <railvib/soil/host_parameters.hpp>

#include <railvib/track/track_config.hpp>

namespace railvib::soil {

void add_host_parameters(const SoilConfig* soil, const track::TrackConfig* track, Parameters& p) {
  std::vector<std::string> keys;
  if (soil != nullptr) {
    std::vector<double> h, E, nu, rho, beta;
    for (std::size_t i = 0; i < soil->layers.size(); ++i) {
      const auto& l = soil->layers[i];
      if (i + 1 < soil->layers.size()) h.push_back(l.thickness_m);
      E.push_back(l.E_pa);
      nu.push_back(l.nu);
      rho.push_back(l.rho_kg_m3);
      beta.push_back(l.damping);
    }
    for (auto& [k, v] : {std::pair<const char*, std::vector<double>*>{"soil.thickness", &h}, {"soil.E", &E},
                         {"soil.nu", &nu}, {"soil.rho", &rho}, {"soil.damping", &beta}}) {
      p.set(k, *v, soil->where);
      keys.emplace_back(k);
    }
  }
  if (track != nullptr) {
    p.set("track.spacing", track->spacing_m);
    p.set("track.sleeper_length", track->sleeper_length_m);
    p.set("track.sleeper_width", track->sleeper_width_m);
    p.set("track.sleepers", static_cast<double>(track->sleepers));
    for (const char* k : {"track.spacing", "track.sleeper_length", "track.sleeper_width", "track.sleepers"}) keys.emplace_back(k);
  }
  // Reading marks them used: plugins that do not need them are not refused.
  for (const auto& k : keys) {
    if (k.rfind("soil.", 0) == 0) (void)p.numbers(k);
    else (void)p.number(k);
  }
}

std::optional<std::vector<Layer>> layers_from_parameters(const Parameters& p) {
  if (!p.has("soil.E")) return std::nullopt;
  const auto h = p.numbers("soil.thickness");
  const auto E = p.numbers("soil.E");
  const auto nu = p.numbers("soil.nu");
  const auto rho = p.numbers("soil.rho");
  const auto beta = p.numbers("soil.damping");
  if (E.empty() || nu.size() != E.size() || rho.size() != E.size() || beta.size() != E.size() || h.size() + 1 != E.size()) {
    p.fail("soil.E", "inconsistent reserved soil.* keys (one thickness per finite layer, one E, nu, rho, damping per layer)");
  }
  std::vector<Layer> layers(E.size());
  for (std::size_t i = 0; i < E.size(); ++i) {
    layers[i] = Layer{i < h.size() ? h[i] : 0.0, E[i], nu[i], rho[i], beta[i]};
  }
  check_layers(layers, p.where("soil.E"), "soil.layers");
  return layers;
}

}  // namespace railvib::soil
