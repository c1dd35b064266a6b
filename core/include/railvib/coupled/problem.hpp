#pragma once
// Problem: a coupled vehicle/track run as a C++ caller states it, without a
// study file (paper §5, eq. 17): the track on its foundation, the vehicle
// built at its running speed, the rail profile under the wheels and the
// single-wheel Hertz constant of the contact (a wheelset's force is
// N = 2·K_Hz·δ^{3/2}, DESIGN §3). Each quantity is given once: the speed is
// the one the vehicle model was built with (VehicleModel::speed_m_s).
#include <memory>

#include <railvib/irregularity/rail_profile.hpp>
#include <railvib/track/track_model.hpp>
#include <railvib/vehicle/vehicle_model.hpp>

namespace railvib::coupled {

struct Problem {
  std::shared_ptr<const track::TrackModel> track;
  std::shared_ptr<const vehicle::VehicleModel> vehicle;  ///< built with VehicleModelOptions::speed_m_s > 0
  /// The rail irregularity h(x); smooth by default. Outside its sampled
  /// range it is zero: cover the wheels' travel (Passage::x_begin_m/x_end_m).
  irregularity::RailProfile profile;
  double hertz_constant_n_m1_5 = 0;  ///< single wheel, N/m^1.5

  [[nodiscard]] double speed_m_s() const { return vehicle ? vehicle->speed_m_s : 0.0; }

  /// Throws InputError naming the field ("Problem.hertz_constant_n_m1_5"):
  /// a track whose foundation exists in the time domain, a vehicle with
  /// wheelsets moving at a speed > 0 on no rigid rail of its own, K_Hz > 0.
  void validate() const;
};

}  // namespace railvib::coupled
