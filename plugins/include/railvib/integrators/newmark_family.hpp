// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The Newmark family on the residual form r(q, q̇, q̈, t) = 0 (paper eq. 17),
// as the generalized-α method of Chung & Hulbert (1993):
//
//   q_{n+1} = q_n + h q̇_n + h²(½ − β) q̈_n + h² β q̈_{n+1}
//   q̇_{n+1} = q̇_n + h(1 − γ) q̈_n + h γ q̈_{n+1}
//   r(q_{n+1−α_f}, q̇_{n+1−α_f}, q̈_{n+1−α_m}, t_{n+1−α_f}) = 0,
//
// with x_{n+1−α} = (1 − α) x_{n+1} + α x_n. Each step is one implicit stage
// (plugin SDK, implicit_stage.hpp) in the unknown x = q̈_{n+1}:
//   q̂ = (1 − α_f) q̃ + α_f q_n,  v̂ = (1 − α_f) ṽ + α_f q̇_n,  â = α_m q̈_n,
//   c_q = (1 − α_f) β h²,  c_v = (1 − α_f) γ h,  c_a = 1 − α_m,
// q̃, ṽ the Newmark predictors. α_m = α_f = 0 is Newmark (β = ¼, γ = ½: the
// average-acceleration rule, "Newmark-¼", energy-conserving on linear
// undamped systems); α_m = 0, α_f = −α is HHT-α (Hilber, Hughes & Taylor
// 1977). For linear systems the equation is Chung & Hulbert's
// M a_{n+1−α_m} + C v_{n+1−α_f} + K q_{n+1−α_f} = f(t_{n+1−α_f}); for
// nonlinear forces (the Hertz contacts) they are evaluated at the
// generalized midpoint, a second-order choice (Erlicher, Bonaventura &
// Bursi 2002) that needs no force from the previous step.
//
// The stage solver comes from the system (DynamicSystem::make_stage_solver):
// the coupled vehicle/track system's structured solver, or the SDK's
// assembled modified Newton; it is made once per step size.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <railvib/integrators/step.hpp>
#include <railvib/plugin/integrator.hpp>

namespace railvib::sdk {

struct NewmarkParameters {
  double beta = 0.25;
  double gamma = 0.5;
  double alpha_m = 0.0;
  double alpha_f = 0.0;
  NewtonOptions newton;
  /// false: the SDK's assembled Newton solver even where the system offers a
  /// structured one (study key `solver = "assembled"`, a cross-check).
  bool structured = true;
};

/// Reads the keys every Newmark-family plugin shares: tolerance,
/// max_iterations and solver = "system" (default) | "assembled".
inline void read_family_keys(const Parameters& p, NewmarkParameters& n) {
  n.newton = read_newton_options(p);
  const std::string solver = p.string_or("solver", "system");
  if (solver != "system" && solver != "assembled") p.fail("solver", "must be \"system\" or \"assembled\"");
  n.structured = solver == "system";
}

class NewmarkFamily : public Integrator {
 public:
  explicit NewmarkFamily(NewmarkParameters p) : p_(p) {}

  void initialize(DynamicSystem& system, IntegratorState& state, double dt) override {
    const int n = system.size();
    dt_ = dt;
    for (Eigen::VectorXd* v : {&q_pred_, &v_pred_, &q_hat_, &v_hat_, &a_hat_, &x_, &q_stage_, &v_stage_, &a_stage_})
      v->setZero(n);
    solver_.reset();
    odd_.reset();
    consistent_acceleration(system, state, p_.newton);
  }

  bool step(DynamicSystem& system, IntegratorState& s, double t_end, std::string& why) override {
    double h = 0;
    if (!next_step(dt_, s.t, t_end, true, h, why)) return false;
    StageSolver& solver = solver_for(system, h);
    const double beta = p_.beta, gamma = p_.gamma, am = p_.alpha_m, af = p_.alpha_f;
    {
      const double cq = h * h * (0.5 - beta), cv = h * (1.0 - gamma);
      const double *q = s.q.data(), *v = s.qd.data(), *a = s.qdd.data();
      double *qp = q_pred_.data(), *vp = v_pred_.data();
      for (Eigen::Index i = 0; i < s.q.size(); ++i) {  // the predictors, in one pass
        qp[i] = q[i] + h * v[i] + cq * a[i];
        vp[i] = v[i] + cv * a[i];
      }
    }
    ImplicitStage stage{s.t + (1.0 - af) * h, &q_pred_, &v_pred_, nullptr};
    if (af != 0.0) {
      q_hat_ = (1.0 - af) * q_pred_ + af * s.q;
      v_hat_ = (1.0 - af) * v_pred_ + af * s.qd;
      stage.q_hat = &q_hat_;
      stage.v_hat = &v_hat_;
    }
    if (am != 0.0) {
      a_hat_ = am * s.qdd;
      stage.a_hat = &a_hat_;
    }
    x_ = s.qdd;  // predictor q̈_{n+1} = q̈_n
    if (!solver.solve(stage, x_, q_stage_, v_stage_, a_stage_, why)) return false;
    if (af == 0.0 && am == 0.0) {
      s.q.swap(q_stage_);  // the stage is the new state
      s.qd.swap(v_stage_);
    } else {
      s.q = q_pred_ + (h * h * beta) * x_;
      s.qd = v_pred_ + (h * gamma) * x_;
    }
    s.qdd.swap(x_);
    s.t += h;
    return true;
  }

 protected:
  StageSolver& solver_for(DynamicSystem& system, double h) {
    const double af = p_.alpha_f;
    const StageCoefficients c{(1.0 - af) * p_.beta * h * h, (1.0 - af) * p_.gamma * h, 1.0 - p_.alpha_m};
    std::unique_ptr<StageSolver>& slot = h == dt_ ? solver_ : odd_;
    if (!slot || !(slot->coefficients() == c)) slot = make_solver(system, c);
    return *slot;
  }

  std::unique_ptr<StageSolver> make_solver(DynamicSystem& system, const StageCoefficients& c) const {
    return p_.structured ? system.make_stage_solver(c, p_.newton) : make_newton_stage_solver(system, c, p_.newton);
  }

  NewmarkParameters p_;
  double dt_ = 0;
  std::unique_ptr<StageSolver> solver_, odd_;  ///< for dt, and for a shorter last step
  Eigen::VectorXd q_pred_, v_pred_, q_hat_, v_hat_, a_hat_, x_, q_stage_, v_stage_, a_stage_;
};

/// A plugin of the family: its parameters read from its study keys by
/// `Read` (which refuses bad values at their key). Second order exactly when
/// γ = ½ − α_m + α_f (Chung & Hulbert 1993; Newmark's γ = ½ and HHT's
/// γ = ½ − α are the special cases), first order otherwise.
template <NewmarkParameters (*Read)(const Parameters&)>
class NewmarkPlugin final : public NewmarkFamily {
 public:
  explicit NewmarkPlugin(const Parameters& p) : NewmarkFamily(Read(p)) {}
  int order() const override { return std::abs(p_.gamma - (0.5 - p_.alpha_m + p_.alpha_f)) <= 1e-12 ? 2 : 1; }
  bool is_explicit() const override { return false; }
};

}  // namespace railvib::sdk

// The names before the SDK had one namespace (issue 22), for existing plugins and code.
namespace railvib::integrators {
using sdk::NewmarkParameters;
using sdk::read_family_keys;
using sdk::NewmarkFamily;
using sdk::NewmarkPlugin;
}  // namespace railvib::integrators
