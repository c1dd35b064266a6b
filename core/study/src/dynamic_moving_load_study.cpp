// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/study/dynamic_moving_load_study.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <railvib/core/checks.hpp>
#include <railvib/coupled/observer.hpp>
#include <railvib/study/document.hpp>
#include <railvib/study/simulation.hpp>

namespace railvib::propagation {

namespace {

// The contact forces and wheel positions of every sample, and where the
// flexible track is.
class ContactRecorder final : public coupled::Observer {
 public:
  double flexible_begin_x = 0, flexible_end_x = 0;
  std::vector<double> time_s;
  std::vector<std::vector<double>> force_n, wheel_x_m;  // [sample][wheelset]

  void begin(const coupled::CoupledSystem& system, std::size_t samples) override {
    flexible_begin_x = system.track().flexible_begin_x();
    flexible_end_x = system.track().flexible_end_x();
    time_s.reserve(samples);
    force_n.reserve(samples);
    wheel_x_m.reserve(samples);
  }
  void sample(const coupled::Sample& s) override {
    time_s.push_back(s.time_s);
    force_n.emplace_back(s.contact_force_n.begin(), s.contact_force_n.end());
    wheel_x_m.emplace_back(s.wheel_x_m.begin(), s.wheel_x_m.end());
  }
};

}  // namespace

SimulatedAxleLoads simulated_axle_loads(const Study& study, const MovingLoadSetup& setup) {
  const study::Table root = study.document->root();
  const auto dynamic_at = root.locate("moving_load.dynamic");
  if (!study.vehicle)
    throw InputError(dynamic_at, "moving_load.dynamic",
                     "dynamic loads are the contact forces of the study's simulation: it needs a [vehicle]");
  if (!study.irregularity)
    throw InputError(dynamic_at, "moving_load.dynamic",
                     "dynamic loads need an [irregularity] (on a smooth rail the simulation's dynamic forces are the "
                     "finite track's sleeper passing and ends, which the smeared infinite track does not have)");
  if (study.moving_load && !study.moving_load->axles_file.empty())
    throw InputError(root.locate("moving_load.axles"), "moving_load.axles",
                     "cannot be given with dynamic = true: the moving loads are the [vehicle]'s wheelsets");
  const double v = setup.options.speed_m_s, v_vehicle = study.vehicle->speed_m_s;
  if (std::abs(v - v_vehicle) > 1e-9 * v_vehicle)
    throw InputError(root.locate("moving_load.speed_kmh"), "moving_load.speed_kmh",
                     "with dynamic = true the passage runs at the simulation's speed, the [vehicle]'s " +
                         checks::show(v_vehicle * 3.6) + " km/h (got " + checks::show(v * 3.6) + " km/h)");
  const track::TrackConfig& tc = study.require_track();
  const WavenumberGrid grid = dynamic_wavenumber_grid(setup.model, setup.axles, setup.options);

  ContactRecorder rec;
  (void)study::simulate(study, rec);
  SimulatedAxleLoads out;
  out.samples = rec.time_s.size();
  const std::size_t na = setup.axles.size();
  if (out.samples < 2 || rec.force_n.front().size() != na)
    throw InputError(dynamic_at, "moving_load.dynamic",
                     "the simulation gave " + std::to_string(rec.force_n.empty() ? 0 : rec.force_n.front().size()) +
                         " wheelsets and " + std::to_string(out.samples) + " samples for " + std::to_string(na) + " axles");

  const double x_c = (rec.flexible_begin_x + rec.flexible_end_x) / 2;
  out.stretch_half_m = (rec.flexible_end_x - rec.flexible_begin_x) / 2 - (tc.transition_sleepers + 1) * tc.spacing_m;
  if (!(out.stretch_half_m > 2 * tc.spacing_m))
    throw InputError(root.locate("track.sleepers"), "track.sleepers",
                     "the flexible track is too short for dynamic loads: past its transition zones (" +
                         std::to_string(tc.transition_sleepers) + " sleepers at each end) and one bay, " +
                         checks::show(2 * out.stretch_half_m) + " m of it remain");
  const double S = out.stretch_half_m;
  double length = 0;
  for (const auto& a : setup.axles) length = std::max(length, -a.position_m);
  if (grid.clearance_m < S)
    throw InputError(root.locate("moving_load.clearance"), "moving_load.clearance",
                     "must be at least the half-length of the stretch the dynamic loads act over, " + checks::show(S) +
                         " m (got " + checks::show(grid.clearance_m) + " m)");
  if (grid.window_m < length + grid.clearance_m + S)
    throw InputError(root.locate("moving_load.window"), "moving_load.window",
                     "must hold the train, the clearance and the dynamic stretch's half-length, " +
                         checks::show(length + grid.clearance_m + S) + " m (got " + checks::show(grid.window_m) + " m)");
  out.taper_m = std::min(10.0, S / 2);
  auto taper = [&](double s) {
    const double a = std::abs(s), flat = S - out.taper_m;
    if (a <= flat) return 1.0;
    if (a >= S) return 0.0;
    return 0.5 * (1 + std::cos(std::numbers::pi * (a - flat) / out.taper_m));
  };
  double sum = 0, sum_sq = 0;
  std::size_t n_sq = 0;
  for (std::size_t a = 0; a < na; ++a) {
    const std::string wheelset = "wheelset " + std::to_string(a);
    const double s_first = rec.wheel_x_m.front()[a] - x_c, s_last = rec.wheel_x_m.back()[a] - x_c;
    if (s_first > -S)
      throw InputError(root.locate("simulation.start_x"), "simulation.start_x",
                       "the simulation starts with " + wheelset + " " + checks::show(s_first + S) +
                           " m inside the stretch the dynamic loads act over (the flexible track's middle " +
                           checks::show(2 * S) + " m): start before it (the default start does)");
    if (s_last < S)
      throw InputError(root.locate("simulation.duration"), "simulation.duration",
                       "the contact forces end before " + wheelset + " has crossed the stretch the dynamic loads act "
                       "over (the flexible track's middle " + checks::show(2 * S) + " m; " + checks::show(S - s_last) +
                           " m short): run longer (the default duration does)");
    AxleLoadHistory h;
    bool started = false;
    for (std::size_t i = 0; i < out.samples; ++i) {
      const double s = rec.wheel_x_m[i][a] - x_c;
      if (std::abs(s) > S) {
        if (started) break;
        continue;
      }
      if (!started) {
        // Passage time: the axle at s = ξ_a − c + v t.
        h.t0_s = (s - setup.axles[a].position_m + grid.clearance_m) / v;
        h.dt_s = rec.time_s[i + 1] - rec.time_s[i];
        started = true;
      }
      const double d = rec.force_n[i][a] - setup.axles[a].load_n;
      h.force_n.push_back(d * taper(s));
      sum += d;
      sum_sq += d * d;
      ++n_sq;
    }
    out.histories.push_back(std::move(h));
  }
  if (n_sq > 0) {
    out.mean_dynamic_n = sum / static_cast<double>(n_sq);
    out.rms_dynamic_n = std::sqrt(sum_sq / static_cast<double>(n_sq));
  }
  return out;
}

}  // namespace railvib::propagation
