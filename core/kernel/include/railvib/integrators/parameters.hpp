// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Typed parameters of the built-in integrator plugins, for C++ callers: the
// [simulation] keys of docs/integrators.md as plain structs. parameters()
// gives the string-keyed section a study file gives ("simulation.<plugin>"),
// so PluginLoader::make_integrator(typed) and the study path make the same
// plugin from the same values (tests/integrators/typed_parameters_test.cpp).
#include <cstdint>
#include <initializer_list>
#include <utility>
#include <string>

#include <railvib/core/checks.hpp>
#include <railvib/core/parameters.hpp>
#include <railvib/plugin/implicit_stage.hpp>

namespace railvib::integrators {

/// The keys every Newmark-family plugin shares: the Newton iteration of a step.
struct NewtonParameters {
  double tolerance = NewtonOptions{}.tolerance;  ///< on the residual, relative to the system's force scale
  int max_iterations = NewtonOptions{}.max_iterations;
  bool assembled_solver = false;  ///< true: the SDK's assembled Newton solver (a cross-check)

  void validate(const std::string& owner) const {
    checks::positive(owner + ".tolerance", tolerance);
    if (tolerance >= 1e-2) throw InputError(owner + ".tolerance", "must be < 1e-2 (a relative residual tolerance)");
    checks::between(owner + ".max_iterations", max_iterations, 1, 1000);
  }
  void add_to(Parameters& p) const {
    p.set("tolerance", tolerance);
    p.set("max_iterations", std::int64_t{max_iterations});
    p.set("solver", std::string(assembled_solver ? "assembled" : "system"));
  }
};

/// The section of a Newmark-family plugin: its own numbers, then the Newton keys.
inline Parameters implicit_section(const char* plugin, std::initializer_list<std::pair<const char*, double>> keys,
                                   const NewtonParameters& newton) {
  Parameters p(std::string("simulation.") + plugin, {});
  for (const auto& [key, value] : keys) p.set(key, value);
  newton.add_to(p);
  return p;
}

/// `newmark`: Newmark β-γ (default: average acceleration, the paper's Newmark-1/4).
struct Newmark {
  static constexpr const char* plugin = "newmark";
  double gamma = 0.5;
  double beta = 0.25;
  NewtonParameters newton;

  void validate() const {
    if (!(gamma >= 0.5)) throw InputError("Newmark.gamma", "must be >= 0.5: smaller values amplify the solution (unstable)");
    if (!(beta >= 0 && beta <= 0.5)) throw InputError("Newmark.beta", "must be in [0, 0.5]");
    newton.validate("Newmark");
  }
  [[nodiscard]] Parameters parameters() const { return implicit_section(plugin, {{"gamma", gamma}, {"beta", beta}}, newton); }
};

/// `hht`: Hilber–Hughes–Taylor α.
struct Hht {
  static constexpr const char* plugin = "hht";
  double alpha = -0.05;
  NewtonParameters newton;

  void validate() const {
    if (!(alpha >= -1.0 / 3.0 && alpha <= 0)) throw InputError("Hht.alpha", "must be in [-1/3, 0]");
    newton.validate("Hht");
  }
  [[nodiscard]] Parameters parameters() const { return implicit_section(plugin, {{"alpha", alpha}}, newton); }
};

/// `generalized-alpha`: Chung–Hulbert, spectral radius rho_inf at infinite frequency.
struct GeneralizedAlpha {
  static constexpr const char* plugin = "generalized-alpha";
  double rho_inf = 0.8;
  NewtonParameters newton;

  void validate() const {
    if (!(rho_inf >= 0 && rho_inf <= 1)) throw InputError("GeneralizedAlpha.rho_inf", "must be in [0, 1]");
    newton.validate("GeneralizedAlpha");
  }
  [[nodiscard]] Parameters parameters() const { return implicit_section(plugin, {{"rho_inf", rho_inf}}, newton); }
};

/// `rk4`: classical Runge–Kutta 4, fixed step (explicit; no keys).
struct Rk4 {
  static constexpr const char* plugin = "rk4";
  void validate() const {}
  [[nodiscard]] Parameters parameters() const { return Parameters(std::string("simulation.") + plugin, {}); }
};

/// `dopri5`: Dormand–Prince 5(4) with step-size control.
struct Dopri5 {
  static constexpr const char* plugin = "dopri5";
  double abs_tolerance = 1e-9;  ///< on the state (m, m/s)
  double rel_tolerance = 1e-7;
  double dt_min_s = 1e-12;

  void validate() const {
    checks::positive("Dopri5.abs_tolerance", abs_tolerance);
    checks::positive("Dopri5.rel_tolerance", rel_tolerance);
    checks::positive("Dopri5.dt_min_s", dt_min_s);
  }
  [[nodiscard]] Parameters parameters() const {
    Parameters p(std::string("simulation.") + plugin, {});
    p.set("abs_tolerance", abs_tolerance);
    p.set("rel_tolerance", rel_tolerance);
    p.set("dt_min", dt_min_s);
    return p;
  }
};

}  // namespace railvib::integrators
