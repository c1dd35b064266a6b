// SPDX-License-Identifier: BSD-3-Clause
// railvib moving-load STUDY --forces ground_forces.csv: the decoupled route
// without track ends (railvib/soil/sleeper_force_passage.hpp,
// docs/moving-load.md): one sleeper's ground force of a `simulate` run,
// applied by the track's invariance to every sleeper of an unbounded track
// on the study's [soil], the same soil flexibility as the coupled model.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

#include <railvib/analysis/receiver_metrics.hpp>
#include <railvib/core/error.hpp>
#include <railvib/io/csv.hpp>
#include <railvib/io/output_dir.hpp>
#include <railvib/io/run_output.hpp>
#include <railvib/soil/ground_forces.hpp>
#include <railvib/soil/sleeper_force_passage.hpp>
#include <railvib/study/moving_load_study.hpp>
#include <railvib/study/study.hpp>

namespace railvib::cli {

int moving_load_from_forces(const Study& study, const propagation::MovingLoadSetup& setup,
                            const std::filesystem::path& forces_file, int sleeper, bool discrete,
                            io::SeriesFormat format, const std::filesystem::path& output) {
  const auto t0 = std::chrono::steady_clock::now();
  if (setup.model.soil.empty())
    throw InputError(SourceLocation{study.file().string(), 0, 0}, "soil", "--forces applies the sleeper force to the [soil]: the study has none");
  const auto& track = study.require_track();
  const soil::GroundForces forces = io::read_ground_forces(forces_file);
  if (forces.sleeper.empty()) throw InputError(SourceLocation{forces_file.string(), 0, 0}, "sleeper_<index>", "no sleeper columns");
  // Default: the central sleeper of the run, the farthest from its ends.
  const int wanted = sleeper >= 0 ? sleeper : forces.sleeper[forces.sleeper.size() / 2];
  const auto it = std::find(forces.sleeper.begin(), forces.sleeper.end(), wanted);
  if (it == forces.sleeper.end())
    throw InputError(SourceLocation{forces_file.string(), 0, 0}, "sleeper_" + std::to_string(wanted), "--sleeper: no such column in the file");
  const auto& f = forces.force_n[static_cast<std::size_t>(it - forces.sleeper.begin())];

  propagation::SleeperForcePassageOptions o;
  o.speed_m_s = setup.options.speed_m_s;
  o.sleeper_spacing_m = track.spacing_m;
  o.receivers_m = setup.options.receivers_m;
  o.f_max_hz = setup.options.f_max_hz;
  o.clearance_m = setup.options.clearance_m;
  o.discrete = discrete;
  o.threads = setup.options.threads;
  const auto r = propagation::sleeper_force_passage(setup.model, f, forces.dt_s(), o);

  io::OutputDir out(output);
  std::vector<double> time(r.time_s.size());
  for (std::size_t i = 0; i < time.size(); ++i) time[i] = r.time_s[i] + forces.time_s.front();
  io::write_ground_velocity(out.file(io::series_file("ground_velocity", format)), time, o.receivers_m, r.ground_velocity_m_s);
  const auto m = analysis::receiver_metrics(o.receivers_m, r.ground_velocity_m_s, r.dt_s, false);
  for (std::size_t j = 0; j < o.receivers_m.size(); ++j)
    std::cout << "  receiver " << o.receivers_m[j] << " m: PPV " << m.ppv_m_s[j] * 1e3 << " mm/s, KB_Fmax " << m.kb_fmax[j] << "\n";
  analysis::write_receiver_metrics(out.file("metrics.csv"), o.receivers_m, m.ppv_m_s, m.kb_fmax);
  out.commit();
  std::cout << "moving-load: sleeper " << wanted << " of " << forces_file.string() << " on every sleeper ("
            << (discrete ? "discrete" : "smeared") << ", " << o.speed_m_s * 3.6 << " km/h), " << r.frequencies_evaluated
            << " frequencies, in " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
            << " s -> " << out.target().string() << "\n";
  return 0;
}

}  // namespace railvib::cli
