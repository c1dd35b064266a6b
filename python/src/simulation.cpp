// SPDX-License-Identifier: BSD-3-Clause
// railvib.simulate(): the coupled run of a study (coupled::simulate(study,
// observer), the function behind `railvib simulate`), recorded into
// contiguous row-major storage that SimulationResult exposes as numpy views
// (no copy); railvib.free_field(): the velocities at the [soil] receivers,
// from a run or from a ground-force file; railvib.read_series(): a time
// series file of the CLI (CSV or .npz, io/run_output.hpp) as numpy arrays.
//
// Ctrl-C: the run holds no GIL; every kSignalCheckSamples output samples the
// recorder takes the GIL and asks Python for pending signals. A
// KeyboardInterrupt stops the run there (the observer throws, which
// simulate() allows) and is raised in the caller.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <sstream>

#include <railvib/campaign/study_run.hpp>
#include <railvib/io/run_output.hpp>
#include <railvib/soil/free_field.hpp>
#include <railvib/study/study.hpp>

#include "bindings.hpp"
#include "numpy_views.hpp"
#include "study.hpp"

namespace railvib::python {

namespace {

constexpr std::size_t kSignalCheckSamples = 16;

/// A whole run: time (n_t), and n_t × n rows for the per-sleeper and
/// per-wheelset quantities, sized in begin() so recording allocates nothing.
class RunStorage final : public coupled::Observer {
 public:
  void begin(const coupled::CoupledSystem& system, std::size_t samples) override {
    sleepers_ = static_cast<std::size_t>(system.track().sleepers());
    wheelsets_ = static_cast<std::size_t>(system.wheelsets());
    time_.assign(samples, 0.0);
    ground_.assign(samples * sleepers_, 0.0);
    contact_.assign(samples * wheelsets_, 0.0);
    wheel_x_.assign(samples * wheelsets_, 0.0);
    samples_ = 0;
  }
  void sample(const coupled::Sample& s) override {
    if (samples_ == time_.size()) grow();
    time_[samples_] = s.time_s;
    std::copy(s.ground_force_n.begin(), s.ground_force_n.end(), ground_.begin() + static_cast<std::ptrdiff_t>(samples_ * sleepers_));
    std::copy(s.contact_force_n.begin(), s.contact_force_n.end(), contact_.begin() + static_cast<std::ptrdiff_t>(samples_ * wheelsets_));
    std::copy(s.wheel_x_m.begin(), s.wheel_x_m.end(), wheel_x_.begin() + static_cast<std::ptrdiff_t>(samples_ * wheelsets_));
    ++samples_;
    if (samples_ % kSignalCheckSamples == 0) {
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) throw PythonSignal{};
    }
  }
  /// Drops the storage beyond the samples received.
  void finish() {
    time_.resize(samples_);
    ground_.resize(samples_ * sleepers_);
    contact_.resize(samples_ * wheelsets_);
    wheel_x_.resize(samples_ * wheelsets_);
  }

  [[nodiscard]] std::size_t samples() const noexcept { return samples_; }
  [[nodiscard]] std::size_t sleepers() const noexcept { return sleepers_; }
  [[nodiscard]] std::size_t wheelsets() const noexcept { return wheelsets_; }
  [[nodiscard]] const std::vector<double>& time() const noexcept { return time_; }
  [[nodiscard]] const std::vector<double>& ground() const noexcept { return ground_; }
  [[nodiscard]] const std::vector<double>& contact() const noexcept { return contact_; }
  [[nodiscard]] const std::vector<double>& wheel_x() const noexcept { return wheel_x_; }

 private:
  void grow() {  // more samples than announced
    time_.resize(samples_ + 1);
    ground_.resize((samples_ + 1) * sleepers_);
    contact_.resize((samples_ + 1) * wheelsets_);
    wheel_x_.resize((samples_ + 1) * wheelsets_);
  }
  std::size_t sleepers_ = 0, wheelsets_ = 0, samples_ = 0;
  std::vector<double> time_, ground_, contact_, wheel_x_;
};

struct SimulationResult {
  RunStorage run;
  coupled::RunSummary summary;
  double speed_m_s = 0;
  double dt_s = 0;
  std::string title;
};

SimulationResult simulate(const PyStudy& py_study) {
  const auto study = py_study.get();
  SimulationResult r;
  r.title = study->title;
  r.summary = without_gil([&] { return study::simulate(*study, r.run); });
  r.run.finish();
  r.speed_m_s = study->require_vehicle().speed_m_s;
  r.dt_s = study->require_simulation().options.dt_s;
  return r;
}

soil::GroundForces ground_forces(const SimulationResult& r) {
  soil::GroundForces f;
  const RunStorage& run = r.run;
  f.time_s = run.time();
  f.force_n.assign(run.sleepers(), std::vector<double>(run.samples()));
  for (std::size_t s = 0; s < run.sleepers(); ++s) {
    f.sleeper.push_back(static_cast<int>(s));
    for (std::size_t k = 0; k < run.samples(); ++k) f.force_n[s][k] = run.ground()[k * run.sleepers() + s];
  }
  return f;
}

struct FreeFieldResult {
  py::array time_s, receivers_m, velocity_m_s;
  std::size_t n_fft = 0, coarse_frequencies = 0;
  double coarse_df_hz = 0;
};

// `forces` is called without the GIL.
template <class Forces>
FreeFieldResult free_field_of(const PyStudy& py_study, Forces&& forces_of, double f_max_hz, double impulse_s, int threads,
                              bool cache, std::optional<std::filesystem::path> cache_dir) {
  const auto study = py_study.get();
  propagation::FreeFieldOptions options;
  options.f_max_hz = f_max_hz;
  options.impulse_s = impulse_s;
  options.threads = threads;
  struct Out {
    propagation::FreeFieldResult r;
    std::vector<double> receivers;
  };
  Out o = without_gil([&] {
    const int sleepers = study->require_track().sleepers;
    const propagation::Site site = study::site_of(*study);
    const soil::GroundForces forces = forces_of();
    for (int s : forces.sleeper) {
      if (s >= sleepers) throw InputError("sleeper_" + std::to_string(s), "beyond the track's sleepers (" + std::to_string(sleepers) + ")");
    }
    // The CLI's cache (railvib study): the same folder, file names and keys.
    const std::filesystem::path dir = cache ? cache_dir.value_or(campaign::default_cache_dir()) : std::filesystem::path{};
    if (dir.empty()) return Out{propagation::free_field_velocity(forces, site, options), site.receivers_m};
    const propagation::FreeFieldModel model(site, forces.sleeper, forces.time_s.size(), forces.dt_s(), options, dir);
    return Out{model.velocity(forces), site.receivers_m};
  });
  const std::size_t n_r = o.r.velocity_m_s.size(), n_t = o.r.time_s.size();
  std::vector<double> v(n_r * n_t);
  for (std::size_t j = 0; j < n_r; ++j) std::copy(o.r.velocity_m_s[j].begin(), o.r.velocity_m_s[j].end(), v.begin() + static_cast<std::ptrdiff_t>(j * n_t));
  FreeFieldResult out;
  out.time_s = owning_array(std::move(o.r.time_s));
  out.receivers_m = owning_array(std::move(o.receivers));
  out.velocity_m_s = owning_array(std::move(v), {static_cast<py::ssize_t>(n_r), static_cast<py::ssize_t>(n_t)});
  out.n_fft = o.r.n_fft;
  out.coarse_frequencies = o.r.coarse_frequencies;
  out.coarse_df_hz = o.r.coarse_df_hz;
  return out;
}

FreeFieldResult free_field(const PyStudy& study, const SimulationResult& run, double f_max_hz, double impulse_s, int threads,
                           bool cache, std::optional<std::filesystem::path> cache_dir) {
  return free_field_of(study, [&] { return ground_forces(run); }, f_max_hz, impulse_s, threads, cache, std::move(cache_dir));
}

FreeFieldResult free_field_file(const PyStudy& study, const std::filesystem::path& forces, double f_max_hz, double impulse_s,
                                int threads, bool cache, std::optional<std::filesystem::path> cache_dir) {
  return free_field_of(study, [&] { return io::read_ground_forces(forces); }, f_max_hz, impulse_s, threads, cache, std::move(cache_dir));
}

py::dict read_series(const std::filesystem::path& file) {
  io::CsvTable t = without_gil([&] { return io::read_table(file); });
  py::dict out;
  for (std::size_t c = 0; c < t.names.size(); ++c) out[py::str(t.names[c])] = owning_array(std::move(t.columns[c]));
  return out;
}

py::array rows(const py::object& self, const std::vector<double>& data, std::size_t cols) {
  const auto n = static_cast<py::ssize_t>(cols);
  return view(data.data(), n == 0 ? 0 : static_cast<py::ssize_t>(data.size()) / n, n, self);
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<SimulationResult>(m, "SimulationResult",
                               "A coupled run. The arrays are read-only numpy views of the result's own storage "
                               "(no copies); they keep the result alive.")
      .def_property_readonly("time_s", [](const py::object& self) {
            const auto& r = self.cast<const SimulationResult&>();
            return view(r.run.time().data(), static_cast<py::ssize_t>(r.run.samples()), self);
          }, "float64 (n_t,), s: output sample times, 0 first")
      .def_property_readonly("ground_forces", [](const py::object& self) {
            const auto& r = self.cast<const SimulationResult&>();
            return rows(self, r.run.ground(), r.run.sleepers());
          }, "float64 (n_t, n_sleepers), N, positive downward (on the soil); column s = sleeper s along +x")
      .def_property_readonly("contact_forces", [](const py::object& self) {
            const auto& r = self.cast<const SimulationResult&>();
            return rows(self, r.run.contact(), r.run.wheelsets());
          }, "float64 (n_t, n_wheelsets), N: wheel/rail contact force per wheelset, leading first")
      .def_property_readonly("wheel_x_m", [](const py::object& self) {
            const auto& r = self.cast<const SimulationResult&>();
            return rows(self, r.run.wheel_x(), r.run.wheelsets());
          }, "float64 (n_t, n_wheelsets), m: wheelset positions along +x, leading first")
      .def_property_readonly("steps", [](const SimulationResult& r) { return r.summary.steps; }, "integrator steps")
      .def_property_readonly("static_newton_iterations", [](const SimulationResult& r) { return r.summary.static_newton_iterations; })
      .def_property_readonly("speed_m_s", [](const SimulationResult& r) { return r.speed_m_s; })
      .def_property_readonly("dt_s", [](const SimulationResult& r) { return r.dt_s; }, "integration step, s")
      .def("__repr__", [](const SimulationResult& r) {
        std::ostringstream o;
        o << "<railvib.SimulationResult " << r.run.samples() << " samples";
        if (r.run.samples() > 1) o << " (" << r.run.time().front() << " to " << r.run.time().back() << " s)";
        o << ", " << r.run.sleepers() << " sleepers, " << r.run.wheelsets() << " wheelsets, " << r.summary.steps
          << " steps>";
        return o.str();
      });
  m.def("simulate", &simulate, py::arg("study"),
        "Coupled vehicle/track simulation: static equilibrium under gravity, then time\n"
        "integration with the [simulation] integrator plugin, the vehicle of [vehicle]\n"
        "riding at speed_kmh over the [track] on its [foundation] and the rail profile of\n"
        "[irregularity], as `railvib simulate` (the same numbers as its ground_forces.csv\n"
        "and contact_forces.csv). Returns a SimulationResult: time_s (n_t,), ground_forces\n"
        "(n_t, n_sleepers; N, positive downward), contact_forces and wheel_x_m (n_t,\n"
        "n_wheelsets; N and m, leading first). The GIL is released; Ctrl-C stops the run\n"
        "(KeyboardInterrupt).");

  py::class_<FreeFieldResult>(m, "FreeFieldResult", "Vertical ground velocity at the [soil] receivers.")
      .def_readonly("time_s", &FreeFieldResult::time_s, "float64 (n_t,), s")
      .def_readonly("receivers_m", &FreeFieldResult::receivers_m, "float64 (n_receivers,), m from the track centre line")
      .def_readonly("velocity_m_s", &FreeFieldResult::velocity_m_s, "float64 (n_receivers, n_t), m/s, upward")
      .def_readonly("n_fft", &FreeFieldResult::n_fft)
      .def_readonly("coarse_frequencies", &FreeFieldResult::coarse_frequencies)
      .def_readonly("coarse_df_hz", &FreeFieldResult::coarse_df_hz)
      .def("__repr__", [](const FreeFieldResult& r) {
        return "<railvib.FreeFieldResult " + std::to_string(r.receivers_m.size()) + " receivers, " +
               std::to_string(r.time_s.size()) + " samples, FFT " + std::to_string(r.n_fft) + ">";
      });
  m.def("free_field", &free_field, py::arg("study"), py::arg("result"), py::arg("f_max_hz") = 250.0,
        py::arg("impulse_s") = 2.0, py::arg("threads") = 0, py::arg("cache") = false, py::arg("cache_dir") = py::none(),
        "Vertical ground velocity at the [soil] receivers (m from the track centre line,\n"
        "abreast of the central sleeper) from the run's per-sleeper ground forces: FFT, soil\n"
        "transfer functions from every sleeper footprint ([track.sleeper] length, width), sum,\n"
        "inverse FFT; as `railvib freefield --forces` (f_max_hz: --f-max, impulse_s:\n"
        "--impulse-duration, threads: --threads). GIL released. cache=True keeps the soil\n"
        "transfer functions in the cache `railvib study` uses (cache_dir, else RAILVIB_CACHE_DIR,\n"
        "$XDG_CACHE_HOME/railvib or ~/.cache/railvib) and reads them back when every input\n"
        "matches: the same bits as without it.");
  m.def("free_field", &free_field_file, py::arg("study"), py::arg("result"), py::arg("f_max_hz") = 250.0,
        py::arg("impulse_s") = 2.0, py::arg("threads") = 0, py::arg("cache") = false, py::arg("cache_dir") = py::none(),
        "The same from a ground-force file instead of a run: `result` a path to the ground_forces.csv\n"
        "or ground_forces.npz of `railvib simulate` (time_s, sleeper_<index>; N, positive downward),\n"
        "read as `railvib freefield --forces` reads it.");
  m.def("read_series", &read_series, py::arg("file"),
        "A time series file of the railvib commands (ground_forces, contact_forces, ground_velocity,\n"
        "...), CSV or .npz by its extension: a dict column name -> float64 array (n_t,), in the\n"
        "file's column order, names with their units (time_s, sleeper_3, receiver_9m). The .npz\n"
        "holds the CSV's doubles bit for bit; numpy.load reads it as well (docs/outputs.md).");
}

}  // namespace railvib::python
