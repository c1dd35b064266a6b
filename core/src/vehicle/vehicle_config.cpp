#include <railvib/vehicle/vehicle_config.hpp>

#include <railvib/core/checks.hpp>

namespace railvib::vehicle {

void VehicleConfig::validate() const {
  checks::non_negative("VehicleConfig.speed_m_s", speed_m_s);
  checks::positive("VehicleConfig.wheel_radius_m", wheel_radius_m);
  if (hertz_from_radii) hertz.validate();
  checks::positive("VehicleConfig.hertz_constant_n_m1_5", hertz_constant_n_m1_5);
  vehicle::validate(composition, wheel_radius_m);
}

}  // namespace railvib::vehicle
