// SPDX-License-Identifier: BSD-3-Clause
// A research code linking railvib: the paper's main case in C++, without a
// study file. The Thalys HST (model C, preset) at 300 km/h over the
// Mévergnies track on the CLM foundation of Table 3, on a rail of FRA class 6;
// the ground forces are propagated through the Table 3 soil (2.5 % damping
// assumed) to a receiver 9 m from the track, where PPV and KB_Fmax are printed.
// dt = 2e-4 s (the paper's study files use the same) keeps the run to seconds.
#include <cstdio>

#include <railvib/railvib.hpp>

int main() try {
  namespace rv = railvib;
  rv::track::TrackConfig track;  // the defaults are Table 3's track
  track.sleeper_length_m = 2.6;
  track.sleeper_width_m = 0.3;
  const rv::foundations::ClmParameters clm{
      .mass_kg = 460, .k_n_m = 40e6, .c_ns_m = 426e3, .k_coupling_n_m = 63e6, .c_coupling_ns_m = -73e3};
  const rv::PluginLoader plugins;  // the built-in plugins next to the installed library

  rv::coupled::Problem problem;
  problem.track = std::make_shared<const rv::track::TrackModel>(track, plugins.make_foundation(clm));
  problem.vehicle = std::make_shared<const rv::vehicle::VehicleModel>(
      rv::vehicle::build_vehicle_model(rv::vehicle::thalys_composition(), rv::vehicle::ModelKind::C, {.speed_m_s = 300 / 3.6}));
  problem.hertz_constant_n_m1_5 = 1e11;
  const rv::coupled::Options options{.dt_s = 2e-4, .output_dt_s = 1e-3};
  const rv::coupled::ProfileRange range = rv::coupled::profile_range(problem, options);  // the wheels' travel ± 1 m
  const rv::irregularity::IrregularityConfig fra{.kind = rv::irregularity::IrregularityConfig::Kind::fra, .fra_class = 6};
  problem.profile = rv::irregularity::make_rail_profile(fra, range.x_begin_m, range.x_end_m);

  const auto newmark = plugins.make_integrator(rv::integrators::Newmark{});
  const rv::coupled::SimulationResult run = rv::coupled::simulate(problem, *newmark, options);

  const rv::propagation::Site site{{{2.7, 129e6, 0.3, 1600, 0.025}, {3.9, 227e6, 0.3, 2000, 0.025}, {0, 659e6, 0.3, 2000, 0.025}},
                                   {track.sleeper_length_m, track.sleeper_width_m},
                                   track.spacing_m,
                                   problem.track->central_sleeper(),
                                   {9.0}};
  const auto field = rv::propagation::free_field_velocity(rv::coupled::to_ground_forces(run), site);
  const auto m = rv::analysis::vibration_metrics(field.velocity_m_s[0], options.output_dt_s, 1e3);
  std::printf("%d steps, %zu samples; at 9 m: PPV %.3f mm/s, KB_Fmax %.3f\n", run.steps, run.time_s.size(), m.ppv * 1e3, m.kb_fmax);
  return 0;
} catch (const railvib::Error& e) {
  std::fprintf(stderr, "error: %s\n", e.what());
  return 1;
}
