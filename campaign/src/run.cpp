#include <railvib/campaign/run.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <atomic>
#include <mutex>

#include <railvib/analysis/vibration_metrics.hpp>
#include <railvib/campaign/case_files.hpp>
#include <railvib/campaign/spectral_peak.hpp>
#include <railvib/core/parallel.hpp>
#include <railvib/io/csv.hpp>
#include <railvib/track/track_model.hpp>

namespace railvib::campaign {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The free-field files of `railvib freefield`.
void write_free_field(const fs::path& dir, const CaseResult& c) {
  write_ground_velocity(dir / "ground_velocity.csv", c.time_s, c.receivers_m, c.velocity_m_s);
  write_receiver_metrics(dir / "metrics.csv", c.receivers_m, c.ppv_m_s, c.kb_fmax);
  if (c.has_fits) write_attenuation(dir / "attenuation.csv", c.ppv_fit, c.kb_fit);
}

// The ground-force reductions of a run.
void reduce_forces(const coupled::SimulationResult& r, const track::TrackConfig& tc, CaseResult& c) {
  const std::size_t n = r.time_s.size(), S = static_cast<std::size_t>(tc.sleepers);
  c.time_s = r.time_s;
  c.dt_s = n > 1 ? r.time_s[1] - r.time_s[0] : 0.0;
  c.central_sleeper = tc.sleepers / 2;
  std::tie(c.nominal_first, c.nominal_last) = nominal_sleepers(tc);
  c.central_force_n.resize(n);
  c.sleeper_peak_n.assign(S, -HUGE_VAL);
  std::size_t k_peak = 0;
  for (std::size_t k = 0; k < n; ++k) {
    c.central_force_n[k] = r.ground_force_n[k][static_cast<std::size_t>(c.central_sleeper)];
    if (c.central_force_n[k] > c.central_force_n[k_peak]) k_peak = k;
    for (std::size_t s = 0; s < S; ++s) c.sleeper_peak_n[s] = std::max(c.sleeper_peak_n[s], r.ground_force_n[k][s]);
  }
  c.central_peak_n = c.central_force_n[k_peak];
  c.distribution_n = r.ground_force_n[k_peak];
  c.nominal_peak_n = -HUGE_VAL;
  for (int s = c.nominal_first; s <= c.nominal_last; ++s) c.nominal_peak_n = std::max(c.nominal_peak_n, c.sleeper_peak_n[static_cast<std::size_t>(s)]);
}

// Spectral peaks of the central ground force near f_c and f_a, and the
// suppression of the first odd multiple of f_a/2.
void spectral_lines(CaseResult& c) {
  const auto& g = c.train;
  if (!(g.bogie_pitch_m > 0 && g.wheelbase_m > 0 && g.speed_m_s > 0)) return;
  const auto s = padded_spectrum(c.central_force_n, c.dt_s);
  const double fc = g.carriage_hz(), fa = g.axle_hz();
  c.carriage_peak_hz = peak_in_band(s, 0.5 * fc, 1.5 * fc).frequency_hz;
  c.axle_peak_hz = peak_in_band(s, fa - 0.5 * fc, fa + 0.5 * fc).frequency_hz;
  const double top = peak_in_band(s, 0.5 * fc, 0.5 * fa - 0.5 * fc).amplitude;
  c.suppression = top > 0 ? amplitude_at(s, 0.5 * fa) / top : 0.0;
}

std::string site_key(const propagation::Site& s, std::size_t sleepers, std::size_t samples, double dt) {
  std::string k;
  auto add = [&](double v) { k += io::format_number(v) + ","; };
  for (const auto& l : s.layers) {
    add(l.thickness_m), add(l.E_pa), add(l.nu), add(l.rho_kg_m3), add(l.damping);
  }
  k += "|";
  add(s.footprint.length_m), add(s.footprint.width_m), add(s.spacing_m), add(s.central_sleeper);
  for (double r : s.receivers_m) add(r);
  add(static_cast<double>(sleepers)), add(static_cast<double>(samples)), add(dt);
  return k;
}

class StageClock {
 public:
  StageClock(CampaignResult& r, const RunOptions& o, std::string name)
      : r_(r), o_(o), name_(std::move(name)), t0_(Clock::now()) {
    report(0);
  }
  ~StageClock() {
    report(1);
    r_.stages.push_back({name_, seconds_since(t0_)});
  }
  void report(double fraction) {
    if (!o_.progress) return;
    std::lock_guard lock(m_);
    o_.progress(name_, fraction);
  }

 private:
  CampaignResult& r_;
  const RunOptions& o_;
  std::string name_;
  Clock::time_point t0_;
  std::mutex m_;
};

}  // namespace

std::pair<int, int> nominal_sleepers(const track::TrackConfig& t) {
  const int first = 2 * t.transition_sleepers, last = t.sleepers - 1 - 2 * t.transition_sleepers;
  if (last - first + 1 < 3) return {0, t.sleepers - 1};
  return {first, last};
}

CampaignResult run_plan(const Plan& plan, const fs::path& folder, const RunOptions& options) {
  CampaignResult out;
  const std::size_t C = plan.cases.size(), P = plan.points.size();
  out.cases.resize(C);
  const int workers = worker_count(options.threads, C);
  for (const auto& c : plan.cases) fs::create_directories(folder / c.folder);

  // 1. Receptance of each configuration at each sweep point (the first
  // case's study), and the references of Fig. 9 on the reference track.
  {
    StageClock clock(out, options, "receptance");
    out.receptance.resize(plan.configurations.size() * P);
    std::vector<const Case*> first(out.receptance.size(), nullptr);
    for (const auto& c : plan.cases)
      if (!first[c.configuration * P + c.point]) first[c.configuration * P + c.point] = &c;
    struct Job {
      const Study* study;
      std::shared_ptr<const Foundation> foundation;
      ConfigurationReceptance* result;
      fs::path file;  ///< empty: not written
    };
    std::vector<Job> jobs;
    for (std::size_t i = 0; i < first.size(); ++i) {
      jobs.push_back({first[i]->study.get(), first[i]->study->require_foundation(), &out.receptance[i],
                      folder / plan.point_folder(first[i]->configuration, first[i]->point) / "receptance.csv"});
    }
    const Study& ref = *first[plan.reference * P]->study;
    if (ref.soil && ref.track && ref.track->sleeper_length_m > 0 && ref.track->sleeper_width_m > 0) {
      out.reference_receptance.reserve(2);
      auto add = [&](const char* model, const char* label) {
        Parameters params("foundation", {});
        out.reference_receptance.push_back({{}, {}, label});
        jobs.push_back({&ref, ref.plugin_loader().make_foundation(model, params, ref.plugin_context()), &out.reference_receptance.back(), {}});
      };
      if (plan.fitted_reference) add("impedance-fitted", "CLM fitted to the soil (impedance-fitted, 1-100 Hz)");
      if (plan.soil_reference) add("layered-soil", "soil-coupled reference (layered-soil)");
    }
    std::atomic<std::size_t> done = 0;
    // Longest first: the soil-coupled reference, if any, is the last job.
    parallel_for(jobs.size(), worker_count(options.threads, jobs.size()), Schedule::interleaved, [&](std::size_t n, int) {
      const Job& j = jobs[jobs.size() - 1 - n];
      const track::TrackModel model(j.study->require_track(), j.foundation);
      auto& r = *j.result;
      r.frequency_hz = (j.study->receptance ? *j.study->receptance : ReceptanceConfig{}).frequencies_hz();
      r.receptance = track::track_receptance(model, r.frequency_hz, 1);
      if (!j.file.empty()) write_receptance(j.file, r.frequency_hz, r.receptance);
      clock.report(static_cast<double>(++done) / static_cast<double>(jobs.size()));
    });
  }

  // 2. Simulations; the ground forces are kept for the free field.
  std::vector<soil::GroundForces> forces(C);
  {
    StageClock clock(out, options, "simulation");
    std::vector<double> fraction(C, 0.0);
    std::mutex m;
    auto advance = [&](std::size_t i, double f) {
      double total = 0;
      {
        std::lock_guard lock(m);
        fraction[i] = f;
        for (double x : fraction) total += x;
      }
      clock.report(total / static_cast<double>(C));
    };
    parallel_for(C, workers, Schedule::interleaved, [&](std::size_t i, int) {
      const Case& k = plan.cases[i];
      Study st = *k.study;
      (void)st.require_simulation();
      auto& sim = *st.simulation;
      sim.options.progress = [&, i, last = std::size_t{0}](std::size_t done, std::size_t total) mutable {
        if (done - last >= total / 50 || done == total) advance(i, static_cast<double>(done) / static_cast<double>(total)), last = done;
      };
      const auto t0 = Clock::now();
      const coupled::SimulationResult r = coupled::simulate(st);
      CaseResult& c = out.cases[i];
      c.simulate_s = seconds_since(t0);
      const auto& tc = st.require_track();
      reduce_forces(r, tc, c);
      const auto& vc = st.require_vehicle();
      c.train = train_geometry(vc.composition, vc.speed_m_s);
      spectral_lines(c);
      const fs::path dir = folder / k.folder;
      if (k.sample.smooth || k.folder == plan.point_folder(k.configuration, k.point)) {
        write_time_table(dir / "ground_forces.csv", "sleeper_", r.time_s, r.ground_force_n);
      } else {
        // Further samples keep the central sleeper only (160 columns per sample add up).
        io::CsvWriter csv(dir / "central_force.csv", {"time_s", "sleeper_" + std::to_string(c.central_sleeper)});
        for (std::size_t s = 0; s < c.time_s.size(); ++s) csv.row({c.time_s[s], c.central_force_n[s]});
        csv.close();
      }
      write_time_table(dir / "contact_forces.csv", "wheelset_", r.time_s, r.contact_force_n);
      forces[i] = coupled::to_ground_forces(r);
    });
  }

  // 3. Free field: one set of soil transfer functions per distinct site and record shape.
  {
    StageClock clock(out, options, "free field");
    std::map<std::string, std::shared_ptr<const propagation::FreeFieldModel>> models;
    std::vector<std::shared_ptr<const propagation::FreeFieldModel>> model_of(C);
    for (std::size_t i = 0; i < C; ++i) {
      const Study& st = *plan.cases[i].study;
      if (!st.soil || st.soil->receivers_m.empty()) continue;
      const auto& tc = st.require_track();
      const soil::Footprint fp = st.free_field_footprint();  // checked when planned
      propagation::Site site{st.soil->layers, fp, tc.spacing_m, tc.sleepers / 2, st.soil->receivers_m};
      const std::string key = site_key(site, forces[i].sleeper.size(), forces[i].time_s.size(), forces[i].dt_s());
      auto& m = models[key];
      if (!m) {
        const auto& f = forces[i];
        m = options.cache_dir.empty()
                ? std::make_shared<const propagation::FreeFieldModel>(site, f.sleeper, f.time_s.size(), f.dt_s(), options.free_field)
                : std::make_shared<const propagation::FreeFieldModel>(site, f.sleeper, f.time_s.size(), f.dt_s(), options.free_field,
                                                                      options.cache_dir);
        out.free_field_cached += m->from_cache() ? 1 : 0;
      }
      model_of[i] = m;
    }
    out.free_field_models = models.size();
    clock.report(0.5);
    std::size_t done = 0;
    std::mutex m;
    parallel_for(C, workers, Schedule::interleaved, [&](std::size_t i, int) {
      if (!model_of[i]) return;
      const auto t0 = Clock::now();
      const auto r = model_of[i]->velocity(forces[i], 1);
      CaseResult& c = out.cases[i];
      c.receivers_m = model_of[i]->site().receivers_m;
      c.velocity_m_s = r.velocity_m_s;
      for (const auto& v : c.velocity_m_s) {
        const auto vm = analysis::vibration_metrics(v, c.dt_s, 1e3);
        c.ppv_m_s.push_back(vm.ppv);
        c.kb_fmax.push_back(vm.kb_fmax);
      }
      if (c.receivers_m.size() >= 3) {
        try {
          c.ppv_fit = analysis::fit_power_law(c.receivers_m, c.ppv_m_s);
          c.kb_fit = analysis::fit_power_law(c.receivers_m, c.kb_fmax);
          c.has_fits = true;
        } catch (const InputError&) {
          c.has_fits = false;  // e.g. a silent receiver: no fit, reported as missing
        }
      }
      const auto s = padded_spectrum(c.velocity_m_s.front(), c.dt_s);
      c.velocity_peak_hz = peak_in_band(s, 2.0, std::min(100.0, 0.45 / c.dt_s)).frequency_hz;
      write_free_field(folder / plan.cases[i].folder, c);
      c.free_field_s = seconds_since(t0);
      std::vector<double>().swap(forces[i].time_s);
      std::vector<std::vector<double>>().swap(forces[i].force_n);
      std::lock_guard lock(m);
      clock.report(0.5 + 0.5 * static_cast<double>(++done) / static_cast<double>(C));
    });
  }
  return out;
}

}  // namespace railvib::campaign
