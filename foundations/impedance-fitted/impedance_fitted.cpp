// impedance-fitted: a CLM foundation (foundations/clm) whose parameters are
// fitted at load time to the study's layered soil, or to a target CSV
// (soil/clm_fit.hpp: least squares on the footprint flexibilities F_0, F_1,
// F_2 over a band, passivity enforced). Usable in time simulations like
// "clm"; `railvib soil` writes the fit (clm_fit.csv, clm_fit.toml).
//
// Study keys ([foundation], model = "impedance-fitted"):
//   band = [f_lo, f_hi] Hz (default [1, 100]); frequencies (default 24);
//   target = "file.csv" (frequency_hz,direct_re,direct_im[,cross_re,cross_im],
//   flexibility in m/N; default: the [soil] layers under the [track.sleeper]
//   footprint). The plugin is silent; `railvib soil STUDY` prints and saves
//   the fitted parameters and the fit error.
#include <cmath>

#include <railvib/plugin/foundation.hpp>
#include <railvib/soil/clm_fit.hpp>

namespace {

class ImpedanceFitted final : public railvib::Foundation {
 public:
  explicit ImpedanceFitted(const railvib::Parameters& p) {
    const auto spec = railvib::soil::clm_fit_spec_from_parameters(p);
    try {
      fit_ = railvib::soil::fit_clm(spec);
    } catch (const railvib::NumericalError& e) {
      p.fail(p.has("band") ? "band" : "model", e.what());
    }
    if (!fit_.parameters.passive()) p.fail("model", "the fitted CLM is not passive");
  }

  int dofs_per_sleeper() const override { return 1; }

  void assemble(const railvib::FoundationSite& site, railvib::Triplets& mass, railvib::Triplets& damping,
                railvib::Triplets& stiffness) const override {
    const auto& q = fit_.parameters;
    const auto& f = site.support_scale;
    for (int s = 0; s < site.sleepers; ++s) {
      const int i = site.dof(s, 0);
      mass.emplace_back(i, i, q.mass_kg);
      damping.emplace_back(i, i, q.c_ns_m * f[s]);
      stiffness.emplace_back(i, i, q.k_n_m * f[s]);
    }
    for (int s = 0; s + 1 < site.sleepers; ++s) {
      const int i = site.dof(s, 0);
      const int j = site.dof(s + 1, 0);
      const double g = std::sqrt(f[s] * f[s + 1]);
      for (auto [t, v] : {std::pair{&damping, q.c_coupling_ns_m}, std::pair{&stiffness, q.k_coupling_n_m}}) {
        if (v == 0) continue;
        t->emplace_back(i, i, v * f[s]);
        t->emplace_back(j, j, v * f[s + 1]);
        t->emplace_back(i, j, -v * g);
        t->emplace_back(j, i, -v * g);
      }
    }
  }

 private:
  railvib::soil::ClmFit fit_;
};

}  // namespace

RAILVIB_FOUNDATION_PLUGIN("impedance-fitted", "1.0.0",
                          "CLM foundation fitted to the layered soil (or a target CSV) by least squares",
                          ImpedanceFitted)
