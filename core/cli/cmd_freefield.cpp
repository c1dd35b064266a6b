// SPDX-License-Identifier: BSD-3-Clause
// railvib freefield STUDY (--forces ground_forces.csv | --synthetic) -o DIR:
// free-field vertical velocity at the [soil] receivers from per-sleeper
// ground forces (railvib/soil/free_field.hpp), with PPV, KB_Fmax and
// attenuation fits.
#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>
#include <tuple>
#include <utility>

#include <railvib/analysis/receiver_metrics.hpp>
#include <railvib/io/output_dir.hpp>
#include <railvib/io/run_output.hpp>
#include <railvib/soil/abaqus_loads.hpp>
#include <railvib/track/quasi_static_passage.hpp>
#include <railvib/soil/free_field.hpp>
#include <railvib/study/study.hpp>

#include "cli.hpp"

namespace railvib::cli {

int run_freefield(int argc, char** argv) {
  StudyCommand cmd("freefield-out");
  std::filesystem::path forces_file, axles_file;
  bool synthetic = false, abaqus = false, rigid_subgrade = false;
  // The --synthetic passage's settings, unset until given: one given with
  // --forces, where it plays no part, is refused.
  std::optional<double> speed_given, dt_given, duration_given;
  auto into = [](std::optional<double>& o) { return po::value<double>()->notifier([&o](double v) { o = v; }); };
  propagation::FreeFieldOptions ff;
  io::SeriesFormat format = io::SeriesFormat::csv;
  add_format_option(cmd.options, format);
  cmd.options.add_options()
    ("forces", po::value<std::filesystem::path>(&forces_file), "ground_forces.csv or .npz (time_s, sleeper_<index>; N, positive downward)")
    ("synthetic", po::bool_switch(&synthetic), "use a quasi-static moving-load passage (the track's static influence line on its foundation) instead of --forces")
    ("rigid-subgrade", po::bool_switch(&rigid_subgrade), "with --synthetic: the influence line of the track on a rigid subgrade instead of on the study's foundation (docs/soil.md)")
    ("axles", po::value<std::filesystem::path>(&axles_file), "with --synthetic: static_loads.csv of `railvib vehicle` (default: a Thalys-like train)")
    ("speed-kmh", into(speed_given), "with --synthetic: train speed [km/h] (default 300)")
    ("dt", into(dt_given), "with --synthetic: time step [s] (default 1e-3)")
    ("duration", into(duration_given), "with --synthetic: record length [s] (default 0: until the train has left)")
    ("f-max", po::value<double>(&ff.f_max_hz)->default_value(250), "highest frequency [Hz]")
    ("impulse-duration", po::value<double>(&ff.impulse_s)->default_value(2.0), "assumed soil impulse-response length [s] (padding, coarse grid)")
    ("abaqus", po::bool_switch(&abaqus), "also export the forces: ground_forces.csv (.npz with --format npz) and ground_forces_abaqus.inp")
    ("threads", po::value<int>(&ff.threads)->default_value(0), "worker threads (0: all cores)");
  if (!cmd.parse(argc, argv, "railvib freefield STUDY (--forces FILE.csv|FILE.npz | --synthetic) [-o DIR] [--format csv|npz] [--set key=value]...",
                 "Vertical ground velocity at the [soil] receivers (m from the track centre line,\n"
                 "abreast of the central sleeper) from per-sleeper ground forces: FFT, soil transfer\n"
                 "functions from every sleeper footprint ([track.sleeper] length, width), sum, inverse FFT.\n"
                 "Writes ground_velocity.csv (time_s, receiver_<d>m; m/s, upward), metrics.csv\n"
                 "(receiver_m, ppv_m_s, kb_fmax) and attenuation.csv (power-law fits y = A d^-n);\n"
                 "with --format npz, ground_velocity.npz (the same columns as float64 arrays).")) {
    return 0;
  }
  if (synthetic == !forces_file.empty()) throw po::error("give exactly one of --forces FILE and --synthetic");
  // With --forces the ground forces are given: neither the foundation nor the
  // train enters the free field, so these options would be silently ignored.
  if (!synthetic && rigid_subgrade) throw po::error("--rigid-subgrade only applies with --synthetic (with --forces the ground forces are given; the foundation plays no part)");
  if (!synthetic && !axles_file.empty()) throw po::error("--axles only applies with --synthetic (with --forces the ground forces are given; the train plays no part)");
  for (const auto& [name, given] : {std::pair{"--speed-kmh", &speed_given}, std::pair{"--dt", &dt_given}, std::pair{"--duration", &duration_given}}) {
    if (!synthetic && given->has_value())
      throw po::error(std::string(name) + " only applies with --synthetic (with --forces the forces' own time axis is used)");
  }
  const double speed_kmh = speed_given.value_or(300), dt = dt_given.value_or(1e-3), duration = duration_given.value_or(0);
  const Study study = cmd.load();
  const auto& tc = study.require_track();
  const propagation::Site site = study::site_of(study);
  const auto& sc = study.require_soil();

  soil::GroundForces forces;
  if (synthetic) {
    if (!(speed_kmh > 0) || !(dt > 0)) throw po::error("--speed-kmh and --dt must be > 0");
    // The influence line is static: a foundation that only has a dynamic
    // stiffness gives its static limit (track::static_deflections); one with
    // neither has no static answer, and a rigid subgrade in its place changes
    // the result, so it is only taken when asked for (docs/soil.md).
    std::shared_ptr<const Foundation> foundation;
    if (rigid_subgrade) {
      foundation = study.plugin_loader().make_foundation("winkler", Parameters("foundation", {}));
    } else {
      foundation = study.require_foundation();
      std::string why;
      if (!foundation->supports_time_domain(&why) && !foundation->has_dynamic_stiffness()) {
        throw InputError(study.foundation->where, "foundation.model",
                         "\"" + study.foundation->model + "\" has no static stiffness for the quasi-static passage of --synthetic (" + why +
                             "); give --rigid-subgrade to put the track on a rigid subgrade instead, a different answer");
      }
    }
    const track::TrackModel model(tc, foundation);
    const auto axles = axles_file.empty() ? track::thalys_like_axles() : track::read_axles(axles_file);
    const double v = speed_kmh / 3.6;
    double length = 0;
    for (const auto& a : axles) length = std::max(length, -a.x0_m);
    const double lead_in = 10;
    const double T = duration > 0 ? duration : (lead_in + model.flexible_end_x() + length + 10) / v;
    forces = track::synthetic_ground_forces(model, axles, v, dt, T, lead_in);
  } else {
    forces = io::read_ground_forces(forces_file);
  }
  for (int s : forces.sleeper) {
    if (s >= tc.sleepers) throw InputError({forces_file.string(), 1, 1}, "sleeper_" + std::to_string(s), "beyond the track's sleepers");
  }

  const auto t0 = std::chrono::steady_clock::now();
  const auto r = propagation::free_field_velocity(forces, site, ff);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  io::OutputDir out(cmd.args.output);
  io::write_ground_velocity(out.file(io::series_file("ground_velocity", format)), r.time_s, sc.receivers_m, r.velocity_m_s);
  const auto m = analysis::receiver_metrics(sc.receivers_m, r.velocity_m_s, forces.dt_s());
  for (std::size_t j = 0; j < r.velocity_m_s.size(); ++j)
    std::cout << "  receiver " << sc.receivers_m[j] << " m: PPV " << m.ppv_m_s[j] * 1e3 << " mm/s, KB_Fmax " << m.kb_fmax[j] << "\n";
  analysis::write_receiver_metrics(out.file("metrics.csv"), sc.receivers_m, m.ppv_m_s, m.kb_fmax);
  if (sc.receivers_m.size() >= 3) {
    for (const auto& [name, fit, why] : {std::tuple{"ppv_m_s", &m.ppv_fit, &m.ppv_fit_error}, std::tuple{"kb_fmax", &m.kb_fit, &m.kb_fit_error}}) {
      if (*fit) {
        std::cout << "  " << name << " ~ d^-" << (*fit)->n << " (r2 " << (*fit)->r2 << ")\n";
      } else {
        std::cerr << "railvib freefield: warning: no attenuation fit for " << name << ": " << *why << "\n";
      }
    }
    analysis::write_attenuation(out.file("attenuation.csv"), m.ppv_fit, m.kb_fit);
  }
  if (synthetic || abaqus) io::write_ground_forces(forces, out.file(io::series_file("ground_forces", format)));
  if (abaqus) soil::write_abaqus_loads(forces, out.file("ground_forces_abaqus.inp"));
  out.commit();
  std::cout << "freefield: " << forces.sleeper.size() << " sleepers, " << forces.time_s.size() << " samples, "
            << sc.receivers_m.size() << " receivers, FFT " << r.n_fft << ", " << r.coarse_frequencies
            << " soil frequencies (df " << r.coarse_df_hz << " Hz) in " << seconds << " s -> " << out.target().string() << "\n";
  return 0;
}

}  // namespace railvib::cli
