// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A linear system M q̈ + C q̇ + K q = f as a DynamicSystem, for the
// integrator tests (known solutions), with a NaN injected after nan_after.
#include <cmath>
#include <initializer_list>

#include <Eigen/SparseCholesky>

#include <railvib/plugin/dynamic_system.hpp>

namespace railvib::testing {

// M q̈ + C q̇ + K q = f, in the residual form r = M q̈ + C q̇ + K q − f.
class LinearSystem final : public DynamicSystem {
 public:
  LinearSystem(SparseMatrix m, SparseMatrix c, SparseMatrix k, Eigen::VectorXd f)
      : M(std::move(m)), C(std::move(c)), K(std::move(k)), F(std::move(f)), mass_(M) {}
  int size() const override { return static_cast<int>(M.rows()); }
  void residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                Eigen::VectorXd& r) override {
    r = M * qdd + C * qd + K * q - F;
    if (t > nan_after) r[0] = std::nan("");
  }
  void jacobians(double, const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&, SparseMatrix& dq,
                 SparseMatrix& dqd, SparseMatrix& dqdd) override {
    dq = K;
    dqd = C;
    dqdd = M;
  }
  bool acceleration(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::VectorXd& qdd) override {
    qdd = mass_.solve(F - C * qd - K * q);
    if (t > nan_after) qdd[0] = std::nan("");
    return true;
  }
  SparseMatrix M, C, K;
  Eigen::VectorXd F;
  double nan_after = 1e300;

 private:
  Eigen::SimplicialLDLT<SparseMatrix> mass_;
};

inline SparseMatrix diag(std::initializer_list<double> v) {
  SparseMatrix m(static_cast<Eigen::Index>(v.size()), static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double x : v) {
    m.insert(i, i) = x;
    ++i;
  }
  return m;
}

}  // namespace railvib::testing
