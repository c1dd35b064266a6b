// SPDX-License-Identifier: BSD-3-Clause
// Integrator plugins on linear systems with known solutions: convergence
// orders, energy conservation, numerical damping, and their failure paths.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>

#include <railvib/host/plugin_loader.hpp>

#include "support/linear_system.hpp"

using namespace railvib;
using Catch::Matchers::Contains;
using railvib::testing::diag;
using railvib::testing::LinearSystem;
constexpr double pi = std::numbers::pi;

namespace {

std::shared_ptr<Integrator> make(const std::string& name, std::initializer_list<std::pair<const char*, double>> kv = {}) {
  Parameters p("simulation." + name, {"test", 0, 0});
  for (const auto& [k, v] : kv) p.set(k, v);
  return PluginLoader().make_integrator(name, p);
}

// Damped SDOF x'' + 2ζω x' + ω² x = 0, x(0) = 1, x'(0) = 0.
constexpr double omega = 2 * pi, zeta = 0.05;
// The error is measured as |(x − x_exact, (ẋ − ẋ_exact)/ω)| at t = 1 s: the
// displacement error alone passes through zero as the phase error grows.
std::pair<double, double> exact_sdof(double t) {
  const double wd = omega * std::sqrt(1 - zeta * zeta);
  const double e = std::exp(-zeta * omega * t);
  return {e * (std::cos(wd * t) + zeta * omega / wd * std::sin(wd * t)), -omega * omega / wd * e * std::sin(wd * t)};
}

double sdof_error(const std::string& name, double dt, std::initializer_list<std::pair<const char*, double>> kv = {}) {
  LinearSystem sys(diag({1.0}), diag({2 * zeta * omega}), diag({omega * omega}), Eigen::VectorXd::Zero(1));
  auto integrator = make(name, kv);
  IntegratorState s{0.0, Eigen::VectorXd::Ones(1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)};
  integrator->initialize(sys, s, dt);
  std::string why;
  while (s.t < 1.0 - 1e-12) REQUIRE(integrator->step(sys, s, 1.0, why));
  REQUIRE(s.t == Approx(1.0).margin(1e-12));
  const auto [x, v] = exact_sdof(1.0);
  return std::hypot(s.q[0] - x, (s.qd[0] - v) / omega);
}

}  // namespace

TEST_CASE("The built-in integrators are plugins", "[fast][integrators]") {
  std::vector<std::string> names;
  for (const auto& i : PluginLoader().list())
    if (i.kind == "integrator") names.push_back(i.name);
  for (const char* n : {"newmark", "hht", "generalized-alpha", "rk4", "dopri5"})
    CHECK_THAT(names, Catch::Matchers::VectorContains(std::string(n)));
}

TEST_CASE("Convergence orders on a damped oscillator", "[fast][integrators]") {
  // Halving dt divides the error by 2^p; the ratio is within 10 % of 2^p in
  // the asymptotic range chosen here (ω·dt ≤ 0.13).
  const double dt = 1.0 / 50;
  CHECK(sdof_error("newmark", dt) / sdof_error("newmark", dt / 2) == Approx(4).epsilon(0.1));
  CHECK(sdof_error("hht", dt, {{"alpha", -0.1}}) / sdof_error("hht", dt / 2, {{"alpha", -0.1}}) == Approx(4).epsilon(0.1));
  for (double rho : {0.0, 0.5, 0.8, 1.0}) {
    INFO("generalized-alpha, rho_inf = " << rho);
    CHECK(sdof_error("generalized-alpha", dt, {{"rho_inf", rho}}) / sdof_error("generalized-alpha", dt / 2, {{"rho_inf", rho}}) ==
          Approx(4).epsilon(0.1));
  }
  CHECK(sdof_error("rk4", dt) / sdof_error("rk4", dt / 2) == Approx(16).epsilon(0.1));
  // Newmark with γ > ½ drops to first order.
  CHECK(sdof_error("newmark", dt, {{"gamma", 0.6}, {"beta", 0.3025}}) /
            sdof_error("newmark", dt / 2, {{"gamma", 0.6}, {"beta", 0.3025}}) ==
        Approx(2).epsilon(0.1));
  // DOPRI5: the local error control keeps the global error at the tolerance's
  // order (a factor 100 covers the accumulation over ~1 s of steps).
  CHECK(sdof_error("dopri5", 0.1, {{"rel_tolerance", 1e-9}, {"abs_tolerance", 1e-12}}) < 1e-7);
}

TEST_CASE("Newmark-1/4 conserves the energy of an undamped linear system exactly", "[fast][integrators]") {
  // Average acceleration: E_{n+1} − E_n = ½(q̇_{n+1}+q̇_n)ᵀ(f_{n+1}... ) = 0 for
  // f = 0, for any step. Here 3 coupled masses, ω_max·dt ≈ 6 (far beyond any
  // explicit limit): E stays constant to round-off (1e-12 relative).
  Eigen::MatrixXd k(3, 3);
  k << 2, -1, 0, -1, 2, -1, 0, -1, 1;
  k *= 1e4;
  SparseMatrix K = k.sparseView();
  LinearSystem sys(diag({1.0, 2.0, 0.5}), SparseMatrix(3, 3), K, Eigen::VectorXd::Zero(3));
  auto integrator = make("newmark");
  IntegratorState s{0.0, Eigen::Vector3d(0.01, -0.02, 0.03), Eigen::Vector3d(0.1, 0, -0.2), Eigen::VectorXd::Zero(3)};
  auto energy = [&] { return 0.5 * s.qd.dot(sys.M * s.qd) + 0.5 * s.q.dot(sys.K * s.q); };
  const double e0 = energy();
  integrator->initialize(sys, s, 0.03);
  std::string why;
  for (int i = 0; i < 2000; ++i) REQUIRE(integrator->step(sys, s, 1e9, why));
  CHECK(std::abs(energy() - e0) <= 1e-12 * e0);
}

TEST_CASE("HHT-alpha damps unresolved high frequencies at its spectral radius", "[fast][integrators]") {
  // ω·dt = 1e4: the mode is far beyond resolution; HHT's amplification
  // matrix then has spectral radius ρ∞ = (1 + α)/(1 − α) (Hilber et al. 1977),
  // 0.8182 for α = −0.1, while Newmark-¼ keeps |amplitude| (ρ∞ = 1).
  const double w = 1e4, dt = 1.0;
  LinearSystem sys(diag({1.0}), SparseMatrix(1, 1), diag({w * w}), Eigen::VectorXd::Zero(1));
  auto decay = [&](const std::string& name, double alpha) {
    auto integrator = name == "hht" ? make(name, {{"alpha", alpha}}) : make(name);
    IntegratorState s{0.0, Eigen::VectorXd::Ones(1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)};
    integrator->initialize(sys, s, dt);
    std::string why;
    for (int i = 0; i < 200; ++i) REQUIRE(integrator->step(sys, s, 1e9, why));
    const double e200 = std::hypot(s.q[0] * w, s.qd[0]);
    for (int i = 0; i < 200; ++i) REQUIRE(integrator->step(sys, s, 1e9, why));
    const double e400 = std::hypot(s.q[0] * w, s.qd[0]);
    return std::pow(e400 / e200, 1.0 / 200);
  };
  // 1 %: the eigenvalue at infinity is defective (a Jordan block), so the
  // amplitude decays as n·ρ∞ⁿ; measured between steps 200 and 400 the
  // polynomial factor biases the estimate by 2^{1/200} − 1 = 0.35 %.
  CHECK(decay("hht", -0.1) == Approx(0.9 / 1.1).epsilon(0.01));
  CHECK(decay("newmark", 0) == Approx(1.0).epsilon(1e-6));
}

namespace {

// Spectral radius of a scheme's amplification matrix on the undamped
// oscillator q̈ + ω² q = 0 at ω·h = omega_h: the map (q, q̇/ω, q̈/ω²)_n →
// (…)_{n+1}, taken column by column from one step of each unit state (the
// scaling keeps the matrix O(1), so its eigenvalues are accurate).
double spectral_radius(const std::string& name, std::initializer_list<std::pair<const char*, double>> kv, double omega_h) {
  const double w = 1.0, h = omega_h / w;
  LinearSystem sys(diag({1.0}), SparseMatrix(1, 1), diag({w * w}), Eigen::VectorXd::Zero(1));
  Eigen::Matrix3d a;
  for (int c = 0; c < 3; ++c) {
    auto integrator = make(name, kv);
    IntegratorState s{0.0, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)};
    integrator->initialize(sys, s, h);
    s.q[0] = c == 0 ? 1.0 : 0.0;  // any state (q̈ need not be consistent: the map is linear)
    s.qd[0] = c == 1 ? w : 0.0;
    s.qdd[0] = c == 2 ? w * w : 0.0;
    std::string why;
    REQUIRE(integrator->step(sys, s, 1e300, why));
    a.col(c) << s.q[0], s.qd[0] / w, s.qdd[0] / (w * w);
  }
  return Eigen::EigenSolver<Eigen::Matrix3d>(a).eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("Generalized-alpha and HHT damp the highest frequencies at their spectral radius at infinity", "[fast][integrators]") {
  // Closed forms (Chung & Hulbert 1993; Hilber, Hughes & Taylor 1977): as
  // ω h → ∞ the eigenvalues of the amplification matrix tend to −ρ∞
  // (generalized-α: all three) and to (1 + α)/(1 − α) in modulus (HHT). The
  // limit is defective (a Jordan block, triple at ρ∞ = 0), so at ω h = 1e9
  // the eigenvalues sit within (ω h)^(-2/3) = 1e-6 of it, and round-off
  // (1e-16 in the matrix) moves them by its cube root, 5e-6: 1e-4.
  for (double rho : {0.0, 0.3, 0.6, 0.8, 1.0}) {
    INFO("rho_inf = " << rho);
    CHECK(spectral_radius("generalized-alpha", {{"rho_inf", rho}}, 1e9) == Approx(rho).margin(1e-4));
  }
  for (double alpha : {-1.0 / 3.0, -0.1, 0.0}) {
    INFO("alpha = " << alpha);
    CHECK(spectral_radius("hht", {{"alpha", alpha}}, 1e9) == Approx((1 + alpha) / (1 - alpha)).margin(1e-4));
  }
  // And at resolved frequencies the radius is 1 − O((ω h)^4) for ρ∞ < 1
  // (the low modes are barely damped), 1 exactly for the average rule.
  CHECK(spectral_radius("generalized-alpha", {{"rho_inf", 0.8}}, 0.05) == Approx(1.0).margin(1e-5));
  CHECK(spectral_radius("generalized-alpha", {{"rho_inf", 1.0}}, 3.0) == Approx(1.0).margin(1e-12));
}

TEST_CASE("An explicit step above the stability limit fails with a clear reason", "[fast][integrators]") {
  const double w = 1000;  // RK4 limit: dt < 2.785/ω ≈ 2.8 ms
  LinearSystem sys(diag({1.0}), SparseMatrix(1, 1), diag({w * w}), Eigen::VectorXd::Zero(1));
  auto integrator = make("rk4");
  IntegratorState s{0.0, Eigen::VectorXd::Ones(1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)};
  integrator->initialize(sys, s, 0.004);
  std::string why;
  bool ok = true;
  for (int i = 0; i < 5000 && ok; ++i) ok = integrator->step(sys, s, 1e9, why);
  CHECK_FALSE(ok);
  CHECK_THAT(why, Contains("stability limit") && Contains("implicit"));
}

TEST_CASE("A NaN appearing mid-run stops the integration with its time", "[fast][integrators]") {
  for (const char* name : {"newmark", "hht", "generalized-alpha", "rk4", "dopri5"}) {
    LinearSystem sys(diag({1.0}), diag({0.1}), diag({10.0}), Eigen::VectorXd::Zero(1));
    sys.nan_after = 0.5;
    auto integrator = make(name);
    IntegratorState s{0.0, Eigen::VectorXd::Ones(1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)};
    integrator->initialize(sys, s, 0.01);
    std::string why;
    bool ok = true;
    while (ok && s.t < 1.0) ok = integrator->step(sys, s, 1.0, why);
    INFO(name << ": " << why);
    CHECK_FALSE(ok);
    CHECK_THAT(why, Contains("non-finite"));
    CHECK(s.t < 0.52);
  }
}

TEST_CASE("Integrator parameters are checked", "[fast][integrators]") {
  CHECK_THROWS_WITH(make("newmark", {{"gamma", 0.4}}), Contains("simulation.newmark.gamma") && Contains("unstable"));
  CHECK_THROWS_WITH(make("hht", {{"alpha", -0.5}}), Contains("alpha: must be in [-1/3, 0]"));
  CHECK_THROWS_WITH(make("generalized-alpha", {{"rho_inf", 1.2}}), Contains("simulation.generalized-alpha.rho_inf: must be in [0, 1]"));
  CHECK_THROWS_WITH(make("generalized-alpha", {{"rho_inf", -0.1}}), Contains("simulation.generalized-alpha.rho_inf: must be in [0, 1]"));
  CHECK_THROWS_WITH(make("newmark", {{"tolerance", 0.5}}), Contains("simulation.newmark.tolerance"));
  CHECK_THROWS_WITH(make("newmark", {{"max_iterations", 0}}), Contains("simulation.newmark.max_iterations"));
  CHECK_THROWS_WITH(make("dopri5", {{"rel_tolerance", -1}}), Contains("must be > 0"));
  CHECK_THROWS_WITH(make("rk4", {{"order", 4}}), Contains("simulation.rk4.order: `order` is not a key of [simulation.rk4] (it takes no keys)"));
}
