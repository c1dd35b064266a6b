// SPDX-License-Identifier: BSD-3-Clause
// railvib receptance STUDY -o DIR: direct and cross track receptance.
#include <cmath>
#include <iostream>
#include <sstream>

#include <railvib/io/run_output.hpp>
#include <railvib/io/csv.hpp>
#include <railvib/io/gnuplot.hpp>
#include <railvib/io/output_dir.hpp>
#include <railvib/study/study.hpp>
#include <railvib/track/receptance.hpp>

#include "cli.hpp"

namespace railvib::cli {

namespace {

std::string plot_script(const std::string& title) {
  std::ostringstream gp;
  gp << "# Track receptance (DESIGN section 3): magnitude in dB re 1 m/N and phase.\n"
     << io::png_terminal(900, 800, 10)
     << "set output 'receptance.png'\n"
        "set datafile separator ','\n"
        "set multiplot layout 2,1 title " << io::gnuplot_quote(title) << "\n"
        "set grid\nset key top right\n"
        "set ylabel 'receptance [dB re 1 m/N]'\n"
        "plot 'receptance.csv' skip 1 using 1:(20*log10(sqrt($2**2+$3**2))) with lines lw 2 title 'direct', \\\n"
        "     '' skip 1 using 1:(20*log10(sqrt($4**2+$5**2))) with lines lw 2 dt 2 title 'cross'\n"
        "set xlabel 'frequency [Hz]'\nset ylabel 'phase [deg]'\nset yrange [-180:180]\nset ytics 45\n"
        "plot 'receptance.csv' skip 1 using 1:(180/pi*atan2($3,$2)) with lines lw 2 title 'direct', \\\n"
        "     '' skip 1 using 1:(180/pi*atan2($5,$4)) with lines lw 2 dt 2 title 'cross'\n"
        "unset multiplot\n";
  return gp.str();
}

}  // namespace

int run_receptance(int argc, char** argv) {
  StudyCommand cmd("receptance-out");
  int threads = 0;
  bool plot = true;
  cmd.options.add_options()
    ("threads", po::value<int>(&threads)->default_value(0), "worker threads (0: all cores when it pays)")
    ("no-plot", po::bool_switch()->notifier([&](bool v) { plot = !v; }), "skip the PNG plot");
  if (!cmd.parse(argc, argv, "railvib receptance STUDY [-o DIR] [--set key=value]...",
                 "Direct and cross receptance of the track (force on the rail above the central\n"
                 "sleeper; cross: displacement above the next sleeper), f_min..f_max of [receptance].\n"
                 "Writes receptance.csv (m/N, complex, e^{+i w t}) and receptance.png.")) {
    return 0;
  }
  const Study study = cmd.load();
  const track::TrackModel model(study.require_track(), study.require_foundation());
  const auto f = study.require_receptance().frequencies_hz();
  const track::Receptance r = track::track_receptance(model, f, threads);

  io::OutputDir out(cmd.args.output);
  io::write_receptance(out.file("receptance.csv"), f, r);
  if (plot) cli::plot(out, "receptance", "receptance", plot_script(study.title + " - " + study.foundation->model + " foundation"));
  out.commit();
  std::cout << "receptance: " << f.size() << " frequencies, " << model.dofs() << " track DOFs -> "
            << out.target().string() << "\n";
  return 0;
}

}  // namespace railvib::cli
