// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One horizontal layer of a visco-elastic soil (DESIGN §3–4): thickness,
// Young's modulus, Poisson's ratio, density and hysteretic damping ratio β
// (complex Lamé moduli μ(1 + 2iβ), λ(1 + 2iβ)). A soil is a list of layers,
// top to bottom; the last is the half-space (thickness 0). Defined in the
// SDK because it crosses the plugin boundary (PluginContext); the soil
// module checks and uses it (railvib/soil/layer.hpp).
#include <cmath>

namespace railvib::sdk {

struct SoilLayer {
  double thickness_m = 0;
  double E_pa = 0;
  double nu = 0;
  double rho_kg_m3 = 0;
  double damping = 0;  ///< hysteretic damping ratio β

  [[nodiscard]] double shear_modulus_pa() const { return E_pa / (2 * (1 + nu)); }
  [[nodiscard]] double shear_speed_m_s() const { return std::sqrt(shear_modulus_pa() / rho_kg_m3); }
  [[nodiscard]] double pressure_speed_m_s() const {
    return std::sqrt(2 * shear_modulus_pa() * (1 - nu) / (1 - 2 * nu) / rho_kg_m3);
  }
  bool operator==(const SoilLayer&) const = default;
};

}  // namespace railvib::sdk

// The name before the SDK had one namespace (issue 22): the soil library's.
namespace railvib::soil {
using Layer = sdk::SoilLayer;
}  // namespace railvib::soil
