// SPDX-License-Identifier: BSD-3-Clause
// railvib vehicle STUDY -o DIR: the vehicle of [vehicle] on a rigid, smooth
// track: static wheel loads and the linearised modes (DESIGN §6).
#include <cmath>
#include <iostream>

#include <railvib/io/csv.hpp>
#include <railvib/io/output_dir.hpp>
#include <railvib/study/study.hpp>
#include <railvib/vehicle/rigid_track.hpp>

#include "cli.hpp"

namespace railvib::cli {

int run_vehicle(int argc, char** argv) {
  StudyCommand cmd("vehicle-out");
  if (!cmd.parse(argc, argv, "railvib vehicle STUDY [-o DIR] [--set key=value]...",
                 "The vehicle of [vehicle] (preset or composition, model A or C) resting on a rigid,\n"
                 "smooth rail through the Hertz contact of each wheelset (2 K_Hz d^1.5).\n"
                 "Writes static_loads.csv (wheelset,x_m,load_n: index 0 = leading wheelset, x at\n"
                 "t = 0 in the composition's frame, load on the rail in N, positive downward) and\n"
                 "modes.csv (mode,frequency_hz,damping_ratio: the vehicle linearised about that\n"
                 "equilibrium, contact linearised; f = |s|/2pi, zeta = -Re s/|s| per eigenvalue pair).\n"
                 "Keys of [vehicle]: docs/vehicle.md.")) {
    return 0;
  }
  const Study study = cmd.load();
  const vehicle::VehicleConfig& cfg = study.require_vehicle();
  vehicle::VehicleModelOptions opt;
  opt.speed_m_s = cfg.speed_m_s;
  opt.rigid_rail_hertz_n_m1_5 = cfg.hertz_constant_n_m1_5;
  const vehicle::VehicleModel vm = vehicle::build_vehicle_model(cfg.composition, cfg.model, opt);
  const vehicle::StaticEquilibrium eq = vehicle::static_equilibrium(vm);
  const std::vector<vehicle::Mode> modes = vehicle::modes(vehicle::linearise(vm, eq.q));

  io::OutputDir out(cmd.args.output);
  io::CsvWriter loads(out.file("static_loads.csv"), {"wheelset", "x_m", "load_n"});
  double total = 0;
  for (std::size_t i = 0; i < vm.wheelsets.size(); ++i) {
    loads.row({static_cast<double>(i), vm.wheelsets[i].x_m, eq.wheel_load_n[i]});
    total += eq.wheel_load_n[i];
  }
  loads.close();
  io::CsvWriter csv(out.file("modes.csv"), {"mode", "frequency_hz", "damping_ratio"});
  for (std::size_t i = 0; i < modes.size(); ++i) {
    if (!std::isfinite(modes[i].frequency_hz)) throw NumericalError("a vehicle mode is not finite");
    csv.row({static_cast<double>(i), modes[i].frequency_hz, modes[i].damping_ratio});
  }
  csv.close();
  out.commit();
  std::cout << "vehicle: " << cfg.composition.name << " model " << (cfg.model == vehicle::ModelKind::A ? "A" : "C") << ", "
            << vm.mb.dofs() << " DOF, " << vm.wheelsets.size() << " wheelsets, weight " << vm.total_mass_kg * vehicle::kGravity_m_s2
            << " N, wheel loads " << total << " N, " << modes.size() << " modes (" << modes.front().frequency_hz << " to "
            << modes.back().frequency_hz << " Hz) -> " << out.target().string() << "\n";
  return 0;
}

}  // namespace railvib::cli
