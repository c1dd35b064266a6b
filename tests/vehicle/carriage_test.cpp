// SPDX-License-Identifier: BSD-3-Clause
// One carriage against a hand-assembled linear bounce-pitch model: a carbody
// (bounce z_c, pitch θ_c) on two bogies of different types (z_b, θ_b each),
// four wheelsets (z_w) on the linearised Hertz contact of a rigid rail. By
// hand, each vertical spring-damper between points at x-offsets contributes
// k b bᵀ (and c b bᵀ) with s = bᵀq, where a point at offset a on a body that
// pitches by θ moves by −a θ (T_rot_y: z = −a sin θ).
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include <Eigen/Dense>

#include <railvib/study/study.hpp>
#include <railvib/vehicle/rigid_track.hpp>

#include "support/vehicle_toml.hpp"

using namespace railvib::vehicle;

namespace {

// Two bogie types, so that a mix-up of type and bogie shows.
railvib::vehicle::Composition carriage() {
  Composition c;
  c.bogie_types.push_back({"front", 3300, 2900, 2000, {1.5, -1.5}, {2.1e6, 40e3}, {2.4e6, 35e3}, {}});
  c.bogie_types.push_back({"rear", 4100, 3600, 2100, {1.3, -1.3}, {1.7e6, 30e3}, {1.1e6, 25e3}, {}});
  c.carbodies.push_back({"car", 28000, 1.1e6, 1.2, {}});
  c.bogies.push_back({"F", 0, 9.0, {0}, {}});
  c.bogies.push_back({"R", 1, -8.0, {0}, {}});
  return c;
}

const std::string kCarriage =
    "format = 1\n[vehicle]\nmodel = \"C\"\nhertz_constant = 9e10\n" + railvib::testing::composition_toml(carriage());

}  // namespace

TEST_CASE("one carriage: M, K, C and frequencies equal the hand-assembled linear model", "[fast][vehicle]") {
  const railvib::Study study = railvib::parse_study(kCarriage, "carriage.toml");
  const VehicleConfig& cfg = study.require_vehicle();
  const VehicleModel vm =
      build_vehicle_model(cfg.composition, ModelKind::C, {.speed_m_s = 80, .rigid_rail_hertz_n_m1_5 = cfg.hertz_constant_n_m1_5});
  REQUIRE(vm.mb.dofs() == 10);
  const StaticEquilibrium eq = static_equilibrium(vm);
  const Linearisation lin = linearise(vm, eq.q);

  std::map<std::string, int> dof;
  for (int j = 0; j < 10; ++j) dof[vm.dof_names[static_cast<std::size_t>(j)]] = j;
  const int zc = dof.at("car.bounce"), tc = dof.at("car.pitch"), zF = dof.at("F.bounce"), tF = dof.at("F.pitch"),
            zR = dof.at("R.bounce"), tR = dof.at("R.pitch");
  const int w[4] = {dof.at("F.wheelset-1.bounce"), dof.at("F.wheelset-2.bounce"), dof.at("R.wheelset-1.bounce"),
                    dof.at("R.wheelset-2.bounce")};

  // --- the hand model -----------------------------------------------------
  const double g = kGravity_m_s2, K_hz = 9e10;
  const double xc = 1.2, xF = 9.0, xR = -8.0, mc = 28000;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(10, 10), K = M, C = M;
  M(zc, zc) = mc;
  M(tc, tc) = 1.1e6;
  M(zF, zF) = 3300;
  M(tF, tF) = 2900;
  M(zR, zR) = 4100;
  M(tR, tR) = 3600;
  M(w[0], w[0]) = M(w[1], w[1]) = 2000;
  M(w[2], w[2]) = M(w[3], w[3]) = 2100;
  auto spring = [&](std::initializer_list<std::pair<int, double>> b, double k, double c) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(10);
    for (auto [j, coef] : b) v[j] += coef;
    K += k * v * v.transpose();
    C += c * v * v.transpose();
  };
  spring({{zc, 1}, {tc, -(xF - xc)}, {zF, -1}}, 2.4e6, 35e3);  // secondary, front
  spring({{zc, 1}, {tc, -(xR - xc)}, {zR, -1}}, 1.1e6, 25e3);  // secondary, rear
  spring({{zF, 1}, {tF, -1.5}, {w[0], -1}}, 2.1e6, 40e3);      // primaries
  spring({{zF, 1}, {tF, 1.5}, {w[1], -1}}, 2.1e6, 40e3);
  spring({{zR, 1}, {tR, -1.3}, {w[2], -1}}, 1.7e6, 30e3);
  spring({{zR, 1}, {tR, 1.3}, {w[3], -1}}, 1.7e6, 30e3);
  // Contact: lever-rule loads, δ = (N / 2K)^{2/3}, k = dN/dδ = 3 K δ^{1/2}.
  const double share_F = mc * (xc - xR) / (xF - xR), share_R = mc - share_F;
  const double N[4] = {((share_F + 3300) / 2 + 2000) * g, ((share_F + 3300) / 2 + 2000) * g,
                       ((share_R + 4100) / 2 + 2100) * g, ((share_R + 4100) / 2 + 2100) * g};
  for (int k = 0; k < 4; ++k) {
    const double delta = std::pow(N[k] / (2 * K_hz), 2.0 / 3.0);
    K(w[k], w[k]) += 3 * K_hz * std::sqrt(delta);
    CHECK(eq.wheel_load_n[static_cast<std::size_t>(k)] == Approx(N[k]).epsilon(1e-9));
  }

  // --- comparisons ------------------------------------------------------------
  // M is exact (constant, diagonal).
  CHECK((lin.M - M).norm() <= 1e-12 * M.norm());
  // K and C differ from the linear model only through the pitch at rest
  // (the carbody sits nose-up by θ ≈ 3e-3 rad on the softer rear secondary):
  // lever arms a cos θ instead of a, and the geometric stiffness F·a·sin θ,
  // both of relative order θ². Entry by entry, relative to √(K_ii K_jj):
  const double theta = std::abs(eq.q[tc]);
  CHECK(theta > 1e-3);  // the check below is not vacuous
  const double tol = 3 * theta * theta;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      INFO("entry " << vm.dof_names[static_cast<std::size_t>(i)] << ", " << vm.dof_names[static_cast<std::size_t>(j)]);
      CHECK(std::abs(lin.K(i, j) - K(i, j)) <= tol * std::sqrt(K(i, i) * K(j, j)));
      CHECK(std::abs(lin.C(i, j) - C(i, j)) <= tol * std::sqrt(C(i, i) * C(j, j)));
    }
  }
  // Linearised about q = 0 instead (θ = 0, wheels just touching: no contact
  // stiffness yet) they are the suspension matrices to round-off.
  const Linearisation at_zero = linearise(vm, Eigen::VectorXd::Zero(10));
  Eigen::MatrixXd K_springs = K;
  for (int k = 0; k < 4; ++k) K_springs(w[k], w[k]) -= 3 * K_hz * std::sqrt(std::pow(N[k] / (2 * K_hz), 2.0 / 3.0));
  CHECK((at_zero.K - K_springs).norm() <= 1e-12 * K_springs.norm());
  CHECK((at_zero.C - C).norm() <= 1e-12 * C.norm());
  // Natural frequencies: required within 0.1 %; the differences above bound
  // them by the same θ².
  Linearisation hand{M, C, K};
  const Eigen::VectorXd f_kernel = undamped_frequencies_hz(lin), f_hand = undamped_frequencies_hz(hand);
  for (int i = 0; i < 10; ++i) CHECK(f_kernel[i] == Approx(f_hand[i]).epsilon(std::max(tol, 1e-9)));
  const auto m_kernel = modes(lin), m_hand = modes(hand);
  REQUIRE(m_kernel.size() == m_hand.size());
  for (std::size_t i = 0; i < m_kernel.size(); ++i) {
    CHECK(m_kernel[i].frequency_hz == Approx(m_hand[i].frequency_hz).epsilon(tol));
    CHECK(m_kernel[i].damping_ratio == Approx(m_hand[i].damping_ratio).epsilon(tol));
    CHECK(std::abs(m_kernel[i].frequency_hz / m_hand[i].frequency_hz - 1) < 1e-3);  // the requirement itself
  }
  // The carriage's lowest modes are the carbody on its secondary suspension
  // (~1 Hz) and the highest the wheelsets on the contact (~180 Hz).
  CHECK(f_hand[0] > 0.5);
  CHECK(f_hand[0] < 2.0);
  CHECK(f_hand[9] > 100);
}
