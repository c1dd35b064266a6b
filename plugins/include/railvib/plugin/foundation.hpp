// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Foundation: what lies under the ballast of the 2-D condensed track.
//
// The track (railvib/track/track_model.hpp) owns the rail, railpads,
// sleepers and ballast. Under sleeper s the ballast element (k_b, c_b) joins
// the sleeper to the foundation's *top* DOF of that sleeper, or to rigid
// ground when the foundation adds no DOF. A foundation describes itself by
//   - dofs_per_sleeper(): how many DOFs it adds under each sleeper (local
//     index 0 is the top DOF the ballast acts on); 0 means a rigid subgrade;
//   - assemble(): its constant mass, damping and stiffness, added as
//     triplets at global indices given by `site.dof(s, j)`;
//   - optionally a frequency-dependent dynamic stiffness added to
//     K + iωC − ω²M for receptances (e^{+iωt}), for foundations such as the
//     exact layered soil that have no time-domain form.
// Vertical displacement is positive upward (DESIGN §3). Values are per
// sleeper (both rails). Within the track's transition zones the track asks
// the foundation to stiffen: multiply sleeper-local stiffness and damping by
// `site.support_scale[s]` (≥ 1, equal to 1 in the flexible part).
//
// A passive foundation has symmetric positive semi-definite M, C and K; a
// foundation must refuse (InputError) parameters that are not passive.
//
// Its plugin makes it from the [foundation] parameters and, when its
// constructor takes one, the host's PluginContext (context.hpp: the soil
// layers and the sleeper footprint, typed). The host makes it only when a
// command needs it. A CLM-type foundation derives from ClmFoundation (clm.hpp).
#include <complex>
#include <functional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <railvib/plugin/abi.hpp>
#include <railvib/plugin/triplets.hpp>

namespace railvib::sdk {

/// What the track tells its foundation. Positions are along +x, sleeper s
/// at x = s·spacing_m.
struct FoundationSite {
  int sleepers = 0;
  double spacing_m = 0;
  double sleeper_length_m = 0;  ///< footprint across the track (0: not given)
  double sleeper_width_m = 0;   ///< footprint along the track (0: not given)
  std::vector<double> support_scale;  ///< per sleeper, ≥ 1 in transition zones
  std::function<int(int sleeper, int local)> dof;  ///< global DOF index
};

class Foundation {
 public:
  virtual ~Foundation() = default;

  /// DOFs added under each sleeper; the first is the one the ballast acts on.
  [[nodiscard]] virtual int dofs_per_sleeper() const = 0;

  /// Adds the constant M, C, K of the foundation (symmetric; add both
  /// triangles). Called once per track assembly.
  virtual void assemble(const FoundationSite& site, Triplets& mass, Triplets& damping,
                        Triplets& stiffness) const = 0;

  /// True when add_dynamic_stiffness() contributes.
  [[nodiscard]] virtual bool has_dynamic_stiffness() const { return false; }

  /// Adds a frequency-dependent dynamic stiffness Z(ω) [N/m] between the
  /// foundation DOFs: `z` is dense, indexed by (sleeper, sleeper) on the top
  /// DOFs. Only called when has_dynamic_stiffness().
  virtual void add_dynamic_stiffness(double omega_rad_s, const FoundationSite& site,
                                     Eigen::MatrixXcd& z) const {
    (void)omega_rad_s;
    (void)site;
    (void)z;
  }

  /// False for foundations that only exist in the frequency domain; a time
  /// simulation then refuses them with this reason.
  [[nodiscard]] virtual bool supports_time_domain(std::string* why_not = nullptr) const {
    (void)why_not;
    return true;
  }
};

}  // namespace railvib::sdk

// The names before the SDK had one namespace (issue 22), for existing plugins and code.
namespace railvib {
using sdk::FoundationSite;
using sdk::Foundation;
}  // namespace railvib

/// Defines the plugin entry for a Foundation subclass TYPE constructible from
/// `const railvib::Parameters&`, or from `(const railvib::Parameters&, const
/// railvib::PluginContext&)`.
#define RAILVIB_FOUNDATION_PLUGIN(NAME, VERSION, SUMMARY, TYPE) \
  RAILVIB_DEFINE_PLUGIN_(::railvib::sdk::Kind::foundation, ::railvib::sdk::Foundation, NAME, VERSION, SUMMARY, TYPE)
