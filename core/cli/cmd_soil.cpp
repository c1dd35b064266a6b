// SPDX-License-Identifier: BSD-3-Clause
// railvib soil STUDY -o DIR: the layered soil's surface Green's function on
// the study's grid (DESIGN §6), and, when the study's foundation is
// "impedance-fitted", the fitted CLM parameters with their fit error.
#include <cmath>
#include <fstream>
#include <iostream>

#include <railvib/io/csv.hpp>
#include <railvib/io/output_dir.hpp>
#include <railvib/soil/clm_fit.hpp>
#include <railvib/study/clm_fit_spec.hpp>
#include <railvib/soil/clm_fit_files.hpp>
#include <railvib/soil/greens.hpp>
#include <railvib/study/study.hpp>

#include "cli.hpp"

namespace railvib::cli {

int run_soil(int argc, char** argv) {
  StudyCommand cmd("soil-out");
  int threads = 0;
  cmd.options.add_options()("threads", po::value<int>(&threads)->default_value(0), "worker threads (0: all cores)");
  if (!cmd.parse(argc, argv, "railvib soil STUDY [-o DIR] [--set key=value]...",
                 "Vertical surface displacement of the [soil] layers per unit vertical point load\n"
                 "(m/N, positive in the direction of the load, e^{+i w t}) at greens_frequencies x\n"
                 "greens_distances. Writes greens.csv: frequency_hz,distance_m,uz_re,uz_im.\n"
                 "With [foundation] model = \"impedance-fitted\" it also writes clm_fit.csv\n"
                 "(parameter,value) and clm_fit.toml (a [foundation] section for the \"clm\" plugin).")) {
    return 0;
  }
  const Study study = cmd.load();
  const auto& soil = study.require_soil();
  if (soil.greens_frequencies_hz.empty()) throw InputError(soil.where, "soil.greens_frequencies", "missing: `railvib soil` needs the frequency grid");
  if (soil.greens_distances_m.empty()) throw InputError(soil.where, "soil.greens_distances", "missing: `railvib soil` needs the distance grid");

  const auto& f = soil.greens_frequencies_hz;
  const auto& r = soil.greens_distances_m;
  const auto u = soil::point_greens_table(soil.layers, f, r, threads);

  io::OutputDir out(cmd.args.output);
  io::CsvWriter csv(out.file("greens.csv"), {"frequency_hz", "distance_m", "uz_re", "uz_im"});
  for (std::size_t i = 0; i < f.size(); ++i) {
    for (std::size_t j = 0; j < r.size(); ++j) {
      const auto v = u[i * r.size() + j];
      if (!std::isfinite(v.real()) || !std::isfinite(v.imag())) {
        throw NumericalError("Green's function is not finite at " + std::to_string(f[i]) + " Hz, " + std::to_string(r[j]) + " m");
      }
      const double row[4] = {f[i], r[j], v.real(), v.imag()};
      csv.row(row, 4);
    }
  }
  csv.close();
  if (f.size() > 0 && f.front() < soil::evaluated_frequency_hz(0.0)) {
    std::cerr << "railvib soil: note: f = 0 is evaluated at " << soil::evaluated_frequency_hz(0.0) << " Hz (quasi-static)\n";
  }

  if (study.foundation && study.foundation->model == "impedance-fitted") {
    // The fit itself, once: the plugin would fit again and keep only the parameters.
    const auto& parameters = study.foundation->parameters;
    const auto spec = study::clm_fit_spec(parameters, study.plugin_context());
    parameters.require_all_used();
    const auto fit = soil::fit_clm(spec);
    soil::write_clm_fit(fit, out.file("clm_fit.csv"), out.file("clm_fit.toml"));
    std::cout << soil::describe(fit);
  }
  out.commit();
  std::cout << "soil: " << soil.layers.size() << " layers, " << f.size() << " frequencies x " << r.size()
            << " distances -> " << out.target().string() << "\n";
  return 0;
}

}  // namespace railvib::cli
