// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// PluginContext: what the host knows beyond a plugin's own study section and
// gives it when it makes an object. A foundation whose model comes from the
// site — the exact layered soil, a CLM fitted to it — reads the soil and the
// sleeper footprint here, typed, instead of re-parsing them. In a study the
// host fills it from [soil] and [track]; a C++ caller fills what it knows
// (host/plugin_loader.hpp: foundation_context()). Empty members: not known.
#include <vector>

#include <railvib/plugin/soil_layer.hpp>

namespace railvib::sdk {

struct PluginContext {
  /// The soil under the track, top to bottom, the half-space last.
  std::vector<SoilLayer> soil_layers;
  int sleepers = 0;
  double sleeper_spacing_m = 0;
  double sleeper_length_m = 0;  ///< footprint across the track
  double sleeper_width_m = 0;   ///< footprint along the track
};

}  // namespace railvib::sdk

// The names before the SDK had one namespace (issue 22), for existing plugins and code.
namespace railvib {
using sdk::PluginContext;
}  // namespace railvib
