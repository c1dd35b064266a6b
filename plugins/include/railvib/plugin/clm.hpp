// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The coupled lumped mass foundation (CLM; Kouroussis et al. 2011; paper
// §4.3, Fig. 8b) for foundation plugins: under each sleeper a mass m_f tied
// to the bedrock by k_f, d_f and to its neighbours by k_c, d_c. Plugins that
// end in a CLM (the "clm" plugin from its parameters, "impedance-fitted" from
// a fit to the soil) derive from ClmFoundation and write neither the
// assembly nor the passivity rule again.
//
// Passivity: for a chain of any length the damping and stiffness matrices
// are positive semi-definite iff d_f + 4·min(d_c, 0) ≥ 0 and
// k_f + 4·min(k_c, 0) ≥ 0 (the coupling Laplacian's eigenvalues fill
// [0, 4)). A negative d_c is allowed within that bound: it mimics the delay
// of ground waves between sleepers (the "tau effect").
//
// Transition zones: with the track's support scale f_s the matrices become
// D^½ A D^½ (D = diag f), a congruence that keeps them semi-definite.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include <railvib/plugin/foundation.hpp>

namespace railvib::sdk {

/// Per sleeper (both rails), SI units.
struct ClmParameters {
  double mass_kg = 0;
  double k_n_m = 0;
  double c_ns_m = 0;
  double k_coupling_n_m = 0;
  double c_coupling_ns_m = 0;

  /// m_f ≥ 0, k_f > 0, d_f ≥ 0 and the passivity bounds above.
  [[nodiscard]] bool passive() const {
    return mass_kg >= 0 && k_n_m > 0 && c_ns_m >= 0 && c_ns_m + 4 * std::min(c_coupling_ns_m, 0.0) >= 0 &&
           k_n_m + 4 * std::min(k_coupling_n_m, 0.0) >= 0;
  }
};

/// Why the couplings break passivity ("" when they do not); `key` is set to
/// the coupling to blame: "c_coupling" or "k_coupling".
[[nodiscard]] inline std::string clm_coupling_problem(const ClmParameters& p, std::string& key) {
  std::ostringstream s;
  if (p.c_ns_m + 4.0 * std::min(p.c_coupling_ns_m, 0.0) < 0) {
    key = "c_coupling";
    s << "c + 4*c_coupling = " << p.c_ns_m + 4.0 * p.c_coupling_ns_m
      << " N s/m < 0: the foundation would be active (it would feed energy into the track "
         "for short-wavelength motion); keep c_coupling >= -c/4 = "
      << -p.c_ns_m / 4;
  } else if (p.k_n_m + 4.0 * std::min(p.k_coupling_n_m, 0.0) < 0) {
    key = "k_coupling";
    s << "k + 4*k_coupling = " << p.k_n_m + 4.0 * p.k_coupling_n_m
      << " N/m < 0: the foundation would be statically unstable; keep k_coupling >= -k/4 = " << -p.k_n_m / 4;
  }
  return s.str();
}

/// A CLM foundation: one DOF per sleeper, the mass on which the ballast acts.
class ClmFoundation : public Foundation {
 public:
  explicit ClmFoundation(const ClmParameters& p) : p_(p) {}

  [[nodiscard]] const ClmParameters& parameters() const noexcept { return p_; }

  [[nodiscard]] int dofs_per_sleeper() const override { return 1; }

  void assemble(const FoundationSite& site, Triplets& mass, Triplets& damping, Triplets& stiffness) const override {
    const auto& f = site.support_scale;
    for (int s = 0; s < site.sleepers; ++s) {
      const int i = site.dof(s, 0);
      mass.emplace_back(i, i, p_.mass_kg);
      damping.emplace_back(i, i, p_.c_ns_m * f[s]);
      stiffness.emplace_back(i, i, p_.k_n_m * f[s]);
    }
    for (int s = 0; s + 1 < site.sleepers; ++s) {
      const int i = site.dof(s, 0);
      const int j = site.dof(s + 1, 0);
      const double g = std::sqrt(f[s] * f[s + 1]);
      for (auto [t, v] : {std::pair{&damping, p_.c_coupling_ns_m}, std::pair{&stiffness, p_.k_coupling_n_m}}) {
        if (v == 0) continue;
        t->emplace_back(i, i, v * f[s]);
        t->emplace_back(j, j, v * f[s + 1]);
        t->emplace_back(i, j, -v * g);
        t->emplace_back(j, i, -v * g);
      }
    }
  }

 private:
  ClmParameters p_;
};

}  // namespace railvib::sdk

// The names before the SDK had one namespace (issue 22), for existing plugins and code.
namespace railvib::plugin {
using sdk::ClmParameters;
using sdk::clm_coupling_problem;
using sdk::ClmFoundation;
}  // namespace railvib::plugin
