#include <railvib/study/simulation.hpp>

#include <cmath>
#include <sstream>

#include <railvib/irregularity/irregularity_config.hpp>
#include <railvib/study/study.hpp>
#include <railvib/vehicle/rigid_track.hpp>

namespace railvib::coupled {

SimulationResult simulate(const Study& study) {
  const auto& tc = study.require_track();
  const auto foundation = study.require_foundation();
  const auto& vc = study.require_vehicle();
  const SimulationConfig& sc = study.require_simulation();
  std::string why;
  if (!foundation->supports_time_domain(&why)) {
    throw InputError(study.foundation->where, "foundation.model",
                     "'" + study.foundation->model + "' cannot be used in a time simulation: " + why);
  }
  if (!(vc.speed_m_s > 0)) throw InputError(vc.where, "vehicle.speed_kmh", "a simulation needs a speed > 0");
  if (!(vc.hertz_constant_n_m1_5 > 0)) throw InputError(vc.where, "vehicle.hertz_constant", "a simulation needs a Hertz constant > 0");

  const auto track = std::make_shared<const track::TrackModel>(tc, foundation);
  vehicle::VehicleModelOptions opt;
  opt.speed_m_s = vc.speed_m_s;
  const auto vehicle = std::make_shared<const vehicle::VehicleModel>(build_vehicle_model(vc.composition, vc.model, opt));
  opt.rigid_rail_hertz_n_m1_5 = vc.hertz_constant_n_m1_5;
  const vehicle::VehicleModel on_rigid_rail = build_vehicle_model(vc.composition, vc.model, opt);

  const double lead = vehicle->wheelsets.front().x_m, last = vehicle->wheelsets.back().x_m;
  const double train_length = lead - last;
  const double start_x = sc.start_x_m.value_or(track->flexible_begin_x() - 10.0);
  const double duration =
      sc.duration_s.value_or((track->flexible_end_x() + 10.0 - (start_x - train_length)) / vc.speed_m_s);

  // Rail profile over everything the wheels roll on.
  irregularity::RailProfile profile;
  if (study.irregularity) {
    profile = irregularity::make_rail_profile(*study.irregularity, start_x - train_length - 1.0,
                                              start_x + vc.speed_m_s * duration + 1.0);
  }
  CoupledSystem system(vehicle, track, std::move(profile), vc.hertz_constant_n_m1_5, vc.speed_m_s, start_x);

  const auto integrator = study.plugin_loader().make_integrator(sc.integrator, sc.integrator_parameters);
  Eigen::VectorXd probe = Eigen::VectorXd::Zero(system.size()), probe_qdd(system.size());
  if (integrator->is_explicit() && !system.acceleration(0.0, probe, probe, probe_qdd)) {
    throw InputError(sc.where_integrator, "simulation.integrator",
                     "'" + sc.integrator + "' is explicit but the mass matrix is singular (massless foundation DOFs): use newmark or hht");
  }

  // Static equilibrium: start from the vehicle at rest on a rigid rail and
  // the track under its own weight, then solve the coupled statics.
  IntegratorState state;
  state.t = 0;
  state.q = Eigen::VectorXd::Zero(system.size());
  state.q.head(system.vehicle_dofs()) = vehicle::static_equilibrium(on_rigid_rail).q;
  // Follow the rail profile with the wheelsets so that every wheel starts in
  // contact (the primary suspensions take up the difference).
  for (int w = 0; w < system.wheelsets(); ++w)
    state.q[vehicle->wheelsets[static_cast<std::size_t>(w)].dof] += system.profile().height(system.wheel_x(w, 0.0));
  SimulationResult result;
  result.static_newton_iterations = solve_static_equilibrium(system, 0.0, state.q);
  state.qd = Eigen::VectorXd::Zero(system.size());
  state.qdd = Eigen::VectorXd::Zero(system.size());
  integrator->initialize(system, state, sc.dt_s);
  result.speed_m_s = vc.speed_m_s;

  const auto samples = static_cast<long>(std::floor(duration / sc.output_dt_s + 1e-9));
  std::vector<double> gf, cf(static_cast<std::size_t>(system.wheelsets()));
  auto record = [&] {
    system.ground_forces(state.q, state.qd, gf);
    for (int w = 0; w < system.wheelsets(); ++w) cf[static_cast<std::size_t>(w)] = system.contact_force(w, state.t, state.q);
    for (double v : gf)
      if (!std::isfinite(v)) {
        std::ostringstream m;
        m << "non-finite ground force at t = " << state.t << " s";
        throw NumericalError(m.str());
      }
    result.time_s.push_back(state.t);
    result.ground_force_n.push_back(gf);
    result.contact_force_n.push_back(cf);
  };
  record();
  for (long k = 1; k <= samples; ++k) {
    const double t_target = static_cast<double>(k) * sc.output_dt_s;
    while (state.t < t_target - 1e-9 * sc.dt_s) {
      if (!integrator->step(system, state, t_target, why)) {
        std::ostringstream m;
        m << "simulation stopped at t = " << state.t << " s: " << why;
        throw NumericalError(m.str());
      }
      ++result.steps;
    }
    state.t = t_target;  // remove round-off drift of the sum of steps
    record();
  }
  return result;
}

}  // namespace railvib::coupled
