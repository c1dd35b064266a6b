// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/track/track_model.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace railvib::track {

double transition_scale(int s, int n, int nt) {
  const int j = std::min(s, n - 1 - s);
  if (j >= nt) return 1.0;
  const double phi = std::pow(std::sin(std::numbers::pi * (j + 1) / (2.0 * (nt + 1))), 2);
  return 1.0 / phi;
}

namespace {

void add_kelvin(Triplets& C, Triplets& K, int a, int b, const KelvinElement& e) {
  // Spring–dashpot between DOF a and DOF b (b = −1: rigid ground).
  auto add = [](Triplets& t, int a_, int b_, double v) {
    if (v == 0) return;
    t.emplace_back(a_, a_, v);
    if (b_ >= 0) {
      t.emplace_back(b_, b_, v);
      t.emplace_back(a_, b_, -v);
      t.emplace_back(b_, a_, -v);
    }
  };
  add(K, a, b, e.k_n_m);
  add(C, a, b, e.c_ns_m);
}

}  // namespace

TrackModel::TrackModel(const TrackConfig& config, std::shared_ptr<const Foundation> foundation)
    : config_(config), foundation_(std::move(foundation)) {
  config_.validate();
  if (foundation_ == nullptr) throw InputError("TrackModel", "a track needs a foundation (got none)");
  const int n = config_.sleepers;
  const int epb = config_.elements_per_bay;
  const double d = config_.spacing_m;
  fdofs_ = foundation_->dofs_per_sleeper();
  x0_ = -d;
  element_length_ = d / epb;
  const int n_elements = (n + 1) * epb;
  const int n_nodes = n_elements + 1;

  node_w_dof_.assign(n_nodes, -1);
  node_theta_dof_.assign(n_nodes, -1);
  sleeper_dof_.assign(n, -1);
  foundation_dof_.assign(static_cast<std::size_t>(n) * fdofs_, -1);
  int next = 0;
  for (int k = 0; k < n_nodes; ++k) {
    if (k != 0 && k != n_nodes - 1) {
      node_w_dof_[k] = next++;
      node_theta_dof_[k] = next++;
    }
    if (k % epb == 0) {
      const int s = k / epb - 1;
      if (s >= 0 && s < n) {
        sleeper_dof_[s] = next++;
        for (int j = 0; j < fdofs_; ++j) foundation_dof_[s * fdofs_ + j] = next++;
      }
    }
  }
  n_dofs_ = next;

  site_.sleepers = n;
  site_.spacing_m = d;
  site_.sleeper_length_m = config_.sleeper_length_m;
  site_.sleeper_width_m = config_.sleeper_width_m;
  site_.support_scale.resize(n);
  for (int s = 0; s < n; ++s) site_.support_scale[s] = transition_scale(s, n, config_.transition_sleepers);
  {
    const std::vector<int> table = foundation_dof_;
    const int f = fdofs_;
    site_.dof = [table, f](int s, int j) { return table[s * f + j]; };
  }

  Triplets m, c, kk;
  // Rail: condensed Euler–Bernoulli beam, 2·E·I and 2·ρ·A.
  const double EI = 2.0 * config_.rail.E_pa * config_.rail.I_m4;
  const double rhoA = 2.0 * config_.rail.rho_kg_m3 * config_.rail.A_m2;
  const double L = element_length_;
  const double ke[4][4] = {{12, 6 * L, -12, 6 * L},
                           {6 * L, 4 * L * L, -6 * L, 2 * L * L},
                           {-12, -6 * L, 12, -6 * L},
                           {6 * L, 2 * L * L, -6 * L, 4 * L * L}};
  const double me[4][4] = {{156, 22 * L, 54, -13 * L},
                           {22 * L, 4 * L * L, 13 * L, -3 * L * L},
                           {54, 13 * L, 156, -22 * L},
                           {-13 * L, -3 * L * L, -22 * L, 4 * L * L}};
  const double kf = EI / (L * L * L);
  const double mf = rhoA * L / 420.0;
  for (int e = 0; e < n_elements; ++e) {
    const int dofs[4] = {node_w_dof_[e], node_theta_dof_[e], node_w_dof_[e + 1], node_theta_dof_[e + 1]};
    // Bay j lies between sleepers j−1 and j (the end bays reach the clamps).
    // The rail stiffens with its supports, so that the whole track's
    // compliance scales down without the rail becoming soft between stiff
    // supports (which would exaggerate the sleeper-passing excitation).
    const int bay = e / epb;
    const double rail_scale = std::sqrt(site_.support_scale[std::clamp(bay - 1, 0, n - 1)] *
                                        site_.support_scale[std::clamp(bay, 0, n - 1)]);
    for (int a = 0; a < 4; ++a) {
      if (dofs[a] < 0) continue;
      for (int b = 0; b < 4; ++b) {
        if (dofs[b] < 0) continue;
        kk.emplace_back(dofs[a], dofs[b], rail_scale * kf * ke[a][b]);
        m.emplace_back(dofs[a], dofs[b], mf * me[a][b]);
      }
    }
  }
  for (int s = 0; s < n; ++s) {
    m.emplace_back(sleeper_dof_[s], sleeper_dof_[s], config_.sleeper_mass_kg);
    add_kelvin(c, kk, rail_dof_above(s), sleeper_dof_[s], railpad(s));
    add_kelvin(c, kk, sleeper_dof_[s], fdofs_ > 0 ? foundation_dof(s, 0) : -1, ballast(s));
  }
  foundation_->assemble(site_, m, c, kk);

  matrices_from_triplets(n_dofs_, m, c, kk, M_, C_, K_);
}

KelvinElement TrackModel::ballast(int s) const {
  const double f = site_.support_scale[s];
  return {config_.ballast.k_n_m * f, config_.ballast.c_ns_m * f};
}

KelvinElement TrackModel::railpad(int s) const {
  const double f = site_.support_scale[s];
  return {2.0 * config_.railpad.k_n_m * f, 2.0 * config_.railpad.c_ns_m * f};
}

RailPoint TrackModel::locate(double x) const {
  RailPoint p;
  const double xi_global = (x - x0_) / element_length_;
  const int n_elements = rail_nodes() - 1;
  if (!(xi_global >= 0.0) || xi_global > n_elements) return p;
  int e = static_cast<int>(std::floor(xi_global));
  if (e == n_elements) e = n_elements - 1;
  const double xi = xi_global - e;
  const double L = element_length_;
  p.element = e;
  p.dof = {node_w_dof_[e], node_theta_dof_[e], node_w_dof_[e + 1], node_theta_dof_[e + 1]};
  const double xi2 = xi * xi, xi3 = xi2 * xi;
  p.N = {1 - 3 * xi2 + 2 * xi3, L * (xi - 2 * xi2 + xi3), 3 * xi2 - 2 * xi3, L * (xi3 - xi2)};
  return p;
}

double TrackModel::ground_force(int s, const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& qd) const {
  const KelvinElement b = ballast(s);
  const int ds = sleeper_dof_[s];
  const int df = fdofs_ > 0 ? foundation_dof(s, 0) : -1;
  const double dz = q[ds] - (df >= 0 ? q[df] : 0.0);
  const double dv = qd[ds] - (df >= 0 ? qd[df] : 0.0);
  return -(b.k_n_m * dz + b.c_ns_m * dv);
}

}  // namespace railvib::track
