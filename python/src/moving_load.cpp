// SPDX-License-Identifier: BSD-3-Clause
// railvib.moving_load(): the `railvib moving-load` command as a library call
// (propagation/moving_load_study.hpp, docs/moving-load.md): one passage of
// the study's axles over the 2.5-D track–soil model, or, with speeds, the
// peaks against speed (critical_speed.csv). GIL released while it runs.
#include <pybind11/stl.h>

#include <optional>

#include <railvib/study/dynamic_moving_load_study.hpp>
#include <railvib/study/moving_load_study.hpp>

#include "bindings.hpp"
#include "numpy_views.hpp"
#include "study.hpp"

namespace railvib::python {

namespace {

py::dict moving_load(const PyStudy& py_study, const std::optional<std::vector<double>>& speeds_kmh, int threads) {
  const auto study = py_study.get();
  auto setup = without_gil([&] { return propagation::moving_load_setup(*study); });
  setup.options.threads = threads;
  const std::vector<double> receivers = setup.options.receivers_m;
  const auto n_r = static_cast<py::ssize_t>(receivers.size());
  py::dict d;
  d["receivers_m"] = owning_array(std::vector<double>(receivers));
  d["rayleigh_speed_m_s"] = setup.rayleigh_speed_m_s;
  d["axles"] = setup.axles.size();
  if (speeds_kmh && setup.dynamic)
    throw InputError("moving_load.dynamic", "speeds_kmh takes the quasi-static loads only: dynamic = true runs one passage at the simulation's speed");
  if (speeds_kmh) {
    std::vector<double> v;
    for (double s : *speeds_kmh) v.push_back(s / 3.6);  // the library refuses speeds <= 0 or above 1500 km/h
    const auto curve = without_gil([&] { return propagation::critical_speed_curve(setup.model, setup.axles, setup.options, v); });
    std::vector<double> speed, rail, ppv;
    for (const auto& p : curve) {
      speed.push_back(p.speed_m_s * 3.6);
      rail.push_back(p.rail_displacement_max_m);
      ppv.insert(ppv.end(), p.ppv_m_s.begin(), p.ppv_m_s.end());
    }
    d["speed_kmh"] = owning_array(std::move(speed));
    d["rail_displacement_max_m"] = owning_array(std::move(rail));
    d["ppv_m_s"] = owning_array(std::move(ppv), {static_cast<py::ssize_t>(curve.size()), n_r});
    return d;
  }
  // [moving_load] dynamic = true: the study's simulated contact forces as moving loads, as the command does.
  auto r = without_gil([&] {
    if (!setup.dynamic) return propagation::moving_load_response(setup.model, setup.axles, setup.options);
    const auto loads = propagation::simulated_axle_loads(*study, setup);
    return propagation::dynamic_moving_load_response(setup.model, setup.axles, loads.histories, setup.options,
                                                     setup.dynamic_options).passage;
  });
  const auto n_t = static_cast<py::ssize_t>(r.time_s.size());
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(n_r * n_t));
  for (const auto& s : r.ground_velocity_m_s) v.insert(v.end(), s.begin(), s.end());
  d["speed_kmh"] = setup.options.speed_m_s * 3.6;
  d["time_s"] = owning_array(std::move(r.time_s));
  d["rail_displacement_m"] = owning_array(std::move(r.rail_displacement_m));
  d["ground_velocity_m_s"] = owning_array(std::move(v), {n_r, n_t});
  d["dt_s"] = r.dt_s;
  d["wavenumbers"] = r.grid.count;
  d["window_m"] = r.grid.window_m;
  return d;
}

}  // namespace

void bind_moving_load(py::module_& m) {
  m.def("moving_load", &moving_load, py::arg("study"), py::arg("speeds_kmh") = py::none(), py::arg("threads") = 0,
        "The `railvib moving-load` command (docs/moving-load.md): the infinite track on the study's layered [soil] "
        "(or a Winkler [foundation]) in the frequency-wavenumber domain under the train's axle loads moving at "
        "constant speed. Without speeds_kmh, one passage at the study's speed: {time_s (n_t), rail_displacement_m "
        "(n_t, positive down), ground_velocity_m_s (n_receivers, n_t; upward), receivers_m, speed_kmh, dt_s, "
        "wavenumbers, window_m, rayleigh_speed_m_s, axles}. With speeds_kmh (each > 0 and <= 1500), one passage per "
        "speed: {speed_kmh (n_s), rail_displacement_max_m (n_s), ppv_m_s (n_s, n_receivers), receivers_m, "
        "rayleigh_speed_m_s, axles}, the columns of critical_speed.csv. `threads` <= 0: all cores (the results do "
        "not depend on it). GIL released.");
}

}  // namespace railvib::python
