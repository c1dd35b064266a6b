// SPDX-License-Identifier: BSD-3-Clause
// railvib moving-load STUDY -o DIR [--speeds-kmh LO:HI:N]: the 2.5-D model
// of the infinite track on the layered soil (or a Winkler bed) under the
// train's moving axle loads (railvib/soil/moving_load.hpp,
// docs/moving-load.md): rail displacement, ground velocity at the [soil]
// receivers and their metrics; or the peaks against speed (critical speed).
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <railvib/analysis/receiver_metrics.hpp>
#include <railvib/io/run_output.hpp>
#include <railvib/io/csv.hpp>
#include <railvib/io/gnuplot.hpp>
#include <railvib/io/output_dir.hpp>
#include <railvib/study/dynamic_moving_load_study.hpp>
#include <railvib/study/moving_load_study.hpp>
#include <railvib/study/study.hpp>

#include "cli.hpp"

namespace railvib::cli {

namespace {

// LO:HI:N km/h, N ≥ 2 speeds evenly spaced (N = 1: LO only).
std::vector<double> parse_speeds(const std::string& text) {
  std::istringstream in(text);
  double lo = 0, hi = 0;
  long n = 0;
  char c1 = 0, c2 = 0;
  if (!(in >> lo >> c1 >> hi >> c2 >> n) || c1 != ':' || c2 != ':' || !in.eof() || n < 1 || n > 1000)
    throw po::error("--speeds-kmh takes LO:HI:N (km/h, 1 <= N <= 1000), got '" + text + "'");
  std::vector<double> v;
  // Weighted ends, so that round speeds print round (300:650:3 gives 475).
  for (long i = 0; i < n; ++i)
    v.push_back(n == 1 ? lo : (lo * static_cast<double>(n - 1 - i) + hi * static_cast<double>(i)) / static_cast<double>(n - 1));
  return v;
}

std::string critical_speed_script(const std::vector<double>& receivers, double rayleigh_kmh) {
  std::ostringstream s;
  s << "set terminal pngcairo size 900,600\nset output 'critical_speed.png'\nset datafile separator ','\n"
       "set key autotitle columnhead top left\nset xlabel 'speed [km/h]'\nset ylabel 'rail displacement max [mm]'\n"
       "set grid\n";
  if (!receivers.empty()) s << "set y2label 'PPV [mm/s]'\nset y2tics\nset ytics nomirror\n";
  if (rayleigh_kmh > 0)
    s << "set arrow from " << rayleigh_kmh << ", graph 0 to " << rayleigh_kmh << ", graph 1 nohead dt 2 lc rgb 'gray30'\n"
      << "set label 'c_R (top layer) " << std::lround(rayleigh_kmh) << " km/h' at " << rayleigh_kmh
      << ", graph 0.95 offset 0.5,0\n";
  s << "plot 'critical_speed.csv' using 1:($2*1e3) with linespoints lw 2 title 'rail displacement'";
  for (std::size_t j = 0; j < receivers.size(); ++j)
    s << ", '' using 1:($" << j + 3 << "*1e3) axes x1y2 with linespoints title 'PPV " << io::format_number(receivers[j]) << " m'";
  s << "\n";
  return s.str();
}

}  // namespace

// cmd_moving_load_forces.cpp: --forces.
int moving_load_from_forces(const Study& study, const propagation::MovingLoadSetup& setup,
                            const std::filesystem::path& forces_file, int sleeper, bool discrete,
                            io::SeriesFormat format, const std::filesystem::path& output);

int run_moving_load(int argc, char** argv) {
  StudyCommand cmd("moving-load-out");
  std::string speeds_text;
  int threads = 0;
  io::SeriesFormat format = io::SeriesFormat::csv;
  std::filesystem::path forces_file;
  int sleeper = -1;
  bool discrete = false;
  add_format_option(cmd.options, format);
  cmd.options.add_options()
    ("speeds-kmh", po::value<std::string>(&speeds_text), "LO:HI:N: one passage per speed, writes critical_speed.csv and critical_speed.png instead of the time series")
    ("threads", po::value<int>(&threads)->default_value(0), "worker threads over wavenumbers (0: all cores)")
    ("forces", po::value<std::filesystem::path>(&forces_file), "ground_forces.csv (or .npz) of a simulate run: one sleeper's force applied to every sleeper of an unbounded track on the [soil] (decoupled route without track ends); writes ground_velocity and metrics.csv")
    ("sleeper", po::value<int>(&sleeper), "with --forces: the sleeper column to use (default: the central one)")
    ("discrete", po::bool_switch(&discrete), "with --forces: the sleepers at their positions instead of smeared");
  if (!cmd.parse(argc, argv, "railvib moving-load STUDY [-o DIR] [--speeds-kmh LO:HI:N | --forces ground_forces.csv] [--format csv|npz] [--set key=value]...",
                 "The infinite track (rail, pads, sleepers smeared, ballast) on the study's layered [soil]\n"
                 "through a strip the sleeper length wide (or, without [soil], on a Winkler [foundation]),\n"
                 "in the frequency-wavenumber domain, under the train's axle loads moving at constant speed\n"
                 "(up to 1500 km/h). Options in [moving_load] (docs/study-file.md). Writes\n"
                 "rail_displacement.csv (time_s, displacement_m; positive down), ground_velocity.csv\n"
                 "(time_s, receiver_<d>m; m/s, upward) and metrics.csv (receiver_m, ppv_m_s, kb_fmax);\n"
                 "with --format npz, the two time series as .npz (float64 arrays, same columns);\n"
                 "with --speeds-kmh, critical_speed.csv (speed_kmh, rail_displacement_max_m,\n"
                 "ppv_<d>m_m_s...) and critical_speed.png with the top layer's Rayleigh speed marked;\n"
                 "with --forces, the ground velocity of one sleeper's force on every sleeper (no track ends).\n"
                 "With [moving_load] dynamic = true, first runs the study's simulation (as `simulate`)\n"
                 "and applies its wheel-rail contact forces as moving loads of varying amplitude.")) {
    return 0;
  }
  const std::vector<double> speeds = speeds_text.empty() ? std::vector<double>{} : parse_speeds(speeds_text);
  const Study study = cmd.load();
  propagation::MovingLoadSetup setup = propagation::moving_load_setup(study);
  setup.options.threads = threads;
  const auto& receivers = setup.options.receivers_m;
  const auto t0 = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  std::cout << "moving-load: " << setup.axles.size() << " axles from " << setup.axle_source << ", "
            << (setup.model.soil.empty() ? "Winkler bed" : std::to_string(setup.model.soil.size()) + "-layer soil")
            << (setup.rayleigh_speed_m_s > 0 ? ", top-layer Rayleigh speed " + io::format_number(setup.rayleigh_speed_m_s * 3.6) + " km/h" : "")
            << "\n";

  if (!speeds.empty() && setup.dynamic)
    throw po::error("--speeds-kmh takes the quasi-static loads only: [moving_load] dynamic = true runs one passage at the simulation's speed");
  if (!forces_file.empty()) {
    if (!speeds.empty()) throw po::error("--forces and --speeds-kmh exclude each other");
    if (setup.dynamic) throw po::error("--forces applies a given sleeper force: it excludes [moving_load] dynamic = true");
    return moving_load_from_forces(study, setup, forces_file, sleeper, discrete, format, cmd.args.output);
  }
  if (!speeds.empty()) {
    std::vector<double> v;
    for (double s : speeds) {
      if (!(s > 0) || !(s <= 1500)) throw po::error("--speeds-kmh: speeds must be > 0 and at most 1500 km/h");
      v.push_back(s / 3.6);
    }
    const auto curve = propagation::critical_speed_curve(setup.model, setup.axles, setup.options, v);
    io::OutputDir out(cmd.args.output);
    std::vector<std::string> header{"speed_kmh", "rail_displacement_max_m"};
    for (double d : receivers) header.push_back("ppv_" + io::format_number(d) + "m_m_s");
    io::CsvWriter csv(out.file("critical_speed.csv"), header);
    for (std::size_t i = 0; i < curve.size(); ++i) {
      const auto& p = curve[i];
      std::vector<double> row{speeds[i], p.rail_displacement_max_m};  // as asked, not through m/s
      row.insert(row.end(), p.ppv_m_s.begin(), p.ppv_m_s.end());
      csv.row(row);
      std::cout << "  " << speeds[i] << " km/h: rail " << p.rail_displacement_max_m * 1e3 << " mm";
      for (std::size_t j = 0; j < receivers.size(); ++j) std::cout << ", PPV " << receivers[j] << " m " << p.ppv_m_s[j] * 1e3 << " mm/s";
      std::cout << "\n";
    }
    csv.close();
    plot(out, "moving-load", "critical_speed", critical_speed_script(receivers, setup.rayleigh_speed_m_s * 3.6));
    out.commit();
    std::cout << "moving-load: " << curve.size() << " speeds in " << seconds() << " s -> " << out.target().string() << "\n";
    return 0;
  }

  propagation::MovingLoadResponse r;
  if (setup.dynamic) {
    const auto loads = propagation::simulated_axle_loads(study, setup);
    std::cout << "  simulation: " << loads.samples << " samples; dynamic loads over +-" << loads.stretch_half_m
              << " m of the flexible track (taper " << loads.taper_m << " m), mean " << loads.mean_dynamic_n / 1e3 << " kN, rms " << loads.rms_dynamic_n / 1e3
              << " kN, in " << seconds() << " s\n";
    auto d = propagation::dynamic_moving_load_response(setup.model, setup.axles, loads.histories, setup.options,
                                                       setup.dynamic_options);
    std::cout << "  " << d.harmonics << " load harmonics (step " << d.harmonic_step_hz << " Hz), " << d.table_cells
              << " transfers solved (table step " << d.table_step_hz << " Hz)\n";
    r = std::move(d.passage);
  } else {
    r = propagation::moving_load_response(setup.model, setup.axles, setup.options);
  }
  io::OutputDir out(cmd.args.output);
  io::write_table(out.file(io::series_file("rail_displacement", format)), {"time_s", "displacement_m"}, {r.time_s, r.rail_displacement_m});
  double rail_max = 0;
  for (double u : r.rail_displacement_m) rail_max = std::max(rail_max, std::abs(u));
  std::cout << "  " << setup.options.speed_m_s * 3.6 << " km/h: rail displacement max " << rail_max * 1e3 << " mm\n";
  if (!receivers.empty()) {
    io::write_ground_velocity(out.file(io::series_file("ground_velocity", format)), r.time_s, receivers, r.ground_velocity_m_s);
    const auto m = analysis::receiver_metrics(receivers, r.ground_velocity_m_s, r.dt_s, false);
    for (std::size_t j = 0; j < receivers.size(); ++j)
      std::cout << "  receiver " << receivers[j] << " m: PPV " << m.ppv_m_s[j] * 1e3 << " mm/s, KB_Fmax " << m.kb_fmax[j] << "\n";
    analysis::write_receiver_metrics(out.file("metrics.csv"), receivers, m.ppv_m_s, m.kb_fmax);
  }
  out.commit();
  std::cout << "moving-load: " << r.grid.count << " wavenumbers over " << r.grid.window_m << " m (k_max "
            << r.grid.k_max_rad_m() << " rad/m, " << r.wavenumbers_evaluated << " solved), dt " << r.dt_s << " s, in "
            << seconds() << " s -> " << out.target().string() << "\n";
  return 0;
}

}  // namespace railvib::cli
