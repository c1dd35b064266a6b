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

}  // namespace railvib::sdk

// The names before the SDK had one namespace (issue 22), for existing plugins and code.
namespace railvib::integrators {
using sdk::OdeState;
using sdk::OdeintSystem;
using sdk::pack;
using sdk::unpack;
using sdk::finite_state;
}  // namespace railvib::integrators
