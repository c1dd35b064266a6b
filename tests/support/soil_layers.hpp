// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A soil layer given by its shear-wave speed, as the soil tests state their
// profiles: E = 2(1 + ν) ρ c_s².
#include <railvib/soil/layered_soil.hpp>

namespace railvib::testing {

inline soil::Layer layer_of_shear_speed(double cs_m_s, double nu, double rho_kg_m3, double damping, double thickness_m = 0) {
  soil::Layer l;
  l.thickness_m = thickness_m;
  l.nu = nu;
  l.rho_kg_m3 = rho_kg_m3;
  l.E_pa = 2 * (1 + nu) * rho_kg_m3 * cs_m_s * cs_m_s;
  l.damping = damping;
  return l;
}

}  // namespace railvib::testing
