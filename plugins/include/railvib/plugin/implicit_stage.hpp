// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Implicit stages: what every implicit one-step scheme has to solve, and the
// solvers an integrator plugin gets for it from the system (plugin SDK).
//
// Newmark, HHT-α, generalized-α, Bathe's sub-steps, backward Euler … all
// reduce each (sub-)step to one *stage*: find x such that
//
//   r(q̂ + c_q x,  v̂ + c_v x,  â + c_a x,  t) = 0                    (paper eq. 17)
//
// with known vectors q̂, v̂, â and scalars c_q, c_v, c_a set by the scheme
// (Newmark: x = q̈_{n+1}, q̂ = q_n + h q̇_n + h²(½ − β) q̈_n,
// v̂ = q̇_n + h(1 − γ) q̈_n, â = 0, c_q = βh², c_v = γh, c_a = 1). Newton's
// iteration matrix is J = c_q ∂r/∂q + c_v ∂r/∂q̇ + c_a ∂r/∂q̈.
//
// A StageSolver is bound to one set of coefficients (its iteration matrix is
// factorised once) and solves stages at any q̂, v̂, â, t. Get one with
// DynamicSystem::make_stage_solver(): a system with structure (the coupled
// vehicle/track system: linear track, a few Hertz contacts) returns its fast
// structured solver; any other system gets make_newton_stage_solver(), a
// modified Newton on the assembled sparse Jacobians (SuiteSparse KLU).
//
// Convergence (both solvers, `NewtonOptions`): the residual, scaled by the
// forces in play, ‖r‖∞ ≤ tolerance · DynamicSystem::force_scale() (a system
// without a force scale, 0, is iterated to round-off); or the
// increments at the round-off level of the solution — ‖Δx‖∞ ≤ 64 ε ‖x‖∞, or
// no longer halving once below 1e-8 ‖x‖∞ — where further iterations cannot
// improve it. A stage that does not converge in max_iterations reports the
// time, the largest scaled residual and the DOF it sits on
// (DynamicSystem::dof_name()).
#include <memory>
#include <string>

#include <Eigen/Core>

#include <railvib/core/parameters.hpp>

namespace railvib::sdk {

class DynamicSystem;

/// q = q̂ + c_q x, q̇ = v̂ + c_v x, q̈ = â + c_a x (units: c_q in s², c_v in s
/// when x is an acceleration; any consistent choice works).
struct StageCoefficients {
  double c_q = 0;
  double c_v = 0;
  double c_a = 1;
  friend bool operator==(const StageCoefficients&, const StageCoefficients&) = default;
};

struct NewtonOptions {
  double tolerance = 1e-9;  ///< on ‖r‖∞, relative to DynamicSystem::force_scale()
  int max_iterations = 25;
  /// Modified Newton (assembled solver): the iteration matrix is rebuilt at
  /// the next stage when one needs more iterations than this.
  int refresh_after = 4;
};

/// The known part of one stage. `a_hat` may be null (â = 0). Vectors have the
/// system's size().
struct ImplicitStage {
  double t = 0;  ///< s, time at which r is evaluated
  const Eigen::VectorXd* q_hat = nullptr;
  const Eigen::VectorXd* v_hat = nullptr;
  const Eigen::VectorXd* a_hat = nullptr;
};

class StageSolver {
 public:
  virtual ~StageSolver() = default;

  [[nodiscard]] virtual const StageCoefficients& coefficients() const = 0;

  /// Solves the stage for x (on entry: the initial guess). On success returns
  /// true and leaves in q, v, a the stage's q̂ + c_q x, v̂ + c_v x, â + c_a x.
  /// On failure returns false with the reason (time, worst DOF) in `why`.
  /// Vectors of size(). A structured solver allocates nothing per stage; the
  /// assembled one only when it rebuilds its iteration matrix.
  virtual bool solve(const ImplicitStage& stage, Eigen::VectorXd& x, Eigen::VectorXd& q, Eigen::VectorXd& v,
                     Eigen::VectorXd& a, std::string& why) = 0;

  /// Newton iterations (residual evaluations) of the last solve.
  [[nodiscard]] virtual int iterations() const = 0;
};

/// The general solver: modified Newton on the assembled J (jacobians(),
/// SuiteSparse KLU; re-analysed when the pattern changes, refactorised when
/// the iterations slow down). Throws NumericalError if J is singular.
[[nodiscard]] std::unique_ptr<StageSolver> make_newton_stage_solver(DynamicSystem& system,
                                                                    const StageCoefficients& coefficients,
                                                                    const NewtonOptions& options);

struct IntegratorState;

/// Sets state.qdd to the acceleration consistent with r(q, q̇, q̈, t) = 0 at
/// the state's t, q, q̇: the stage with c_q = c_v = 0, c_a = 1 (r is linear
/// in q̈). Where the mass matrix is singular (massless DOFs) it sets q̈ = 0
/// instead: the first implicit step then absorbs the inconsistency.
void consistent_acceleration(DynamicSystem& system, IntegratorState& state, const NewtonOptions& options);

/// Reads `tolerance` (relative, > 0 and < 1e-2) and `max_iterations`
/// (1..1000) of an implicit integrator's section; InputError naming the key.
[[nodiscard]] inline NewtonOptions read_newton_options(const Parameters& p, NewtonOptions o = {}) {
  o.tolerance = require_positive(p, "tolerance", p.number_or("tolerance", o.tolerance));
  if (o.tolerance >= 1e-2) p.fail("tolerance", "must be < 1e-2 (a relative residual tolerance)");
  const auto it = p.integer_or("max_iterations", o.max_iterations);
  if (it < 1 || it > 1000) p.fail("max_iterations", "must be between 1 and 1000");
  o.max_iterations = static_cast<int>(it);
  return o;
}

}  // namespace railvib::sdk

// The names before the SDK had one namespace (issue 22), for existing plugins and code.
namespace railvib {
using sdk::StageCoefficients;
using sdk::NewtonOptions;
using sdk::ImplicitStage;
using sdk::StageSolver;
using sdk::make_newton_stage_solver;
using sdk::consistent_acceleration;
using sdk::read_newton_options;
}  // namespace railvib
