// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Typed parameters of the built-in foundation plugins, for C++ callers: the
// [foundation] keys of docs/study-file.md as plain structs with SI units in
// the field names. parameters() gives the string-keyed section a study file
// gives, so PluginLoader::make_foundation(typed) and the study path make the
// same plugin from the same values (tests/integrators/typed_parameters_test.cpp).
#include <optional>

#include <railvib/core/checks.hpp>
#include <railvib/core/parameters.hpp>
#include <railvib/plugin/clm.hpp>

namespace railvib::foundations {

/// `clm`: the cone-lumped-mass foundation (Kouroussis et al. 2011; paper
/// Table 3), per sleeper, both rails.
struct ClmParameters {
  static constexpr const char* plugin = "clm";
  double mass_kg = 0;
  double k_n_m = 0;
  double c_ns_m = 0;
  double k_coupling_n_m = 0;   ///< to the next sleeper's mass
  double c_coupling_ns_m = 0;  ///< to the next sleeper's mass (may be < 0: the "tau effect")

  /// The clm plugin's rules: m, k > 0, c ≥ 0 and the couplings passive.
  void validate() const {
    checks::positive("ClmParameters.mass_kg", mass_kg);
    checks::positive("ClmParameters.k_n_m", k_n_m);
    checks::non_negative("ClmParameters.c_ns_m", c_ns_m);
    checks::finite("ClmParameters.k_coupling_n_m", k_coupling_n_m);
    checks::finite("ClmParameters.c_coupling_ns_m", c_coupling_ns_m);
    std::string key;
    const plugin::ClmParameters p{mass_kg, k_n_m, c_ns_m, k_coupling_n_m, c_coupling_ns_m};
    if (const auto why = plugin::clm_coupling_problem(p, key); !why.empty())
      throw InputError(key == "k_coupling" ? "ClmParameters.k_coupling_n_m" : "ClmParameters.c_coupling_ns_m", why);
  }
  [[nodiscard]] Parameters parameters() const {
    Parameters p("foundation", {});
    p.set("mass", mass_kg);
    p.set("k", k_n_m);
    p.set("c", c_ns_m);
    p.set("k_coupling", k_coupling_n_m);
    p.set("c_coupling", c_coupling_ns_m);
    return p;
  }
};

/// `winkler`: a spring-damper (and optional lumped mass) under each sleeper;
/// no k: a rigid subgrade (then no c or mass either).
struct WinklerParameters {
  static constexpr const char* plugin = "winkler";
  std::optional<double> k_n_m;
  double c_ns_m = 0;
  double mass_kg = 0;

  void validate() const {
    if (!k_n_m) {
      if (c_ns_m != 0 || mass_kg != 0)
        throw InputError("WinklerParameters.k_n_m", "needs k: without k the subgrade is rigid and takes no damping or mass");
      return;
    }
    checks::positive("WinklerParameters.k_n_m", *k_n_m);
    checks::non_negative("WinklerParameters.c_ns_m", c_ns_m);
    checks::non_negative("WinklerParameters.mass_kg", mass_kg);
  }
  [[nodiscard]] Parameters parameters() const {
    Parameters p("foundation", {});
    if (!k_n_m) return p;
    p.set("k", *k_n_m);
    p.set("c", c_ns_m);
    p.set("mass", mass_kg);
    return p;
  }
};

}  // namespace railvib::foundations
