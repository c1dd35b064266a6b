// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A study's coupled system built from its problem (study::problem_of: the
// models, the rail profile over the passage and the contact surface of
// `railvib simulate`), its leading wheelset 5 m along the track at t = 0, and
// its static start from every wheel 10 µm into the rail (a contact stiffness
// to start from; the static equilibrium's damped Newton takes it from there).
#include <railvib/coupled/simulation.hpp>
#include <railvib/study/study.hpp>

namespace railvib::testing {

inline coupled::CoupledSystem coupled_system_of(const Study& study) { return {study::problem_of(study), 5.0}; }

inline IntegratorState static_start(coupled::CoupledSystem& system) {
  IntegratorState s{0.0, Eigen::VectorXd::Zero(system.size()), Eigen::VectorXd::Zero(system.size()),
                    Eigen::VectorXd::Zero(system.size())};
  for (int w = 0; w < system.wheelsets(); ++w) s.q[system.wheel_dof(w)] = system.surface_height(w, 0.0) - 1e-5;
  coupled::solve_static_equilibrium(system, 0.0, s.q);
  return s;
}

}  // namespace railvib::testing
