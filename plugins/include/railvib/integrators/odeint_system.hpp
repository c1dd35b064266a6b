// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Adapter from a DynamicSystem's q̈ = a(q, q̇, t) to Boost.Odeint's first-order
// form x = [q; q̇], ẋ = [q̇; a(q, q̇, t)], on std::vector<double> states.
// Eigen maps view the odeint buffers: no copies, no allocation per call.
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <railvib/integrators/step.hpp>
#include <railvib/plugin/integrator.hpp>

namespace railvib::sdk {

using OdeState = std::vector<double>;

class OdeintSystem {
 public:
  OdeintSystem(DynamicSystem& system, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd)
      : system_(system), q_(q), qd_(qd), qdd_(qdd), n_(system.size()) {}

  void operator()(const OdeState& x, OdeState& dxdt, double t) {
    q_ = Eigen::Map<const Eigen::VectorXd>(x.data(), n_);
    qd_ = Eigen::Map<const Eigen::VectorXd>(x.data() + n_, n_);
    if (!system_.acceleration(t, q_, qd_, qdd_)) {
      throw NumericalError("the system cannot give its acceleration (singular mass matrix?): use an implicit integrator");
    }
    Eigen::Map<Eigen::VectorXd>(dxdt.data(), n_) = qd_;
    Eigen::Map<Eigen::VectorXd>(dxdt.data() + n_, n_) = qdd_;
  }

 private:
  DynamicSystem& system_;
  Eigen::VectorXd& q_;
  Eigen::VectorXd& qd_;
  Eigen::VectorXd& qdd_;
  int n_;
};

inline void pack(const IntegratorState& s, OdeState& x) {
  const auto n = s.q.size();
  x.resize(static_cast<std::size_t>(2 * n));
  Eigen::Map<Eigen::VectorXd>(x.data(), n) = s.q;
  Eigen::Map<Eigen::VectorXd>(x.data() + n, n) = s.qd;
}

inline void unpack(const OdeState& x, IntegratorState& s) {
  const auto n = s.q.size();
  s.q = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  s.qd = Eigen::Map<const Eigen::VectorXd>(x.data() + n, n);
}

inline bool finite_state(const OdeState& x, double t, std::string& why, double dt) {
  for (double v : x) {
    if (!std::isfinite(v)) {
      std::ostringstream m;
      m << "non-finite state at t = " << t << " s: the explicit step dt = " << dt
        << " s is probably above the stability limit of the stiffest mode (about 2.8/omega_max for RK4); "
           "reduce dt or use an implicit integrator (newmark, hht)";
      why = m.str();
      return false;
    }
  }
  return true;
}

/// What an explicit Odeint plugin keeps: the state x = [q; q̇] Odeint steps,
/// the step size and the scratch of OdeintSystem. initialize() packs the
/// state; accept() unpacks an accepted step and evaluates q̈ there.
class OdeintIntegrator : public Integrator {
 public:
  void initialize(DynamicSystem& system, IntegratorState& s, double dt) override {
    dt_ = dt;
    pack(s, x_);
    s.qdd.resize(system.size());
    q_.resize(system.size());
    qd_.resize(system.size());
  }
  [[nodiscard]] bool is_explicit() const override { return true; }

 protected:
  [[nodiscard]] OdeintSystem ode(DynamicSystem& system, IntegratorState& s) { return {system, q_, qd_, s.qdd}; }
  /// q, q̇ of x_ into s, and q̈ at the new state (s.t), for the caller.
  void accept(OdeintSystem& f, IntegratorState& s) {
    unpack(x_, s);
    dxdt_.resize(x_.size());
    f(x_, dxdt_, s.t);
  }
  double dt_ = 0;
  OdeState x_, dxdt_;
  Eigen::VectorXd q_, qd_;
};

}  // namespace railvib::sdk

// The names before the SDK had one namespace (issue 22), for existing plugins and code.
namespace railvib::integrators {
using sdk::OdeState;
using sdk::OdeintSystem;
using sdk::pack;
using sdk::unpack;
using sdk::finite_state;
using sdk::OdeintIntegrator;
}  // namespace railvib::integrators
