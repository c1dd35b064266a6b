#pragma once
// A coupled vehicle/track run: static equilibrium of vehicle + track under
// gravity first (DESIGN §3: no drop-in transient), then time integration,
// sampled every output_dt.
#include <string>
#include <vector>

#include <railvib/coupled/coupled_system.hpp>

namespace railvib::coupled {

struct SimulationResult {
  std::vector<double> time_s;
  std::vector<std::vector<double>> ground_force_n;   ///< [sample][sleeper], positive downward
  std::vector<std::vector<double>> contact_force_n;  ///< [sample][wheelset], leading first
  int steps = 0;
  int static_newton_iterations = 0;
  double speed_m_s = 0;
};

/// Static equilibrium r(q, 0, 0, t) = 0 by damped Newton from `q` (updated in
/// place). Throws NumericalError when it does not converge.
int solve_static_equilibrium(CoupledSystem& system, double t, Eigen::VectorXd& q);

}  // namespace railvib::coupled
