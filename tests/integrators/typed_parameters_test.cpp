// SPDX-License-Identifier: BSD-3-Clause
// The typed parameters of the built-in plugins (railvib/foundations/
// parameters.hpp, railvib/integrators/parameters.hpp) against the study-file
// path: the same values typed in C++ and written as study keys make plugins
// that assemble the same matrices and integrate to the same state, to the
// bit (both end in the same plugin constructor with the same numbers, so any
// difference is a key the typed path drops, renames or defaults otherwise).
#include <catch2/catch.hpp>

#include <railvib/foundations/parameters.hpp>
#include <railvib/host/plugin_loader.hpp>
#include <railvib/integrators/parameters.hpp>
#include <railvib/study/study.hpp>

#include "support/linear_system.hpp"

using namespace railvib;

namespace {

// The foundation's M, C, K on a 12-sleeper site with a transition scaling
// (so that the couplings' geometric means enter), dense.
std::array<Eigen::MatrixXd, 3> assembled(const Foundation& f) {
  FoundationSite site;
  site.sleepers = 12;
  site.spacing_m = 0.6;
  for (int s = 0; s < site.sleepers; ++s) site.support_scale.push_back(1.0 + 0.05 * s);
  const int per = f.dofs_per_sleeper();
  site.dof = [per](int sleeper, int local) { return per * sleeper + local; };
  Triplets m, c, k;
  f.assemble(site, m, c, k);
  Eigen::SparseMatrix<double> M, C, K;
  const int n = std::max(1, per * site.sleepers);
  matrices_from_triplets(n, m, c, k, M, C, K);
  return {Eigen::MatrixXd(M), Eigen::MatrixXd(C), Eigen::MatrixXd(K)};
}

void check_same_foundation(const Foundation& typed, const Study& keyed) {
  const auto a = assembled(typed), b = assembled(*keyed.require_foundation());
  for (int i = 0; i < 3; ++i) CHECK(a[static_cast<std::size_t>(i)] == b[static_cast<std::size_t>(i)]);
}

// A damped two-DOF system, 0.5 s from a displaced start: the final state.
IntegratorState integrate(Integrator& integrator) {
  testing::LinearSystem sys(testing::diag({1.0, 2.0}), testing::diag({0.3, 0.1}), testing::diag({40.0, 90.0}),
                            Eigen::VectorXd::Zero(2));
  IntegratorState s{0.0, Eigen::VectorXd::Ones(2), Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2)};
  integrator.initialize(sys, s, 0.01);
  std::string why;
  while (s.t < 0.5 - 1e-12) REQUIRE(integrator.step(sys, s, 0.5, why));
  return s;
}

template <class Typed>
void check_same_integrator(const Typed& typed, const std::string& keys) {
  const Study study = parse_study("format = 1\n[simulation]\n" + keys, "keyed.toml");
  const auto& sc = study.require_simulation();
  INFO(sc.integrator << " " << keys);
  REQUIRE(sc.integrator == Typed::plugin);
  const auto a = integrate(*PluginLoader().make_integrator(typed));
  const auto b = integrate(*PluginLoader().make_integrator(sc.integrator, sc.integrator_parameters));
  CHECK(a.t == b.t);
  CHECK(a.q == b.q);
  CHECK(a.qd == b.qd);
}

}  // namespace

TEST_CASE("typed foundation parameters make the plugin the study keys make", "[fast][integrators]") {
  const foundations::ClmParameters clm{
      .mass_kg = 460, .k_n_m = 40e6, .c_ns_m = 426e3, .k_coupling_n_m = 63e6, .c_coupling_ns_m = -73e3};
  check_same_foundation(*PluginLoader().make_foundation(clm),
                        parse_study("format = 1\n[foundation]\nmodel = \"clm\"\nmass = 460\nk = 40e6\nc = 426e3\n"
                                    "k_coupling = 63e6\nc_coupling = -73e3\n",
                                    "clm.toml"));
  const foundations::WinklerParameters winkler{.k_n_m = 47e6, .c_ns_m = 72e3, .mass_kg = 150};
  check_same_foundation(*PluginLoader().make_foundation(winkler),
                        parse_study("format = 1\n[foundation]\nmodel = \"winkler\"\nk = 47e6\nc = 72e3\nmass = 150\n", "w.toml"));
  check_same_foundation(*PluginLoader().make_foundation(foundations::WinklerParameters{}),
                        parse_study("format = 1\n[foundation]\nmodel = \"winkler\"\n", "rigid.toml"));
}

TEST_CASE("typed integrator parameters make the plugin the study keys make", "[fast][integrators]") {
  check_same_integrator(integrators::Newmark{}, "integrator = \"newmark\"\n");
  check_same_integrator(integrators::Newmark{.gamma = 0.6, .beta = 0.3025, .newton = {.tolerance = 1e-10}},
                        "integrator = \"newmark\"\n[simulation.newmark]\ngamma = 0.6\nbeta = 0.3025\ntolerance = 1e-10\n");
  check_same_integrator(integrators::Hht{.alpha = -0.1, .newton = {.assembled_solver = true}},
                        "integrator = \"hht\"\n[simulation.hht]\nalpha = -0.1\nsolver = \"assembled\"\n");
  check_same_integrator(integrators::GeneralizedAlpha{.rho_inf = 0.5},
                        "integrator = \"generalized-alpha\"\n[simulation.generalized-alpha]\nrho_inf = 0.5\n");
  check_same_integrator(integrators::Rk4{}, "integrator = \"rk4\"\n");
  check_same_integrator(integrators::Dopri5{.rel_tolerance = 1e-9},
                        "integrator = \"dopri5\"\n[simulation.dopri5]\nrel_tolerance = 1e-9\n");
}

TEST_CASE("typed parameters are validated before a plugin is made, naming the field", "[fast][integrators]") {
  const PluginLoader plugins;
  auto key_of = [](auto&& make) {
    try {
      make();
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("(no error)");
  };
  CHECK(key_of([&] { (void)plugins.make_foundation(foundations::ClmParameters{.mass_kg = 460}); }) == "ClmParameters.k_n_m");
  // c + 4 c_coupling < 0: an active foundation (the clm plugin's passivity rule).
  CHECK(key_of([&] {
          (void)plugins.make_foundation(foundations::ClmParameters{.mass_kg = 460, .k_n_m = 40e6, .c_ns_m = 4e3, .c_coupling_ns_m = -2e3});
        }) == "ClmParameters.c_coupling_ns_m");
  CHECK(key_of([&] { (void)plugins.make_foundation(foundations::WinklerParameters{.c_ns_m = 1e3}); }) == "WinklerParameters.k_n_m");
  CHECK(key_of([&] { (void)plugins.make_integrator(integrators::Newmark{.gamma = 0.4}); }) == "Newmark.gamma");
  CHECK(key_of([&] { (void)plugins.make_integrator(integrators::Hht{.alpha = -0.5}); }) == "Hht.alpha");
  CHECK(key_of([&] { (void)plugins.make_integrator(integrators::Newmark{.newton = {.max_iterations = 0}}); }) ==
        "Newmark.max_iterations");
  CHECK(key_of([&] { (void)plugins.make_integrator(integrators::Dopri5{.dt_min_s = 0}); }) == "Dopri5.dt_min_s");
}
