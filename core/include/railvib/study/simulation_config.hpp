#pragma once
// [simulation] of a study (DESIGN §5): how the coupled vehicle/track run is
// integrated and sampled.
//
//   integrator = "newmark"   integrator plugin; its own keys in [simulation.<name>]
//   dt = 1e-4                s, time step (initial step for adaptive schemes)
//   output_dt = 1e-3         s, sampling of the outputs (a multiple of dt)
//   start_x = -10.0          m, leading wheelset at t = 0 (default: 10 m
//                            before the flexible track, on the rigid part)
//   duration = …             s, default: until the last wheelset is 10 m past
//                            the flexible track
#include <optional>
#include <string>

#include <railvib/core/parameters.hpp>

namespace railvib {

struct SimulationConfig {
  std::string integrator = "newmark";
  SourceLocation where_integrator;
  Parameters integrator_parameters;
  double dt_s = 1e-4;
  double output_dt_s = 1e-3;
  std::optional<double> start_x_m;
  std::optional<double> duration_s;
};

}  // namespace railvib
