// SPDX-License-Identifier: BSD-3-Clause
// The general implicit-stage solver of the plugin SDK (implicit_stage.hpp):
// modified Newton on the assembled iteration matrix
//   J = c_q ∂r/∂q + c_v ∂r/∂q̇ + c_a ∂r/∂q̈,
// factorised by SuiteSparse KLU, kept while the iterations converge fast,
// rebuilt (re-analysed only if its pattern changed) when a stage needed more
// than refresh_after iterations or failed with a stale matrix.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include <Eigen/KLUSupport>

#include <railvib/core/error.hpp>
#include <railvib/plugin/dynamic_system.hpp>
#include <railvib/plugin/implicit_stage.hpp>
#include <railvib/plugin/integrator.hpp>

namespace railvib::sdk {

namespace {

class NewtonStageSolver final : public StageSolver {
 public:
  NewtonStageSolver(DynamicSystem& system, const StageCoefficients& c, const NewtonOptions& o)
      : system_(system), c_(c), o_(o), n_(system.size()) {
    r_.resize(n_);
    delta_.resize(n_);
    x0_.resize(n_);
  }

  const StageCoefficients& coefficients() const override { return c_; }
  int iterations() const override { return iterations_; }

  bool solve(const ImplicitStage& s, Eigen::VectorXd& x, Eigen::VectorXd& q, Eigen::VectorXd& v, Eigen::VectorXd& a,
             std::string& why) override {
    const double tol = o_.tolerance * system_.force_scale();
    x0_ = x;
    iterations_ = 0;
    for (int attempt = 0; attempt < 2; ++attempt) {
      const bool fresh = stale_;
      if (stale_) refresh(s, x, q, v, a);
      double previous = std::numeric_limits<double>::infinity();
      for (int it = 0; it < o_.max_iterations; ++it) {
        evaluate(s, x, q, v, a);
        ++iterations_;
        if (!r_.allFinite()) {
          std::ostringstream m;
          Eigen::Index bad = 0;
          while (bad + 1 < r_.size() && std::isfinite(r_[bad])) ++bad;
          m << "non-finite residual at t = " << s.t << " s at " << system_.dof_name(static_cast<int>(bad))
            << " (the model produced NaN or Inf: reduce dt, and check the stiffness and mass values)";
          why = m.str();
          return false;
        }
        if (r_.lpNorm<Eigen::Infinity>() <= tol) return done(it);
        delta_ = lu_.solve(r_);
        x -= delta_;
        const double step = delta_.lpNorm<Eigen::Infinity>(), size = x.lpNorm<Eigen::Infinity>();
        // Round-off: the increment is at the last bits of x, or stopped
        // halving far inside the converged range.
        if (step <= 64 * std::numeric_limits<double>::epsilon() * size ||
            (step > 0.5 * previous && step <= 1e-8 * size)) {
          stage_state(s, x, q, v, a);
          return done(it + 1);
        }
        previous = step;
      }
      if (fresh) break;  // a fresh matrix did not help: a real divergence
      x = x0_;           // retry once with a matrix built for this stage
      stale_ = true;
    }
    Eigen::Index worst = 0;
    r_.cwiseAbs().maxCoeff(&worst);
    std::ostringstream m;
    m << "Newton iterations did not converge in " << o_.max_iterations << " iterations at t = " << s.t
      << " s: largest residual " << std::abs(r_[worst]) << " at " << system_.dof_name(static_cast<int>(worst))
      << " (tolerance " << tol << "; try a smaller dt)";
    why = m.str();
    return false;
  }

 private:
  void stage_state(const ImplicitStage& s, const Eigen::VectorXd& x, Eigen::VectorXd& q, Eigen::VectorXd& v,
                   Eigen::VectorXd& a) const {
    q = *s.q_hat + c_.c_q * x;
    v = *s.v_hat + c_.c_v * x;
    if (s.a_hat != nullptr) a = *s.a_hat + c_.c_a * x;
    else a = c_.c_a * x;
  }

  void evaluate(const ImplicitStage& s, const Eigen::VectorXd& x, Eigen::VectorXd& q, Eigen::VectorXd& v,
                Eigen::VectorXd& a) {
    stage_state(s, x, q, v, a);
    system_.residual(s.t, q, v, a, r_);
  }

  bool done(int iterations) {
    if (iterations > o_.refresh_after) stale_ = true;  // converge faster at the next stage
    return true;
  }

  void refresh(const ImplicitStage& s, const Eigen::VectorXd& x, Eigen::VectorXd& q, Eigen::VectorXd& v,
               Eigen::VectorXd& a) {
    stage_state(s, x, q, v, a);
    system_.jacobians(s.t, q, v, a, dq_, dqd_, dqdd_);
    j_ = c_.c_a * dqdd_ + c_.c_v * dqd_ + c_.c_q * dq_;
    j_.makeCompressed();
    const bool same = outer_.size() == static_cast<std::size_t>(j_.outerSize() + 1) &&
                      inner_.size() == static_cast<std::size_t>(j_.nonZeros()) &&
                      std::equal(outer_.begin(), outer_.end(), j_.outerIndexPtr()) &&
                      std::equal(inner_.begin(), inner_.end(), j_.innerIndexPtr());
    if (!same) {
      lu_.analyzePattern(j_);
      outer_.assign(j_.outerIndexPtr(), j_.outerIndexPtr() + j_.outerSize() + 1);
      inner_.assign(j_.innerIndexPtr(), j_.innerIndexPtr() + j_.nonZeros());
    }
    lu_.factorize(j_);
    if (lu_.info() != Eigen::Success) throw NumericalError("implicit stage: the iteration matrix is singular");
    stale_ = false;
  }

  DynamicSystem& system_;
  StageCoefficients c_;
  NewtonOptions o_;
  int n_;
  bool stale_ = true;
  int iterations_ = 0;
  SparseMatrix dq_, dqd_, dqdd_, j_;
  std::vector<int> outer_, inner_;
  Eigen::KLU<SparseMatrix> lu_;
  Eigen::VectorXd r_, delta_, x0_;
};

}  // namespace

std::unique_ptr<StageSolver> make_newton_stage_solver(DynamicSystem& system, const StageCoefficients& coefficients,
                                                      const NewtonOptions& options) {
  return std::make_unique<NewtonStageSolver>(system, coefficients, options);
}

void consistent_acceleration(DynamicSystem& system, IntegratorState& state, const NewtonOptions& options) {
  const int n = system.size();
  if (state.qdd.size() != n) state.qdd = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n), q(n), v(n), a(n);
  try {
    auto solver = system.make_stage_solver({0.0, 0.0, 1.0}, options);
    std::string why;
    if (solver->solve(ImplicitStage{state.t, &state.q, &state.qd, nullptr}, x, q, v, a, why)) state.qdd = x;
    else state.qdd.setZero();
  } catch (const NumericalError&) {
    state.qdd.setZero();
  }
}

}  // namespace railvib::sdk
