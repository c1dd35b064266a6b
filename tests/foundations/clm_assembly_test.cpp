// SPDX-License-Identifier: BSD-3-Clause
// The CLM foundation (foundations/clm, and impedance-fitted, which assembles
// the same chain from fitted values) against its matrices written out by
// hand, and its passivity bound against the spectrum of the chain.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include <railvib/soil/clm_fit.hpp>
#include <railvib/study/clm_fit_spec.hpp>
#include <railvib/study/study.hpp>
#include <railvib/track/track_model.hpp>

#include "support/track_fixtures.hpp"
#include "support/track_toml.hpp"

using namespace railvib;

namespace {

struct Dense {
  Eigen::MatrixXd M, C, K;
};

// A site whose DOF map is not the identity (s ↦ 2s + 1) and whose support
// scale varies the way a transition zone's does, with an uneven step.
FoundationSite site(int n, std::vector<double> scale) {
  FoundationSite s;
  s.sleepers = n;
  s.spacing_m = 0.6;
  s.support_scale = std::move(scale);
  s.dof = [](int sleeper, int local) { return 2 * sleeper + 1 + local; };
  return s;
}

Dense assemble(const Foundation& f, const FoundationSite& s) {
  Triplets m, c, k;
  f.assemble(s, m, c, k);
  const int n = 2 * s.sleepers + 1;
  Eigen::SparseMatrix<double> M, C, K;
  matrices_from_triplets(n, m, c, k, M, C, K);
  return {Eigen::MatrixXd(M), Eigen::MatrixXd(C), Eigen::MatrixXd(K)};
}

// Kouroussis et al. (2011): mass m under each sleeper, (k, c) to the
// bedrock, (k_c, c_c) between neighbours. In a transition zone every term
// of sleeper s is multiplied by f_s and a coupling between s and s+1 by
// √(f_s f_{s+1}) on its off-diagonal (docs/track-model.md: D^½ A D^½). So
//   A_ss = f_s (a + a_c·(number of neighbours of s)),
//   A_s,s+1 = −a_c √(f_s f_{s+1}),
// for A = K (a = k) and A = C (a = c). A negative c_c makes the
// off-diagonal damping positive.
Dense by_hand(const soil::ClmParameters& p, const FoundationSite& s) {
  const int n = 2 * s.sleepers + 1;
  Dense d{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
  const auto& f = s.support_scale;
  for (int i = 0; i < s.sleepers; ++i) {
    const int a = s.dof(i, 0);
    const int neighbours = (i > 0) + (i + 1 < s.sleepers);
    d.M(a, a) = p.mass_kg;
    d.K(a, a) = f[i] * (p.k_n_m + neighbours * p.k_coupling_n_m);
    d.C(a, a) = f[i] * (p.c_ns_m + neighbours * p.c_coupling_ns_m);
    if (i + 1 < s.sleepers) {
      const int b = s.dof(i + 1, 0);
      const double g = std::sqrt(f[i] * f[i + 1]);
      d.K(a, b) = d.K(b, a) = -p.k_coupling_n_m * g;
      d.C(a, b) = d.C(b, a) = -p.c_coupling_ns_m * g;
    }
  }
  return d;
}

void check_same(const Dense& got, const Dense& want) {
  // Each entry is at most three products summed: 1e-14 of the largest entry.
  for (auto [g, w, name] : {std::tuple{&got.M, &want.M, "M"}, std::tuple{&got.C, &want.C, "C"}, std::tuple{&got.K, &want.K, "K"}}) {
    INFO(name << " assembled:\n" << *g << "\nby hand:\n" << *w);
    CHECK((*g - *w).cwiseAbs().maxCoeff() <= 1e-14 * w->cwiseAbs().maxCoeff());
  }
}

Parameters clm_parameters(const soil::ClmParameters& p) {
  return testing::params({{"mass", p.mass_kg}, {"k", p.k_n_m}, {"c", p.c_ns_m}, {"k_coupling", p.k_coupling_n_m},
                          {"c_coupling", p.c_coupling_ns_m}});
}

double lambda_min(const Eigen::MatrixXd& a) { return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues()(0); }

const soil::ClmParameters kTable3{460, 40e6, 426e3, 63e6, -73e3};
const std::vector<double> kScale{6.0, 3.1, 1.4, 1.0, 1.0, 1.0, 2.2, 5.0};

}  // namespace

TEST_CASE("CLM assembles the hand-built tridiagonal chain, with the sign of c_coupling", "[fast][foundations][clm]") {
  const FoundationSite s = site(static_cast<int>(kScale.size()), kScale);
  check_same(assemble(*testing::make_foundation("clm", clm_parameters(kTable3)), s), by_hand(kTable3, s));
  // A positive coupling damping too (the off-diagonal then is negative).
  const soil::ClmParameters positive{300, 20e6, 100e3, 10e6, 25e3};
  check_same(assemble(*testing::make_foundation("clm", clm_parameters(positive)), s), by_hand(positive, s));
  // Table 3's negative c_c lowers the diagonal damping of a mid-chain sleeper
  // to c + 2c_c = 280 kN s/m and couples neighbours by +73 kN s/m.
  const Dense d = assemble(*testing::make_foundation("clm", clm_parameters(kTable3)), site(3, {1, 1, 1}));
  CHECK(d.C(s.dof(1, 0), s.dof(1, 0)) == Approx(280e3).epsilon(1e-15));
  CHECK(d.C(s.dof(0, 0), s.dof(1, 0)) == Approx(73e3).epsilon(1e-15));
}

TEST_CASE("impedance-fitted assembles the same chain from its fitted parameters", "[fast][foundations][clm]") {
  // A homogeneous soil keeps the fit short; the footprint and the band are
  // those of docs/soil.md.
  const Study st = parse_study("format = 1\n" + testing::table3_track_toml(30, "", true) + R"([soil]
layers = [ { E = 129e6, nu = 0.3, rho = 1600, damping = 0.025 } ]
[foundation]
model = "impedance-fitted"
band = [1.0, 100.0]
)",
                               "fit.toml");
  const auto fit = soil::fit_clm(study::clm_fit_spec(st.foundation->parameters, st.plugin_context()));
  REQUIRE(fit.parameters.passive());
  const FoundationSite s = site(static_cast<int>(kScale.size()), kScale);
  check_same(assemble(*st.require_foundation(), s), by_hand(fit.parameters, s));
}

TEST_CASE("CLM passivity: accepted at the bound c + 4 c_c = 0, refused just beyond", "[fast][foundations][clm]") {
  // The chain's damping is C = D^½ (c I + c_c L) D^½, L the path-graph
  // Laplacian, whose eigenvalues are 2 − 2 cos(jπ/n), j < n: they fill
  // [0, 4) as n grows. So C ⪰ 0 for every track length iff c + c_c λ ≥ 0 for
  // all λ ∈ [0, 4], i.e. c_c ≥ −c / 4 when c_c < 0 (the same for k, k_c).
  // The closed-form spectrum is checked here against Eigen's.
  const int n = 200;
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) {
    L(i, i) += 1, L(i + 1, i + 1) += 1;
    L(i, i + 1) = L(i + 1, i) = -1;
  }
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(L).eigenvalues();
  const double lambda_max = 2 - 2 * std::cos(std::numbers::pi * (n - 1) / n);
  CHECK(ev(n - 1) == Approx(lambda_max).epsilon(1e-12));
  CHECK(ev(0) == Approx(0).margin(1e-12));
  const double sup_lambda = 4.0;  // lim λ_max as n → ∞
  CHECK(sup_lambda - lambda_max < 1e-3);

  auto with = [](double kc, double cc) { return soil::ClmParameters{460, 40e6, 426e3, kc, cc}; };
  const double c_bound = -426e3 / sup_lambda, k_bound = -40e6 / sup_lambda;
  // At the bound: accepted, and the assembled damping of a long chain (with
  // transition scaling at both ends) is positive semi-definite.
  std::vector<double> scale(static_cast<std::size_t>(n), 1.0);
  for (int j = 0; j < 10; ++j) scale[static_cast<std::size_t>(j)] = scale[static_cast<std::size_t>(n - 1 - j)] = track::transition_scale(j, n, 10);
  const FoundationSite s = site(n, scale);
  const Dense at = assemble(*testing::make_foundation("clm", clm_parameters(with(k_bound, c_bound))), s);
  const double c_norm = at.C.cwiseAbs().maxCoeff(), k_norm = at.K.cwiseAbs().maxCoeff();
  // The zero rows of the unused DOFs give eigenvalues 0; round-off 1e-12.
  CHECK(lambda_min(at.C) >= -1e-12 * c_norm);
  CHECK(lambda_min(at.K) >= -1e-12 * k_norm);
  // Just beyond (1e-9 relative): refused, naming the key.
  for (auto [p, key] : {std::pair{with(0, c_bound * (1 + 1e-9)), "c_coupling"}, std::pair{with(k_bound * (1 + 1e-9), 0), "k_coupling"}}) {
    CHECK_THROWS_WITH(testing::make_foundation("clm", clm_parameters(p)), Catch::Contains("foundation." + std::string(key)));
  }
  // And the bound is sharp: 0.1 % beyond it, a 200-sleeper chain (λ_max
  // within 6e-5 of 4) already has a negative damping eigenvalue. Built by
  // hand, since the plugin refuses it.
  const Dense beyond = by_hand(with(0, c_bound * 1.001), site(n, std::vector<double>(static_cast<std::size_t>(n), 1.0)));
  CHECK(lambda_min(beyond.C) < -1e-5 * 426e3);
}

TEST_CASE("A track on the CLM at the passivity bound has a positive semi-definite damping matrix", "[fast][foundations][clm]") {
  // Rail (undamped), pads, ballast and foundation: a sum of semi-definite
  // parts, hence semi-definite, with zero eigenvalues on the rail rotations.
  track::TrackConfig c = testing::mevergnies_track();
  c.sleepers = 40;
  c.elements_per_bay = 1;
  const track::TrackModel m(c, testing::make_foundation("clm", clm_parameters({460, 40e6, 426e3, -10e6, -426e3 / 4})));
  const Eigen::MatrixXd C(m.C());
  CHECK(lambda_min(C) >= -1e-12 * C.cwiseAbs().maxCoeff());
  const Eigen::MatrixXd K(m.K());
  CHECK(lambda_min(K) > 0);  // clamped ends: no rigid-body mode
}
