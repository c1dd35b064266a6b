// SPDX-License-Identifier: BSD-3-Clause
// Dormand–Prince 5(4) with step-size control, from Boost.Odeint
// (controlled runge_kutta_dopri5). dt is the initial step; each step() makes
// one accepted step, never past t_end.
// Study keys ([simulation.dopri5]): abs_tolerance = 1e-9, rel_tolerance = 1e-7,
// dt_min = 1e-12 s (a smaller accepted step is an error).
#include <cmath>
#include <sstream>

#include <boost/numeric/odeint.hpp>

#include <railvib/integrators/odeint_system.hpp>

namespace {

using railvib::integrators::OdeState;
namespace odeint = boost::numeric::odeint;

class Dopri5 final : public railvib::integrators::OdeintIntegrator {
 public:
  explicit Dopri5(const railvib::Parameters& p)
      : abs_(railvib::require_positive(p, "abs_tolerance", p.number_or("abs_tolerance", 1e-9))),
        rel_(railvib::require_positive(p, "rel_tolerance", p.number_or("rel_tolerance", 1e-7))),
        dt_min_(railvib::require_positive(p, "dt_min", p.number_or("dt_min", 1e-12))),
        stepper_(odeint::make_controlled(abs_, rel_, odeint::runge_kutta_dopri5<OdeState>())) {}

  bool step(railvib::DynamicSystem& system, railvib::IntegratorState& s, double t_end, std::string& why) override {
    auto f = ode(system, s);
    for (int tries = 0; tries < 500; ++tries) {
      double h = 0;
      if (!railvib::integrators::next_step(dt_, s.t, t_end, false, h, why)) return false;
      const bool capped = h < dt_;
      double t = s.t;
      if (stepper_.try_step(f, x_, t, h) == odeint::success) {
        if (!railvib::integrators::finite_state(x_, t, why, h)) return false;
        s.t = t;
        if (!capped) dt_ = h;  // the controller's proposal for the next step
        accept(f, s);
        return true;
      }
      dt_ = h;
      if (dt_ < dt_min_) {
        std::ostringstream m;
        m << "step size fell below dt_min = " << dt_min_ << " s at t = " << s.t << " s";
        why = m.str();
        return false;
      }
    }
    why = "step-size control failed 500 times in a row";
    return false;
  }

  int order() const override { return 5; }

 private:
  double abs_, rel_, dt_min_;
  odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<OdeState>> stepper_;
};

}  // namespace

RAILVIB_INTEGRATOR_PLUGIN("dopri5", "1.0.0", "Dormand-Prince 5(4) with step-size control (Boost.Odeint)", Dopri5)
