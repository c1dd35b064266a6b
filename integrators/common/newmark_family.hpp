#pragma once
// The Newmark family on the residual form r(q, q̇, q̈, t) = 0 (paper eq. 17):
//
//   q_{n+1} = q_n + h q̇_n + h²(½ − β) q̈_n + h² β q̈_{n+1}
//   q̇_{n+1} = q̇_n + h(1 − γ) q̈_n + h γ q̈_{n+1}
//
// solved for q̈_{n+1} by Newton iterations. With HHT-α (Hilber, Hughes &
// Taylor 1977; α ∈ [−⅓, 0], β = (1 − α)²/4, γ = ½ − α) the equation is
//
//   (1 + α) r(q_{n+1}, q̇_{n+1}, q̈_{n+1}, t_{n+1}) − α M(q_n)(q̈_{n+1} − q̈_n) = 0,
//
// with r_n(q̈) = r(q_n, q̇_n, q̈_n, t_n) + M(q_n)(q̈ − q̈_n), which for constant
// M is the classical M a_{n+1} + (1+α) g_{n+1} − α g_n = 0. α = 0 gives Newmark; β = ¼, γ = ½ is the average-
// acceleration rule (Newmark-¼: unconditionally stable, second order, no
// numerical damping: exact energy conservation on linear undamped systems).
//
// Modified Newton: the iteration matrix S = (1+α)(M_t + γh C_t + βh² K_t) − α M_t
// is factorised once and kept while the iterations converge fast; it is
// rebuilt only when they slow down (more than `refresh_after` iterations) or
// when the step size changes. For the linear track with a few Hertz
// contacts this means one factorisation for the whole run.
#include <algorithm>
#include <cmath>
#include <vector>
#include <sstream>
#include <string>

#include <Eigen/KLUSupport>
#include <Eigen/SparseCore>

#include <railvib/plugin/integrator.hpp>

namespace railvib::integrators {

struct NewmarkParameters {
  double beta = 0.25;
  double gamma = 0.5;
  double alpha = 0.0;               ///< HHT-α (≤ 0); 0: plain Newmark
  double tolerance = 1e-10;         ///< on ‖Δq̈‖ relative to ‖q̈‖
  double abs_tolerance = 1e-8;      ///< on ‖Δq̈‖ [units of q̈, m/s²]: 1 nano-g
  int max_iterations = 25;
  int refresh_after = 4;            ///< rebuild S when a step needs more iterations
};

class NewmarkFamily : public Integrator {
 public:
  explicit NewmarkFamily(NewmarkParameters p) : p_(p) {}

  void initialize(DynamicSystem& system, IntegratorState& state, double dt) override {
    const int n = system.size();
    dt_ = dt;
    r_.resize(n);
    r_old_.resize(n);
    delta_.resize(n);
    a_old_.resize(n);
    q_pred_.resize(n);
    v_pred_.resize(n);
    scratch_.resize(n);
    if (state.qdd.size() != n) state.qdd = Eigen::VectorXd::Zero(n);
    // Consistent initial acceleration: r is linear in q̈, so one Newton step
    // from q̈ = 0 solves r(q0, q̇0, q̈0, t0) = 0 exactly.
    state.qdd.setZero();
    system.jacobians(state.t, state.q, state.qd, state.qdd, dq_, dqd_, dqdd_);
    system.residual(state.t, state.q, state.qd, state.qdd, r_);
    Eigen::KLU<SparseMatrix> mass(dqdd_);
    if (mass.info() != Eigen::Success) {
      // A singular mass matrix (massless DOFs): start from rest instead, the
      // first implicit step absorbs the inconsistency.
      state.qdd.setZero();
    } else {
      state.qdd = mass.solve(-r_);
    }
    factorized_h_ = -1;
  }

  bool step(DynamicSystem& system, IntegratorState& s, double t_end, std::string& why) override {
    // A last step within round-off of dt is taken as dt: the iteration matrix
    // then stays valid (sums of steps drift by ulps from the output times).
    double h = std::min(dt_, t_end - s.t);
    if (std::abs(h - dt_) <= 1e-9 * dt_) h = dt_;
    if (!(h > 0)) {
      why = "no time left to step (t_end <= t)";
      return false;
    }
    const double beta = p_.beta, gamma = p_.gamma, alpha = p_.alpha;
    a_old_ = s.qdd;
    q_pred_ = s.q + h * s.qd + h * h * (0.5 - beta) * a_old_;
    v_pred_ = s.qd + h * (1.0 - gamma) * a_old_;
    if (alpha != 0.0) {
      // r_n(q̈) = r(q_n, q̇_n, q̈_n, t_n) + M(q_n)(q̈ − q̈_n): r is linear in q̈.
      if (m_old_.size() == 0) m_old_ = dqdd_;
      system.residual(s.t, s.q, s.qd, a_old_, r_old_);
    }
    const double t1 = s.t + h;
    Eigen::VectorXd& a = s.qdd;  // predictor: q̈_{n+1} = q̈_n
    for (int attempt = 0; attempt < 2; ++attempt) {
      if (factorized_h_ != h) refresh(system, t1, q_pred_ + h * h * beta * a, v_pred_ + h * gamma * a, a, h);
      int it = 0;
      double first_step = 0, previous_step = 0;
      for (; it < p_.max_iterations; ++it) {
        s.q = q_pred_ + h * h * beta * a;
        s.qd = v_pred_ + h * gamma * a;
        system.residual(t1, s.q, s.qd, a, r_);
        if (alpha != 0.0) {
          scratch_ = a - a_old_;
          r_ = (1.0 + alpha) * r_ - alpha * (r_old_ + m_old_ * scratch_);
        }
        if (!r_.allFinite()) {
          std::ostringstream m;
          m << "non-finite residual at t = " << t1 << " s (the model produced NaN or Inf)";
          why = m.str();
          return false;
        }
        delta_ = lu_.solve(r_);
        a -= delta_;

        const double step_norm = delta_.norm();
        if (step_norm <= p_.tolerance * a.norm() + p_.abs_tolerance) break;
        // Round-off floor: the increments stopped shrinking far below the
        // first one (the residual is as exact as double precision allows).
        if (it == 0) first_step = step_norm;
        else if (step_norm > 0.5 * previous_step && step_norm <= 1e-6 * first_step) break;
        previous_step = step_norm;
      }
      if (it < p_.max_iterations) {
        if (it > p_.refresh_after) factorized_h_ = -1;  // converge faster next step
        s.q = q_pred_ + h * h * beta * a;
        s.qd = v_pred_ + h * gamma * a;
        s.t = t1;
        if (alpha != 0.0) m_old_ = dqdd_;
        return true;
      }
      // Slow or no convergence with the old matrix: rebuild it once and retry.
      a = a_old_;
      factorized_h_ = -1;
    }
    std::ostringstream m;
    m << "Newton iterations did not converge in " << p_.max_iterations << " iterations at t = " << t1
      << " s (try a smaller dt)";
    why = m.str();
    return false;
  }

 protected:
  void refresh(DynamicSystem& system, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
               const Eigen::VectorXd& qdd, double h) {
    system.jacobians(t, q, qd, qdd, dq_, dqd_, dqdd_);
    const double alpha = p_.alpha;
    iteration_ = (1.0 + alpha) * (dqdd_ + (p_.gamma * h) * dqd_ + (p_.beta * h * h) * dq_);
    if (alpha != 0.0) iteration_ -= alpha * (m_old_.size() ? m_old_ : dqdd_);
    iteration_.makeCompressed();
    if (!analysed_ || !same_pattern(iteration_, pattern_outer_, pattern_inner_)) {
      lu_.analyzePattern(iteration_);
      pattern_outer_.assign(iteration_.outerIndexPtr(), iteration_.outerIndexPtr() + iteration_.outerSize() + 1);
      pattern_inner_.assign(iteration_.innerIndexPtr(), iteration_.innerIndexPtr() + iteration_.nonZeros());
      analysed_ = true;
    }
    lu_.factorize(iteration_);
    if (lu_.info() != Eigen::Success) throw NumericalError("Newmark: the iteration matrix is singular");
    factorized_h_ = h;
  }

  static bool same_pattern(const SparseMatrix& m, const std::vector<int>& outer, const std::vector<int>& inner) {
    return outer.size() == static_cast<std::size_t>(m.outerSize() + 1) &&
           inner.size() == static_cast<std::size_t>(m.nonZeros()) &&
           std::equal(outer.begin(), outer.end(), m.outerIndexPtr()) &&
           std::equal(inner.begin(), inner.end(), m.innerIndexPtr());
  }

  NewmarkParameters p_;
  std::vector<int> pattern_outer_, pattern_inner_;
  double dt_ = 0;
  double factorized_h_ = -1;
  bool analysed_ = false;
  SparseMatrix dq_, dqd_, dqdd_, m_old_, iteration_;
  Eigen::KLU<SparseMatrix> lu_;
  Eigen::VectorXd r_, r_old_, delta_, a_old_, q_pred_, v_pred_, scratch_;
};

/// Reads the shared Newmark parameters (tolerances) from a study section.
inline void read_newmark_tolerances(const Parameters& p, NewmarkParameters& out) {
  out.tolerance = require_positive(p, "tolerance", p.number_or("tolerance", out.tolerance));
  out.abs_tolerance = require_positive(p, "abs_tolerance", p.number_or("abs_tolerance", out.abs_tolerance));
  const auto it = p.integer_or("max_iterations", out.max_iterations);
  if (it < 1 || it > 1000) p.fail("max_iterations", "must be between 1 and 1000");
  out.max_iterations = static_cast<int>(it);
}

}  // namespace railvib::integrators
