// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// TrackModel: the condensed 2-D track of the paper (§4.3, Fig. 7), assembled
// once into constant sparse M, C, K (paper eq. 2).
//
// Geometry (x along +x, z upward, SI units):
//   - sleeper s (0 ≤ s < n) at x_s = s·d;
//   - the flexible rail spans x ∈ [−d, n·d]: n + 1 bays of `elements_per_bay`
//     Euler–Bernoulli Hermite beam elements (DOFs: deflection w, slope θ per
//     node). Both end nodes are clamped (w = θ = 0): beyond them the rail is
//     rigid at z = 0;
//   - railpad (2·k_p, 2·c_p) between the rail node above sleeper s and the
//     sleeper mass m; ballast (k_b, c_b) between the sleeper and the
//     foundation's top DOF (or rigid ground);
//   - transition zones: within `transition_sleepers` of either end the
//     supports stiffen smoothly, k → k/φ, c → c/φ with
//     φ_j = sin²(π(j+1) / (2(n_t+1))), j = 0 at the outermost sleeper, and the
//     rail's EI with them (geometric mean of a bay's two sleepers), so that
//     the whole track's compliance rises from nearly rigid to nominal without
//     a step and without the rail going soft between stiff supports.
// DOFs are numbered along the track (rail node, then the sleeper and the
// foundation DOFs under it), which keeps M, C, K banded.
#include <array>
#include <memory>
#include <vector>

#include <Eigen/SparseCore>

#include <railvib/plugin/foundation.hpp>
#include <railvib/track/track_config.hpp>

namespace railvib::track {

/// Interpolation of the rail deflection at a point x on the flexible rail:
/// w(x) = Σ N[i]·q[dof[i]] over the element's four DOFs (dof −1: clamped, 0).
struct RailPoint {
  int element = -1;
  std::array<int, 4> dof{-1, -1, -1, -1};
  std::array<double, 4> N{0, 0, 0, 0};
};

class TrackModel {
 public:
  /// Assembles the track; `config` is checked (TrackConfig::validate) and a
  /// foundation is required (both InputError).
  TrackModel(const TrackConfig& config, std::shared_ptr<const Foundation> foundation);

  [[nodiscard]] const TrackConfig& config() const noexcept { return config_; }
  [[nodiscard]] const Foundation& foundation() const noexcept { return *foundation_; }
  [[nodiscard]] const FoundationSite& site() const noexcept { return site_; }

  [[nodiscard]] int dofs() const noexcept { return n_dofs_; }
  [[nodiscard]] const Eigen::SparseMatrix<double>& M() const noexcept { return M_; }
  [[nodiscard]] const Eigen::SparseMatrix<double>& C() const noexcept { return C_; }
  [[nodiscard]] const Eigen::SparseMatrix<double>& K() const noexcept { return K_; }

  [[nodiscard]] int sleepers() const noexcept { return config_.sleepers; }
  [[nodiscard]] int central_sleeper() const noexcept { return config_.sleepers / 2; }
  [[nodiscard]] double sleeper_x(int s) const noexcept { return s * config_.spacing_m; }
  [[nodiscard]] int sleeper_dof(int s) const { return sleeper_dof_[s]; }
  /// Global DOF of local foundation DOF j under sleeper s (j < dofs_per_sleeper).
  [[nodiscard]] int foundation_dof(int s, int j) const { return foundation_dof_[s * fdofs_ + j]; }

  [[nodiscard]] int rail_nodes() const noexcept { return static_cast<int>(node_w_dof_.size()); }
  [[nodiscard]] double rail_node_x(int k) const noexcept { return x0_ + k * element_length_; }
  [[nodiscard]] int rail_node_above(int s) const noexcept { return (s + 1) * config_.elements_per_bay; }
  [[nodiscard]] int rail_w_dof(int k) const { return node_w_dof_[k]; }
  [[nodiscard]] int rail_theta_dof(int k) const { return node_theta_dof_[k]; }
  /// Rail deflection DOF above sleeper s.
  [[nodiscard]] int rail_dof_above(int s) const { return node_w_dof_[rail_node_above(s)]; }

  /// x range of the flexible rail [x_begin, x_end]; outside, the rail is rigid.
  [[nodiscard]] double flexible_begin_x() const noexcept { return x0_; }
  [[nodiscard]] double flexible_end_x() const noexcept { return x0_ + (rail_nodes() - 1) * element_length_; }
  [[nodiscard]] double element_length() const noexcept { return element_length_; }

  /// Hermite interpolation of the rail at x (element −1 outside the flexible part).
  [[nodiscard]] RailPoint locate(double x) const;

  /// Ballast element of sleeper s including the transition scaling.
  [[nodiscard]] KelvinElement ballast(int s) const;
  [[nodiscard]] KelvinElement railpad(int s) const;  ///< condensed (×2), scaled
  [[nodiscard]] double support_scale(int s) const { return site_.support_scale[s]; }

  /// Ground force under sleeper s [N, positive downward] for displacements q
  /// and velocities qd: −[k_b(z_s − z_f) + c_b(ż_s − ż_f)] (DESIGN §3). q
  /// and qd are the track's DOFs (a segment of a coupled state, read in place).
  [[nodiscard]] double ground_force(int s, const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& qd) const;

 private:
  TrackConfig config_;
  std::shared_ptr<const Foundation> foundation_;
  FoundationSite site_;
  int fdofs_ = 0;
  int n_dofs_ = 0;
  double x0_ = 0;
  double element_length_ = 0;
  std::vector<int> node_w_dof_, node_theta_dof_, sleeper_dof_, foundation_dof_;
  Eigen::SparseMatrix<double> M_, C_, K_;
};

/// Support scale of the transition zone (1 in the flexible part), see above.
[[nodiscard]] double transition_scale(int sleeper, int sleepers, int transition_sleepers);

}  // namespace railvib::track
