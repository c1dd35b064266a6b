#include <railvib/vehicle/hertz.hpp>

#include <cmath>

namespace railvib::vehicle {

double hertz_constant(const HertzGeometry& g) {
  const double c1 = 1 / g.wheel_radius_m + 1 / g.rail_longitudinal_radius_m;
  const double c2 = 1 / g.wheel_profile_radius_m + 1 / g.rail_head_radius_m;
  const double Re = std::sqrt(1 / (c1 * c2));
  const double Estar = g.young_modulus_pa / (2 * (1 - g.poisson_ratio * g.poisson_ratio));
  return 4.0 / 3.0 * Estar * std::sqrt(Re);
}

}  // namespace railvib::vehicle
