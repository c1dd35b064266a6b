// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// DynamicSystem: the residual form of the coupled equations (paper eq. 17),
// the only view of the physics an integrator gets.
//
//   r(q, q̇, q̈, t) = M(q) q̈ + h(q, q̇, t) − f(q, q̇, t) = 0
//
// with its Jacobian blocks ∂r/∂q, ∂r/∂q̇, ∂r/∂q̈ as sparse matrices, and,
// for explicit schemes, the acceleration q̈ = a(q, q̇, t). r is linear in q̈.
// Implementations allocate nothing in residual() and acceleration() once
// constructed (the integrator provides vectors of size()); jacobians() is
// called only when an implicit scheme refreshes its iteration matrix.
//
// Implicit schemes solve their steps through make_stage_solver()
// (implicit_stage.hpp). The default is the general assembled Newton solver; a
// system with exploitable structure overrides it with a faster solver of the
// same stages (the structured-system extension). force_scale() and
// dof_name() serve the solvers' convergence test and their messages.
#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <railvib/plugin/implicit_stage.hpp>

namespace railvib::sdk {

using SparseMatrix = Eigen::SparseMatrix<double>;

class DynamicSystem {
 public:
  virtual ~DynamicSystem() = default;

  /// Number of configuration parameters n (q, q̇, q̈ all have size n).
  [[nodiscard]] virtual int size() const = 0;

  /// r = r(q, q̇, q̈, t).
  virtual void residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                        const Eigen::VectorXd& qdd, Eigen::VectorXd& r) = 0;

  /// The tangent blocks at (q, q̇, q̈, t): K_t = ∂r/∂q, C_t = ∂r/∂q̇,
  /// M_t = ∂r/∂q̈. The sparsity pattern may change between calls (moving
  /// contacts); an integrator re-analyses its factorisation when it does.
  virtual void jacobians(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                         const Eigen::VectorXd& qdd, SparseMatrix& dr_dq, SparseMatrix& dr_dqd,
                         SparseMatrix& dr_dqdd) = 0;

  /// q̈ = a(q, q̇, t), for explicit schemes. Returns false when the system
  /// cannot give it (e.g. a singular mass matrix).
  virtual bool acceleration(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            Eigen::VectorXd& qdd) {
    (void)t;
    (void)q;
    (void)qd;
    (void)qdd;
    return false;
  }

  /// A solver of the implicit stages r(q̂ + c_q x, v̂ + c_v x, â + c_a x, t) = 0
  /// with these coefficients. Default: make_newton_stage_solver(*this, …).
  /// Throws NumericalError when the iteration matrix is singular.
  [[nodiscard]] virtual std::unique_ptr<StageSolver> make_stage_solver(const StageCoefficients& coefficients,
                                                                       const NewtonOptions& options) {
    return make_newton_stage_solver(*this, coefficients, options);
  }

  /// The size of the forces in play [N] (e.g. the weight of everything that
  /// moves): the Newton solvers converge when ‖r‖∞ ≤ tolerance · force_scale().
  /// 0 (the default: no scale known) makes them iterate to round-off.
  [[nodiscard]] virtual double force_scale() const { return 0.0; }

  /// What DOF i is, for messages ("rail deflection at x = 12.3 m").
  [[nodiscard]] virtual std::string dof_name(int i) const { return "DOF " + std::to_string(i); }
};

}  // namespace railvib::sdk

// The names before the SDK had one namespace (issue 22), for existing plugins and code.
namespace railvib {
using sdk::SparseMatrix;
using sdk::DynamicSystem;
}  // namespace railvib
