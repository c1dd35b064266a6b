// SPDX-License-Identifier: BSD-3-Clause
// Every integrator plugin on the same short coupled passage: a power car at
// 300 km/h entering a short track from the rigid part, until its leading
// wheelset has rolled over the central sleeper. The schemes
// share nothing but the residual form, so their agreement on the peak
// ground force, and each one's convergence at its own order when dt is
// halved, check them against each other on the real nonlinear system
// (Hertz contacts, moving loads). A scheme is one row of kSchemes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include <railvib/coupled/simulation.hpp>
#include <railvib/io/csv.hpp>

#include "support/power_car.hpp"
#include "support/series_compare.hpp"

using namespace railvib;

namespace {

// One element per bay (L = 0.6 m) and bogie centres 14.4 m apart instead of
// the paper's 14 m: every wheelset is then a whole number of elements from
// the leading one, the run starts with the leading wheelset on a node, and
// all wheels cross element boundaries at the same instants, multiples of
// L/v = 7.2 ms. The steps below divide 7.2 ms, so no step straddles a
// boundary, where the rail height under a wheel (Hermite: C¹ in x, not C²)
// would cap every scheme at order 3 or less.
constexpr double kCrossing_s = 0.6 / (300 / 3.6);
constexpr double kStartX = -1.2;  // a node of the rigid track, 0.6 m before the flexible one

struct Scheme {
  const char* name;
  std::vector<std::string> settings;  ///< [simulation.<name>] keys
  int steps_per_crossing;             ///< dt = 7.2 ms / this (initial step for adaptive schemes)
  int order;                          ///< 0: adaptive (checked by the agreement only)
};

// Implicit schemes (unconditionally stable) at a dt that resolves the
// ≈170 Hz wheel-on-track resonance (5.8 ms period) with ~80 steps; explicit
// ones at a third of their stability limit (checked below against ω_max of
// the linearised system).
const std::vector<Scheme> kSchemes = {
    {"newmark", {}, 96, 2},
    {"hht", {"alpha=-0.05"}, 96, 2},
    {"rk4", {}, 720, 4},
    {"dopri5", {}, 720, 0},
    {"generalized-alpha", {"rho_inf=0.9"}, 96, 2},
};

// 14 sleepers (8.4 m, 4-sleeper zones): the leading wheelset enters through a
// transition and passes the central sleeper (4.2 m), all this test looks
// at. Every scheme integrates the same system, so the track's length does
// not enter the comparison. Starting on the rigid track (at rest, exactly
// static) excites no high track modes, which a start on the flexible track
// would (the static state is not the rolling one) and which would keep the
// implicit schemes out of their asymptotic range.
std::vector<std::string> overrides(const Scheme& s, int steps_per_crossing) {
  std::vector<std::string> o = {"track.sleepers=14", "track.elements_per_bay=1", "track.transition_sleepers=4",
                                "simulation.integrator=" + std::string(s.name),
                                "simulation.dt=" + io::format_number(kCrossing_s / steps_per_crossing),
                                "simulation.output_dt=" + io::format_number(kCrossing_s / 4),
                                "simulation.start_x=" + io::format_number(kStartX),
                                "simulation.duration=" + io::format_number(11 * kCrossing_s)};
  for (const auto& kv : s.settings) o.push_back("simulation." + std::string(s.name) + "." + kv);
  return o;
}

std::vector<double> central_history(const Scheme& s, int steps_per_crossing) {
  const auto c = testing::build_case(testing::power_car_study(7.2), overrides(s, steps_per_crossing));
  const auto r = coupled::simulate(c.study);
  const auto central = static_cast<std::size_t>(c.track->central_sleeper());
  std::vector<double> g;
  for (const auto& f : r.ground_force_n) g.push_back(f[central]);
  return g;
}


double explicit_dt() { return kCrossing_s / 720; }

}  // namespace

TEST_CASE("The explicit schemes' step is a third of their stability limit on the coupled system", "[fast][coupled][integrators]") {
  // RK4 is stable for dt < 2.785/ω_max (DOPRI5: 3.3/ω_max), ω_max of the
  // coupled system linearised at its static state: the rail's shortest
  // bending waves on 0.6 m elements. A third of it keeps ω_max·dt ≈ 0.8,
  // where RK4's error on the stiffest modes is already in its asymptotic
  // range (at half the limit the order test below sees a ratio of 21, not 16).
  const auto c = testing::build_case(testing::power_car_study(7.2), overrides(kSchemes[0], kSchemes[0].steps_per_crossing));
  coupled::CoupledSystem sys(c.vehicle, c.track, {}, c.hertz(), c.speed(), kStartX);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sys.size());
  q.head(sys.vehicle_dofs()) = vehicle::static_equilibrium(c.on_rigid_rail).q;
  coupled::solve_static_equilibrium(sys, 0.0, q);
  SparseMatrix K, C, M;
  sys.jacobians(0.0, q, q * 0, q * 0, K, C, M);
  const Eigen::MatrixXd k(K), m(M);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (k + k.transpose()), m, Eigen::EigenvaluesOnly);
  const double omega_max = std::sqrt(eig.eigenvalues().maxCoeff());
  INFO("omega_max = " << omega_max << " rad/s, RK4 limit " << 2.785 / omega_max << " s, explicit dt " << explicit_dt() << " s");
  CHECK(explicit_dt() <= 0.4 * 2.785 / omega_max);
  CHECK(explicit_dt() >= 0.25 * 2.785 / omega_max);
  for (const auto& s : kSchemes)
    if (s.order != 2) CHECK(kCrossing_s / s.steps_per_crossing == Approx(explicit_dt()).epsilon(1e-12));
}

TEST_CASE("Every integrator runs the coupled passage and they agree on the peak ground force", "[fast][coupled][integrators]") {
  // The peak is the leading wheelset over the central sleeper (4.2 m); the
  // implicit schemes' dt resolves it to 0.01 %, the explicit ones much
  // better: 0.5 % leaves room for a scheme that is not as accurate, none
  // for one that solves another system (a wrong sign, a missing term).
  std::vector<double> peaks;
  for (const auto& s : kSchemes) {
    const auto g = central_history(s, s.steps_per_crossing);
    peaks.push_back(*std::max_element(g.begin(), g.end()));
    INFO(s.name << ": peak " << peaks.back() << " N");
    CHECK(std::abs(peaks.back() - peaks.front()) <= 0.005 * peaks.front());
  }
  // The peak is a real one: the wheelset puts about a quarter of its load on the sleeper.
  CHECK(peaks.front() > 25e3);
}

TEST_CASE("Halving dt converges at each fixed-step scheme's order on the coupled passage", "[fast][coupled][integrators]") {
  // e(h) = max_t |g_h − g_{h/2}| of the central ground force; e(h)/e(h/2)
  // → 2^p. At these steps the observed ratios are within 15 % of it; 25 %
  // still tells p from p ± 1 (a factor of 2). DOPRI5 is adaptive (dt is its
  // first step only): it is checked by the agreement above.
  for (const auto& s : kSchemes) {
    if (s.order == 0) continue;
    const auto g1 = central_history(s, s.steps_per_crossing);
    const auto g2 = central_history(s, 2 * s.steps_per_crossing);
    const auto g4 = central_history(s, 4 * s.steps_per_crossing);
    const double e1 = testing::max_abs_difference(g1, g2), e2 = testing::max_abs_difference(g2, g4);
    INFO(s.name << ": e(dt) " << e1 << " N, e(dt/2) " << e2 << " N, ratio " << e1 / e2);
    CHECK(e1 / e2 == Approx(std::pow(2.0, s.order)).epsilon(0.25));
  }
}
