// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A coupled vehicle/track run (paper §5): the vehicle starts in static
// equilibrium of vehicle + track under gravity (DESIGN §3: no drop-in
// transient), then the integrator advances the coupled system and every
// output_dt the observer receives a sample.
//
//   coupled::Problem problem{track, vehicle, profile, 1e11};
//   auto integrator = PluginLoader().make_integrator("newmark", {});
//   coupled::Recorder recorder;
//   coupled::simulate(problem, *integrator, {.dt_s = 2e-4}, recorder);
//
// Study files reach the same function through study/simulation.hpp.
#include <cstddef>
#include <functional>
#include <optional>

#include <railvib/coupled/coupled_system.hpp>
#include <railvib/coupled/observer.hpp>
#include <railvib/coupled/problem.hpp>
#include <railvib/plugin/integrator.hpp>

namespace railvib::coupled {

/// How the run is integrated and sampled.
struct Options {
  double dt_s = 1e-4;         ///< time step (initial step of adaptive schemes)
  double output_dt_s = 1e-3;  ///< sampling of the outputs, a whole multiple of dt_s
  /// Leading wheelset at t = 0 [m]; default: 10 m before the flexible track
  /// (on the rigid part).
  std::optional<double> start_x_m{};
  /// Default: until the last wheelset is 10 m past the flexible track.
  std::optional<double> duration_s{};
  /// Plausibility bounds (docs/simulation.md): a run needing more time steps,
  /// or more memory for its stored samples, is refused before it starts
  /// unless the caller raises the bound.
  double max_steps = 1e8;
  double max_output_mb = 1024;
  /// A run that never puts a wheel on the flexible track is refused as a
  /// likely mistake (a start or duration typo) unless asked for: the vehicle
  /// alone on the rigid approach, e.g. a wheel flat striking a rigid rail.
  bool allow_rigid_rail_only = false;
  /// Called after each sample with (samples done, samples in all); may throw
  /// to stop the run.
  std::function<void(std::size_t done, std::size_t total)> progress{};

  /// Throws InputError naming the field ("Options.output_dt_s"): dt > 0,
  /// output_dt a whole multiple of dt, duration > 0, a finite start.
  void validate() const;
  /// validate(), then the plausibility rules against `problem`: the wheels
  /// move at most one rail element per step (v·dt ≤ element length), some
  /// wheel rolls on the flexible track (unless allow_rigid_rail_only), the step count stays within
  /// max_steps and the stored samples within max_output_mb. Each refusal
  /// says the numbers (the largest dt allowed, the steps needed).
  void validate(const Problem& problem) const;
};

/// The run the options resolve to for a problem.
struct Passage {
  double start_x_m = 0;     ///< leading wheelset at t = 0
  double duration_s = 0;
  std::size_t samples = 0;  ///< output samples, t = 0 included
  double x_begin_m = 0;     ///< the wheels roll over [x_begin_m, x_end_m] (last
  double x_end_m = 0;       ///< wheelset at t = 0 to the leading one at the end)
};
[[nodiscard]] Passage passage(const Problem& problem, const Options& options);

/// The stretch of rail a profile must cover for `problem` run with
/// `options`: the wheels' travel (Passage::x_begin_m to x_end_m) and 1 m
/// either side. Problem::profile sampled over it is what every study
/// command runs on (study::problem_of).
struct ProfileRange {
  double x_begin_m = 0;
  double x_end_m = 0;
};
[[nodiscard]] ProfileRange profile_range(const Problem& problem, const Options& options);

struct RunSummary {
  std::size_t samples = 0;
  int steps = 0;
  int static_newton_iterations = 0;
};

/// Runs `problem` with `integrator` (initialised here) and hands every
/// sample to `observer`. Throws InputError for a bad problem or options (and
/// for an explicit integrator on a singular mass matrix, key
/// "simulate.integrator"), NumericalError when the static equilibrium or a
/// step fails (with the time) or a ground force is not finite.
RunSummary simulate(const Problem& problem, Integrator& integrator, const Options& options, Observer& observer);

/// The same, keeping every sample.
[[nodiscard]] SimulationResult simulate(const Problem& problem, Integrator& integrator, const Options& options);

/// What `problem` puts on the contact surface besides its rail profile: the
/// taper of the roughness (Problem::taper_irregularity) and the wheel flats.
[[nodiscard]] ContactSurface contact_surface(const Problem& problem);

/// The state at t = 0 of `system` (made from `problem`) in static
/// equilibrium: the vehicle at rest on a rigid rail, its wheelsets raised by
/// the contact surface (CoupledSystem::surface_height), then vehicle and track solved together under gravity.
struct StaticStart {
  IntegratorState state;
  int newton_iterations = 0;
};
[[nodiscard]] StaticStart start_at_static_equilibrium(const Problem& problem, CoupledSystem& system);

/// Static equilibrium r(q, 0, 0, t) = 0 by damped Newton from `q` (updated in
/// place). Throws NumericalError when it does not converge.
int solve_static_equilibrium(CoupledSystem& system, double t, Eigen::VectorXd& q);

}  // namespace railvib::coupled
