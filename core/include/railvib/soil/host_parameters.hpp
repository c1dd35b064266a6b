#pragma once
// The soil as a foundation plugin sees it. A plugin receives only its
// [foundation] table. The host adds the study's [soil] layers and the track
// geometry to those Parameters under reserved dotted keys (a user cannot
// write a dotted key as a flat number there):
//   soil.thickness [m] (one per finite layer), soil.E [Pa], soil.nu,
//   soil.rho [kg/m^3], soil.damping (one per layer, half-space last);
//   track.spacing, track.sleeper_length, track.sleeper_width [m] (0: not
//   given), track.sleepers.
// Their locations point at the [soil] / [track] sections. They are marked
// used, so plugins that ignore them are unaffected.
#include <optional>
#include <vector>

#include <railvib/core/parameters.hpp>
#include <railvib/soil/soil_config.hpp>

namespace railvib::track {
struct TrackConfig;
}

namespace railvib::soil {

void add_host_parameters(const SoilConfig* soil, const track::TrackConfig* track, Parameters& p);

/// The layers from the reserved keys, or nullopt when the study had no [soil].
[[nodiscard]] std::optional<std::vector<Layer>> layers_from_parameters(const Parameters& p);

}  // namespace railvib::soil
