// HHT-α integrator plugin (Hilber, Hughes & Taylor 1977): second order,
// unconditionally stable, with numerical damping of the high frequencies
// controlled by α ∈ [−⅓, 0] (spectral radius at infinity (1 + α)/(1 − α)).
//
// Study keys ([simulation.hht]): alpha = -0.05, tolerance, abs_tolerance,
// max_iterations (as for newmark).
#include "common/newmark_family.hpp"

namespace {

railvib::integrators::NewmarkParameters read(const railvib::Parameters& p) {
  railvib::integrators::NewmarkParameters n;
  n.alpha = p.number_or("alpha", -0.05);
  if (n.alpha < -1.0 / 3.0 || n.alpha > 0) p.fail("alpha", "must be in [-1/3, 0]");
  n.beta = (1 - n.alpha) * (1 - n.alpha) / 4;
  n.gamma = 0.5 - n.alpha;
  railvib::integrators::read_newmark_tolerances(p, n);
  return n;
}

class Hht final : public railvib::integrators::NewmarkFamily {
 public:
  explicit Hht(const railvib::Parameters& p) : NewmarkFamily(read(p)) {}
  int order() const override { return 2; }
  bool is_explicit() const override { return false; }
};

}  // namespace

RAILVIB_INTEGRATOR_PLUGIN("hht", "1.0.0", "Hilber-Hughes-Taylor alpha, implicit, numerical damping of high frequencies", Hht)
