// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Integrator: advances a DynamicSystem in time.
//
// Contract (Ceres-sized): initialize() once with the state at t0 (q, q̇
// consistent; q̈ may be computed by the integrator from r = 0), then step()
// repeatedly; each call advances the state by one step of at most `dt_max`
// seconds and returns false, with a reason, when it cannot (divergence of the
// Newton iterations, a non-finite value, a step below the minimum). Fixed-step
// schemes take exactly dt. The state vectors are owned by the caller and
// updated in place; an implementation allocates nothing in step().
#include <string>

#include <Eigen/Core>

#include <railvib/plugin/abi.hpp>
#include <railvib/plugin/dynamic_system.hpp>

namespace railvib::sdk {

struct IntegratorState {
  double t = 0;          ///< s
  Eigen::VectorXd q;     ///< configuration
  Eigen::VectorXd qd;    ///< velocity
  Eigen::VectorXd qdd;   ///< acceleration
};

class Integrator {
 public:
  virtual ~Integrator() = default;

  /// Prepares for `system` starting at `state`, with (initial) step dt [s].
  virtual void initialize(DynamicSystem& system, IntegratorState& state, double dt) = 0;

  /// Advances `state` by one step not going past `t_end`. On failure returns
  /// false and sets `why`.
  virtual bool step(DynamicSystem& system, IntegratorState& state, double t_end, std::string& why) = 0;

  /// Order of accuracy (for documentation and tests).
  [[nodiscard]] virtual int order() const = 0;

  /// True for schemes that need only acceleration() (explicit).
  [[nodiscard]] virtual bool is_explicit() const = 0;
};

}  // namespace railvib::sdk

// The names before the SDK had one namespace (issue 22), for existing plugins and code.
namespace railvib {
using sdk::IntegratorState;
using sdk::Integrator;
}  // namespace railvib

/// Defines the plugin entry for an Integrator subclass TYPE constructible from
/// `const railvib::Parameters&`.
#define RAILVIB_INTEGRATOR_PLUGIN(NAME, VERSION, SUMMARY, TYPE) \
  RAILVIB_DEFINE_PLUGIN_(::railvib::sdk::Kind::integrator, ::railvib::sdk::Integrator, NAME, VERSION, SUMMARY, TYPE)
