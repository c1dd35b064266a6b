// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/coupled/simulation.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/KLUSupport>

#include <railvib/core/checks.hpp>
#include <railvib/vehicle/rigid_track.hpp>
#include <railvib/vehicle/vehicle_config.hpp>

namespace railvib::coupled {

void Problem::validate() const {
  if (!track) throw InputError("Problem.track", "missing: a simulation needs a track");
  std::string why;
  if (!track->foundation().supports_time_domain(&why)) {
    throw InputError("Problem.track.foundation", "cannot be used in a time simulation: " + why);
  }
  if (!vehicle) throw InputError("Problem.vehicle", "missing: a simulation needs a vehicle");
  if (vehicle->wheelsets.empty()) throw InputError("Problem.vehicle", "a vehicle without wheelsets has no contact with the track");
  if (vehicle->rigid_rail_hertz_n_m1_5 > 0) {
    throw InputError("Problem.vehicle", "built on a rigid rail (VehicleModelOptions::rigid_rail_hertz_n_m1_5): the track is its rail here");
  }
  if (!(vehicle->speed_m_s > 0) || !std::isfinite(vehicle->speed_m_s)) {
    throw InputError("Problem.vehicle.speed_m_s", "a simulation needs a speed > 0 (build the vehicle with VehicleModelOptions::speed_m_s)");
  }
  if (vehicle->speed_m_s > vehicle::kMaxSpeed_m_s) {
    std::ostringstream m;
    m << "speed " << vehicle->speed_m_s * 3.6 << " km/h is outside the physical range 0-600 km/h (rail speed record: 574.8 km/h)";
    throw InputError("Problem.vehicle.speed_m_s", m.str());
  }
  if (!(hertz_constant_n_m1_5 > 0) || !std::isfinite(hertz_constant_n_m1_5)) {
    throw InputError("Problem.hertz_constant_n_m1_5", "a simulation needs a Hertz constant > 0");
  }
  for (std::size_t i = 0; i < wheel_flats.size(); ++i) {
    const std::string field = "Problem.wheel_flats[" + std::to_string(i) + "]";
    wheel_flats[i].validate(field);
    if (wheel_flats[i].wheelset >= static_cast<int>(vehicle->wheelsets.size())) {
      throw InputError(field + ".wheelset", "no such wheelset: the vehicle has " + std::to_string(vehicle->wheelsets.size()) +
                                                " (0 to " + std::to_string(vehicle->wheelsets.size() - 1) + ")");
    }
  }
}

irregularity::ProfileTaper irregularity_taper(const track::TrackModel& track) {
  const int n = track.sleepers(), nt = std::min(track.config().transition_sleepers, (n - 1) / 2);
  irregularity::ProfileTaper t;
  t.rise_begin_m = track.flexible_begin_x();
  t.rise_end_m = track.sleeper_x(nt);
  t.fall_begin_m = track.sleeper_x(n - 1 - nt);
  t.fall_end_m = track.flexible_end_x();
  return t;
}

ContactSurface contact_surface(const Problem& problem) {
  ContactSurface s;
  if (problem.taper_irregularity) s.taper = irregularity_taper(*problem.track);
  s.wheel_flats = problem.wheel_flats;
  return s;
}

void Options::validate() const {
  checks::positive("Options.dt_s", dt_s);
  checks::positive("Options.output_dt_s", output_dt_s);
  const double ratio = output_dt_s / dt_s;
  if (ratio < 1 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6 * ratio) {
    throw InputError("Options.output_dt_s", "must be a whole multiple of dt (so that fixed-step schemes keep one step size)");
  }
  if (start_x_m) checks::finite("Options.start_x_m", *start_x_m);
  if (duration_s) checks::positive("Options.duration_s", *duration_s);
  checks::positive("Options.max_steps", max_steps);
  checks::positive("Options.max_output_mb", max_output_mb);
}

void Options::validate(const Problem& problem) const {
  validate();
  const Passage p = passage(problem, *this);
  if (!(p.duration_s > 0)) {
    throw InputError("Options.start_x_m", "the whole train has left the flexible track before t = 0: nothing to simulate");
  }
  const double v = problem.speed_m_s();
  const double element_m = problem.track->element_length();
  if (v * dt_s > element_m) {
    std::ostringstream m;
    m << "the wheels move " << v * dt_s << " m per step, more than one rail element (" << element_m
      << " m): the moving load would skip elements; at " << v * 3.6 << " km/h dt must be at most " << element_m / v << " s";
    throw InputError("Options.dt_s", m.str());
  }
  // Wheelset w covers [start + o_w, start + o_w + v·T], o_w ≤ 0 its offset behind the leading one.
  const auto& ws = problem.vehicle->wheelsets;
  const double lo = problem.track->flexible_begin_x(), hi = problem.track->flexible_end_x();
  bool on_track = false;
  for (const auto& w : ws) {
    const double a = p.start_x_m + (w.x_m - ws.front().x_m);
    on_track = on_track || (a + v * p.duration_s >= lo && a <= hi);
  }
  if (!on_track && !allow_rigid_rail_only) {
    std::ostringstream m;
    m << "no wheel reaches the flexible track [" << lo << ", " << hi << "] m: the wheels roll over [" << p.x_begin_m << ", "
      << p.x_end_m << "] m only, on the rigid rail (leave start_x and duration unset for a whole passage)";
    throw InputError(start_x_m ? "Options.start_x_m" : "Options.duration_s", m.str());
  }
  const double steps = p.duration_s / dt_s;
  if (steps > max_steps) {
    std::ostringstream m;
    m << "the run needs " << steps << " time steps (" << p.duration_s << " s at dt = " << dt_s << " s); at most " << max_steps
      << " (raise max_steps to allow it)";
    throw InputError("Options.duration_s", m.str());
  }
  const double per_sample = 8.0 * (1.0 + problem.track->sleepers() + 2.0 * static_cast<double>(ws.size()));
  const double mb = static_cast<double>(p.samples) * per_sample / 1048576.0;
  if (mb > max_output_mb) {
    std::ostringstream m;
    m << "the run would store " << p.samples << " samples (" << mb << " MB in memory, about 3 times that as CSV); at most "
      << max_output_mb << " MB (raise output_dt, or max_output_mb to allow it)";
    throw InputError("Options.output_dt_s", m.str());
  }
}

Passage passage(const Problem& problem, const Options& o) {
  const auto& ws = problem.vehicle->wheelsets;
  const double v = problem.speed_m_s();
  const double train_length = ws.front().x_m - ws.back().x_m;
  Passage p;
  p.start_x_m = o.start_x_m.value_or(problem.track->flexible_begin_x() - 10.0);
  p.duration_s = o.duration_s.value_or((problem.track->flexible_end_x() + 10.0 - (p.start_x_m - train_length)) / v);
  // Clamped so that an absurd duration converts without overflow; validate() refuses it.
  p.samples = static_cast<std::size_t>(std::clamp(std::floor(p.duration_s / o.output_dt_s + 1e-9), 0.0, 1e18)) + 1;
  p.x_begin_m = p.start_x_m - train_length;
  p.x_end_m = p.start_x_m + v * p.duration_s;
  return p;
}

ProfileRange profile_range(const Problem& problem, const Options& options) {
  const Passage p = passage(problem, options);
  return {p.x_begin_m - 1.0, p.x_end_m + 1.0};
}

int solve_static_equilibrium(CoupledSystem& system, double t, Eigen::VectorXd& q) {
  const int n = system.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd r(n), trial(n), r_trial(n);
  SparseMatrix K, C, M;
  Eigen::KLU<SparseMatrix> lu;
  bool analysed = false;
  system.residual(t, q, zero, zero, r);
  const double scale = std::max(1.0, r.lpNorm<Eigen::Infinity>());
  for (int it = 1; it <= 60; ++it) {
    system.jacobians(t, q, zero, zero, K, C, M);
    K.makeCompressed();
    if (!analysed) {
      lu.analyzePattern(K);
      analysed = true;
    }
    lu.factorize(K);
    if (lu.info() != Eigen::Success) throw NumericalError("static equilibrium: singular stiffness (a wheelset without contact?)");
    const Eigen::VectorXd step = lu.solve(-r);
    // Backtracking on the residual norm: the Hertz law has no stiffness at
    // zero penetration, so a full step may lift a wheel off.
    double lambda = 1.0;
    for (int k = 0; k < 30; ++k, lambda *= 0.5) {
      trial = q + lambda * step;
      system.residual(t, trial, zero, zero, r_trial);
      if (r_trial.norm() < r.norm() || k == 29) break;
    }
    q = trial;
    r = r_trial;
    if (r.lpNorm<Eigen::Infinity>() <= 1e-9 * scale && (lambda * step).lpNorm<Eigen::Infinity>() <= 1e-13) return it;
  }
  throw NumericalError(
      "static equilibrium of vehicle and track did not converge in 60 Newton iterations (check the stiffness "
      "values: a contact or suspension far softer or stiffer than the rest, or a wheel load the track cannot carry)");
}

StaticStart start_at_static_equilibrium(const Problem& problem, CoupledSystem& system) {
  // Start from the vehicle at rest on a rigid rail and the track unloaded,
  // then solve the coupled statics.
  StaticStart start;
  IntegratorState& state = start.state;
  state.t = 0;
  state.q = Eigen::VectorXd::Zero(system.size());
  state.q.head(system.vehicle_dofs()) =
      vehicle::static_equilibrium(vehicle::on_rigid_rail(*problem.vehicle, problem.hertz_constant_n_m1_5)).q;
  // Follow the rail profile with the wheelsets so that every wheel starts in
  // contact (the primary suspensions take up the difference).
  for (int w = 0; w < system.wheelsets(); ++w)
    state.q[system.wheel_dof(w)] += system.surface_height(w, 0.0);
  start.newton_iterations = solve_static_equilibrium(system, 0.0, state.q);
  state.qd = Eigen::VectorXd::Zero(system.size());
  state.qdd = Eigen::VectorXd::Zero(system.size());
  return start;
}

RunSummary simulate(const Problem& problem, Integrator& integrator, const Options& options, Observer& observer) {
  problem.validate();
  options.validate(problem);
  const Passage pass = passage(problem, options);
  CoupledSystem system(problem, pass.start_x_m);
  if (integrator.is_explicit()) {
    Eigen::VectorXd probe = Eigen::VectorXd::Zero(system.size()), probe_qdd(system.size());
    if (!system.acceleration(0.0, probe, probe, probe_qdd)) {
      throw InputError("simulate.integrator",
                       "is explicit but the mass matrix is singular (massless foundation DOFs): use newmark or hht");
    }
  }
  RunSummary summary;
  StaticStart start = start_at_static_equilibrium(problem, system);
  IntegratorState& state = start.state;
  summary.static_newton_iterations = start.newton_iterations;
  integrator.initialize(system, state, options.dt_s);

  observer.begin(system, pass.samples);
  const auto nw = static_cast<std::size_t>(system.wheelsets());
  std::vector<double> gf(static_cast<std::size_t>(system.track().sleepers())), cf(nw), wx(nw);
  auto emit = [&](std::size_t k) {
    system.ground_forces(state.q, state.qd, gf);
    for (std::size_t w = 0; w < nw; ++w) {
      cf[w] = system.contact_force(static_cast<int>(w), state.t, state.q);
      wx[w] = system.wheel_x(static_cast<int>(w), state.t);
    }
    for (std::size_t sl = 0; sl < gf.size(); ++sl)
      if (!std::isfinite(gf[sl])) {
        std::ostringstream m;
        m << "non-finite ground force under sleeper " << sl << " at t = " << state.t
          << " s (reduce dt, and check the track and foundation stiffness values)";
        throw NumericalError(m.str());
      }
    observer.sample(Sample{k, state.t, gf, cf, wx, &state});
    ++summary.samples;
    if (options.progress) options.progress(k + 1, pass.samples);
  };
  emit(0);
  std::string why;
  for (std::size_t k = 1; k < pass.samples; ++k) {
    const double t_target = static_cast<double>(k) * options.output_dt_s;
    while (state.t < t_target - 1e-9 * options.dt_s) {
      if (!integrator.step(system, state, t_target, why)) {
        std::ostringstream m;
        m << "simulation stopped at t = " << state.t << " s: " << why;
        throw NumericalError(m.str());
      }
      ++summary.steps;
    }
    state.t = t_target;  // remove round-off drift of the sum of steps
    emit(k);
  }
  return summary;
}

SimulationResult simulate(const Problem& problem, Integrator& integrator, const Options& options) {
  Recorder recorder;
  const RunSummary s = simulate(problem, integrator, options, recorder);
  SimulationResult r = std::move(recorder.result());
  r.steps = s.steps;
  r.static_newton_iterations = s.static_newton_iterations;
  r.speed_m_s = problem.speed_m_s();
  return r;
}

soil::GroundForces to_ground_forces(const SimulationResult& r) {
  soil::GroundForces f;
  f.time_s = r.time_s;
  const std::size_t n = r.ground_force_n.empty() ? 0 : r.ground_force_n.front().size();
  f.force_n.assign(n, std::vector<double>(r.time_s.size()));
  for (std::size_t s = 0; s < n; ++s) {
    f.sleeper.push_back(static_cast<int>(s));
    for (std::size_t k = 0; k < r.time_s.size(); ++k) f.force_n[s][k] = r.ground_force_n[k][s];
  }
  return f;
}

void Recorder::begin(const CoupledSystem& system, std::size_t samples) {
  result_ = {};
  const auto nw = static_cast<std::size_t>(system.wheelsets());
  result_.time_s.reserve(samples);
  result_.ground_force_n.assign(samples, std::vector<double>(static_cast<std::size_t>(system.track().sleepers())));
  result_.contact_force_n.assign(samples, std::vector<double>(nw));
  result_.wheel_x_m.assign(samples, std::vector<double>(nw));
}

void Recorder::sample(const Sample& s) {
  const std::size_t k = result_.time_s.size();
  if (k >= result_.ground_force_n.size()) {  // more samples than announced: grow
    result_.ground_force_n.emplace_back(s.ground_force_n.size());
    result_.contact_force_n.emplace_back(s.contact_force_n.size());
    result_.wheel_x_m.emplace_back(s.wheel_x_m.size());
  }
  result_.time_s.push_back(s.time_s);
  std::copy(s.ground_force_n.begin(), s.ground_force_n.end(), result_.ground_force_n[k].begin());
  std::copy(s.contact_force_n.begin(), s.contact_force_n.end(), result_.contact_force_n[k].begin());
  std::copy(s.wheel_x_m.begin(), s.wheel_x_m.end(), result_.wheel_x_m[k].begin());
}

}  // namespace railvib::coupled
