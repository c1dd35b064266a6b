#pragma once
// DynamicSystem: the residual form of the coupled equations (paper eq. 17),
// the only view of the physics an integrator gets.
//
//   r(q, q̇, q̈, t) = M(q) q̈ + h(q, q̇, t) − f(q, q̇, t) = 0
//
// with its Jacobian blocks ∂r/∂q, ∂r/∂q̇, ∂r/∂q̈ as sparse matrices, and,
// for explicit schemes, the acceleration q̈ = a(q, q̇, t). Implementations
// allocate nothing in residual() and acceleration() once constructed (the
// integrator provides vectors of size()); jacobians() is called only when an
// implicit scheme refreshes its iteration matrix.
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace railvib {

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
};

}  // namespace railvib
