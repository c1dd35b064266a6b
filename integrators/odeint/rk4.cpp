// SPDX-License-Identifier: BSD-3-Clause
// Classical fourth-order Runge–Kutta, fixed step, from Boost.Odeint
// (runge_kutta4). Explicit: needs q̈ = a(q, q̇, t) from the system and a step
// below the stability limit of its stiffest mode (≈ 2.8/ω_max).
// Study keys ([simulation.rk4]): none.
#include <cmath>

#include <boost/numeric/odeint.hpp>

#include <railvib/integrators/odeint_system.hpp>

namespace {

using railvib::integrators::OdeState;

class Rk4 final : public railvib::integrators::OdeintIntegrator {
 public:
  explicit Rk4(const railvib::Parameters&) {}

  bool step(railvib::DynamicSystem& system, railvib::IntegratorState& s, double t_end, std::string& why) override {
    double h = 0;
    if (!railvib::integrators::next_step(dt_, s.t, t_end, false, h, why)) return false;
    auto f = ode(system, s);
    stepper_.do_step(f, x_, s.t, h);
    s.t += h;
    if (!railvib::integrators::finite_state(x_, s.t, why, h)) return false;
    accept(f, s);
    return true;
  }

  int order() const override { return 4; }

 private:
  boost::numeric::odeint::runge_kutta4<OdeState> stepper_;
};

}  // namespace

RAILVIB_INTEGRATOR_PLUGIN("rk4", "1.0.0", "classical Runge-Kutta 4, fixed step (Boost.Odeint)", Rk4)
