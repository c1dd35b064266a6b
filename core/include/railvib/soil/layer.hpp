#pragma once
// One horizontal layer of a visco-elastic soil (DESIGN §3–4): thickness,
// Young's modulus, Poisson's ratio, density and hysteretic damping ratio β
// (complex Lamé moduli μ(1 + 2iβ), λ(1 + 2iβ)). A soil is a list of layers,
// top to bottom; the last is the half-space (thickness 0).
#include <string>
#include <vector>

#include <railvib/core/error.hpp>

namespace railvib::soil {

struct Layer {
  double thickness_m = 0;
  double E_pa = 0;
  double nu = 0;
  double rho_kg_m3 = 0;
  double damping = 0;  ///< hysteretic damping ratio β

  [[nodiscard]] double shear_modulus_pa() const { return E_pa / (2 * (1 + nu)); }
  [[nodiscard]] double shear_speed_m_s() const;
  [[nodiscard]] double pressure_speed_m_s() const;
};

/// What is wrong with layer i of n: the field ("E_pa", …; empty when the
/// layer is valid) and the reason. Rules: E > 0, −1 < ν < 0.5, ρ > 0,
/// 0 ≤ β < 0.5, finite thickness > 0 except for the last (the half-space),
/// whose thickness is ignored.
struct LayerProblem {
  std::string field;
  std::string reason;
};
[[nodiscard]] LayerProblem layer_problem(const Layer& layer, std::size_t i, std::size_t n);

}  // namespace railvib::soil
