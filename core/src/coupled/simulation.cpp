#include <railvib/coupled/simulation.hpp>

#include <cmath>
#include <sstream>

#include <Eigen/KLUSupport>

#include <railvib/irregularity/irregularity_config.hpp>
#include <railvib/vehicle/rigid_track.hpp>

namespace railvib::coupled {

int solve_static_equilibrium(CoupledSystem& system, double t, Eigen::VectorXd& q) {
  const int n = system.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd r(n), trial(n), r_trial(n);
  SparseMatrix K, C, M;
  Eigen::KLU<SparseMatrix> lu;
  bool analysed = false;
  system.residual(t, q, zero, zero, r);
  const double scale = std::max(1.0, r.lpNorm<Eigen::Infinity>());
  for (int it = 1; it <= 60; ++it) {
    system.jacobians(t, q, zero, zero, K, C, M);
    K.makeCompressed();
    if (!analysed) {
      lu.analyzePattern(K);
      analysed = true;
    }
    lu.factorize(K);
    if (lu.info() != Eigen::Success) throw NumericalError("static equilibrium: singular stiffness (a wheelset without contact?)");
    const Eigen::VectorXd step = lu.solve(-r);
    // Backtracking on the residual norm: the Hertz law has no stiffness at
    // zero penetration, so a full step may lift a wheel off.
    double lambda = 1.0;
    for (int k = 0; k < 30; ++k, lambda *= 0.5) {
      trial = q + lambda * step;
      system.residual(t, trial, zero, zero, r_trial);
      if (r_trial.norm() < r.norm() || k == 29) break;
    }
    q = trial;
    r = r_trial;
    if (r.lpNorm<Eigen::Infinity>() <= 1e-9 * scale && (lambda * step).lpNorm<Eigen::Infinity>() <= 1e-13) return it;
  }
  throw NumericalError("static equilibrium of vehicle and track did not converge in 60 Newton iterations");
}

}  // namespace railvib::coupled
