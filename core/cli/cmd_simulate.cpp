// SPDX-License-Identifier: BSD-3-Clause
// railvib simulate STUDY -o DIR: the coupled vehicle/track run.
#include <iostream>
#include <sstream>

#include <railvib/study/study.hpp>
#include <railvib/io/gnuplot.hpp>
#include <railvib/io/output_dir.hpp>
#include <railvib/io/run_output.hpp>

#include "cli.hpp"

namespace railvib::cli {

namespace {

std::string plot_script(const std::string& title, int central_sleeper) {
  std::ostringstream gp;
  const int col = central_sleeper + 2;
  gp << io::png_terminal(1000, 800, 10)
     << "set output 'simulation.png'\nset datafile separator ','\nset grid\n"
        "set multiplot layout 2,1 title " << io::gnuplot_quote(title) << "\n"
        "set ylabel 'ground force [kN] (positive downward)'\n"
        "plot 'ground_forces.csv' skip 1 using 1:($" << col << "/1e3) with lines lw 1.5 title 'sleeper "
     << central_sleeper << " (central)'\n"
        "set xlabel 'time [s]'\nset ylabel 'contact force [kN]'\n"
        "plot 'contact_forces.csv' skip 1 using 1:($2/1e3) with lines lw 1.5 title 'wheelset 0 (leading)'\n"
        "unset multiplot\n";
  return gp.str();
}

}  // namespace

int run_simulate(int argc, char** argv) {
  StudyCommand cmd("simulate-out");
  bool plot = true;
  io::SeriesFormat format = io::SeriesFormat::csv;
  add_format_option(cmd.options, format);
  cmd.options.add_options()("no-plot", po::bool_switch()->notifier([&](bool v) { plot = !v; }), "skip the PNG plot (none with --format npz)");
  if (!cmd.parse(argc, argv, "railvib simulate STUDY [-o DIR] [--format csv|npz] [--set key=value]...",
                 "Coupled vehicle/track simulation: static equilibrium under gravity, then time\n"
                 "integration with the [simulation] integrator plugin, the vehicle of [vehicle]\n"
                 "riding at speed_kmh over the [track] on its [foundation] and the rail profile of\n"
                 "[irregularity]. Writes ground_forces.csv (N, positive downward, one column per\n"
                 "sleeper), contact_forces.csv (N, one column per wheelset, leading first) and\n"
                 "simulation.png; with --format npz, ground_forces.npz and contact_forces.npz (the same\n"
                 "columns as float64 arrays) and no plot.")) {
    return 0;
  }
  const Study study = cmd.load();
  const coupled::SimulationResult r = coupled::simulate(study);

  io::OutputDir out(cmd.args.output);
  io::write_time_table(out.file(io::series_file("ground_forces", format)), "sleeper_", r.time_s, r.ground_force_n);
  io::write_time_table(out.file(io::series_file("contact_forces", format)), "wheelset_", r.time_s, r.contact_force_n);
  // gnuplot reads the CSV files only.
  if (plot && format == io::SeriesFormat::csv) cli::plot(out, "simulate", "simulation", plot_script(study.title, study.require_track().sleepers / 2));
  out.commit();
  std::cout << "simulate: " << r.steps << " steps, " << r.time_s.size() << " samples, static equilibrium in "
            << r.static_newton_iterations << " Newton iterations -> " << out.target().string() << "\n";
  return 0;
}

}  // namespace railvib::cli
