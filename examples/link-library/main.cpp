// Using railvib from your own code: build the Mévergnies track in C++, take
// the CLM foundation from its plugin, and print the direct receptance.
#include <cmath>
#include <cstdio>

#include <railvib/host/plugin_loader.hpp>
#include <railvib/track/receptance.hpp>

int main() {
  railvib::track::TrackConfig track;  // defaults: the paper's Table 3 track
  railvib::Parameters clm("foundation", {"main.cpp", 0, 0});
  clm.set("mass", 460.0);
  clm.set("k", 40e6);
  clm.set("c", 426e3);
  clm.set("k_coupling", 63e6);
  clm.set("c_coupling", -73e3);
  const railvib::PluginLoader plugins;  // built-in plugins next to the installed library
  const railvib::track::TrackModel model(track, plugins.make_foundation("clm", clm));
  const auto r = railvib::track::track_receptance(model, {1.0, 10.0, 50.0, 100.0});
  std::printf("frequency_hz,direct_db_re_1m_per_n\n");
  for (std::size_t i = 0; i < r.frequency_hz.size(); ++i) {
    std::printf("%g,%.3f\n", r.frequency_hz[i], 20 * std::log10(std::abs(r.direct_m_per_n[i])));
  }
  return 0;
}
