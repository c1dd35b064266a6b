// Coupled lumped mass foundation, CLM (Kouroussis et al. 2011; paper Fig. 8b).
// Under each sleeper a mass m_f, tied to the bedrock by k_f, d_f and to the
// neighbouring foundation masses by k_c, d_c. A negative coupling damping d_c
// is allowed: it mimics the delay of ground waves between sleepers ("tau
// effect"). The foundation stays passive as long as its damping and stiffness
// matrices are positive semi-definite; for a chain of any length that holds
// iff d_f + 4·min(d_c, 0) ≥ 0 and k_f + 4·min(k_c, 0) ≥ 0 (the coupling
// Laplacian's eigenvalues fill [0, 4)), which is what this plugin demands.
//
// Study keys ([foundation], model = "clm"), per sleeper:
//   mass kg, k N/m, c N s/m (to bedrock); k_coupling N/m, c_coupling N s/m
//   (between neighbours, default 0).
//
// Transition zones: with the track's support scale f_s the matrices become
// D^½ A D^½ (D = diag f), a congruence that keeps them semi-definite.
#include <cmath>
#include <sstream>

#include <railvib/plugin/foundation.hpp>

namespace {

class Clm final : public railvib::Foundation {
 public:
  explicit Clm(const railvib::Parameters& p) {
    m_ = railvib::require_positive(p, "mass", p.number("mass"));
    k_ = railvib::require_positive(p, "k", p.number("k"));
    c_ = railvib::require_non_negative(p, "c", p.number_or("c", 0.0));
    kc_ = p.number_or("k_coupling", 0.0);
    cc_ = p.number_or("c_coupling", 0.0);
    if (c_ + 4.0 * std::min(cc_, 0.0) < 0) {
      std::ostringstream s;
      s << "c + 4*c_coupling = " << c_ + 4.0 * cc_
        << " N s/m < 0: the foundation would be active (it would feed energy into the track "
           "for short-wavelength motion); keep c_coupling >= -c/4 = "
        << -c_ / 4;
      p.fail("c_coupling", s.str());
    }
    if (k_ + 4.0 * std::min(kc_, 0.0) < 0) {
      std::ostringstream s;
      s << "k + 4*k_coupling = " << k_ + 4.0 * kc_
        << " N/m < 0: the foundation would be statically unstable; keep k_coupling >= -k/4 = " << -k_ / 4;
      p.fail("k_coupling", s.str());
    }
  }

  int dofs_per_sleeper() const override { return 1; }

  void assemble(const railvib::FoundationSite& site, railvib::Triplets& mass, railvib::Triplets& damping,
                railvib::Triplets& stiffness) const override {
    const auto& f = site.support_scale;
    for (int s = 0; s < site.sleepers; ++s) {
      const int i = site.dof(s, 0);
      mass.emplace_back(i, i, m_);
      damping.emplace_back(i, i, c_ * f[s]);
      stiffness.emplace_back(i, i, k_ * f[s]);
    }
    for (int s = 0; s + 1 < site.sleepers; ++s) {
      const int i = site.dof(s, 0);
      const int j = site.dof(s + 1, 0);
      const double g = std::sqrt(f[s] * f[s + 1]);
      for (auto [t, v] : {std::pair{&damping, cc_}, std::pair{&stiffness, kc_}}) {
        if (v == 0) continue;
        t->emplace_back(i, i, v * f[s]);
        t->emplace_back(j, j, v * f[s + 1]);
        t->emplace_back(i, j, -v * g);
        t->emplace_back(j, i, -v * g);
      }
    }
  }

 private:
  double m_ = 0, k_ = 0, c_ = 0, kc_ = 0, cc_ = 0;
};

}  // namespace

RAILVIB_FOUNDATION_PLUGIN("clm", "1.0.0", "coupled lumped masses under the sleepers (Kouroussis 2011)", Clm)
