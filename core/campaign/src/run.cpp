// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/campaign/run.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <map>
#include <memory>
#include <atomic>
#include <future>
#include <mutex>
#include <optional>

#include <railvib/analysis/receiver_metrics.hpp>
#include <railvib/campaign/case_files.hpp>
#include <railvib/campaign/case_record.hpp>
#include <railvib/campaign/spectral_peak.hpp>
#include <railvib/core/parallel.hpp>
#include <railvib/io/csv.hpp>
#include <railvib/io/provenance.hpp>
#include <railvib/study/builders.hpp>
#include <railvib/track/track_model.hpp>

namespace railvib::campaign {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The free-field files of `railvib freefield`.
void write_free_field(const fs::path& dir, const CaseResult& c, io::SeriesFormat format) {
  write_ground_velocity(dir / io::series_file("ground_velocity", format), c.time_s, c.receivers_m, c.velocity_m_s);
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
  /// `start` = false: the stage starts at start() (its first report then).
  StageClock(CampaignResult& r, const RunOptions& o, std::string name, bool start = true) : r_(r), o_(o), name_(std::move(name)) {
    if (start) this->start();
  }
  ~StageClock() { finish(); }
  void finish() {
    if (!started_) return;
    report(1);
    r_.stages.push_back({name_, seconds_since(t0_)});
    started_ = false;
  }
  void start() {
    t0_ = Clock::now();
    started_ = true;
    report(0);
  }
  void report(double fraction) {
    if (!o_.progress || !started_) return;
    std::lock_guard lock(m_);
    o_.progress(name_, fraction);
  }

 private:
  CampaignResult& r_;
  const RunOptions& o_;
  std::string name_;
  Clock::time_point t0_;
  std::atomic<bool> started_ = false;
  std::mutex m_;
};

}  // namespace

std::pair<int, int> nominal_sleepers(const track::TrackConfig& t) {
  const int first = 2 * t.transition_sleepers, last = t.sleepers - 1 - 2 * t.transition_sleepers;
  if (last - first + 1 < 3) return {0, t.sleepers - 1};
  return {first, last};
}

bool shows_series(const Plan& plan, std::size_t i) {
  // As report.cpp's shown(): the first case of the configuration at point 0,
  // and the first of each rail (irregular, smooth). A configuration's cases
  // at a point are contiguous, the smooth run last (Plan::cases), so that is
  // the case whose predecessor belongs to another point or rail.
  const Case& k = plan.cases[i];
  if (k.point != 0) return false;
  if (i == 0) return true;
  const Case& before = plan.cases[i - 1];
  return before.configuration != k.configuration || before.point != k.point || before.sample.smooth != k.sample.smooth;
}

namespace {

// Every case in this process, on `threads` workers.
class LocalDistributor final : public CaseDistributor {
 public:
  explicit LocalDistributor(int threads) : threads_(threads) {}
  bool root() const override { return true; }
  int size() const override { return 1; }
  void run(const std::vector<std::size_t>& todo, const std::function<void()>& first,
           const std::function<std::string(std::size_t)>& work,
           const std::function<void(std::size_t, std::string&&)>& gather) override {
    first();
    std::mutex m;
    // Runs differ in cost (vehicle model, foundation, the first of a point
    // builds its models): each worker takes the next one when it is free.
    parallel_for(todo.size(), worker_count(threads_, todo.size()), Schedule::dynamic, [&](std::size_t n, int) {
      std::string record = work(todo[n]);
      std::lock_guard lock(m);
      gather(todo[n], std::move(record));
    });
  }
  void barrier() override {}

 private:
  int threads_;
};

// A value made once, by the first caller that needs it; the others wait for
// it, and an error reaches each of them as its own.
template <class T>
class Once {
 public:
  template <class Make>
  const T& get(Make&& make) {
    std::call_once(flag_, [&] {
      try {
        value_.set_value(make());
      } catch (...) {
        value_.set_exception(std::current_exception());
      }
    });
    return future_.get();
  }
  [[nodiscard]] bool ready() const { return future_.wait_for(std::chrono::seconds(0)) == std::future_status::ready; }

 private:
  std::once_flag flag_;
  std::promise<T> value_;
  std::shared_future<T> future_{value_.get_future().share()};
};

// Slots by key, each made by the first caller that asks for it and shared
// with the later ones. Beyond `keep` slots, the least recently asked-for
// one that `may_drop` allows goes (a caller still using it holds its own
// reference); keep = 0: every slot stays.
template <class Key, class Slot>
class RecentSlots {
 public:
  explicit RecentSlots(std::size_t keep) : keep_(keep) {}
  template <class MayDrop>
  std::shared_ptr<Slot> get(const Key& key, MayDrop&& may_drop) {
    std::lock_guard lock(m_);
    Entry& e = slots_[key];
    if (!e.slot) e.slot = std::make_shared<Slot>();
    e.used = ++clock_;
    std::shared_ptr<Slot> held = e.slot;
    while (keep_ > 0 && slots_.size() > keep_) {
      auto oldest = slots_.end();
      for (auto it = slots_.begin(); it != slots_.end(); ++it)
        if (may_drop(*it->second.slot) && (oldest == slots_.end() || it->second.used < oldest->second.used)) oldest = it;
      if (oldest == slots_.end()) break;
      slots_.erase(oldest);
    }
    return held;
  }
  std::shared_ptr<Slot> get(const Key& key) {
    return get(key, [](const Slot&) { return true; });
  }

 private:
  struct Entry {
    std::shared_ptr<Slot> slot;
    std::uint64_t used = 0;
  };
  std::size_t keep_;
  std::mutex m_;
  std::uint64_t clock_ = 0;
  std::map<Key, Entry> slots_;
};

// Soil transfer functions per site and record shape, built once in this
// process by the first case that needs them (the others wait for it). With
// a cache folder at most `keep` sets stay in memory (the least recently used
// goes; it is read back from the cache if needed again), so that a sweep
// over speeds (a record shape each) does not grow a process; without one,
// every set is kept, since building one again costs seconds.
class FreeFieldModels {
 public:
  FreeFieldModels(const RunOptions& o, std::size_t keep)
      : o_(o), slots_(o.cache_dir.empty() ? 0 : std::max<std::size_t>(keep, 1)) {}
  std::shared_ptr<const propagation::FreeFieldModel> get(const propagation::Site& site, const soil::GroundForces& f, CaseResult& c) {
    // Only a set that is built goes (one being built is waited for).
    const auto slot = slots_.get(site_key(site, f.sleeper.size(), f.time_s.size(), f.dt_s()),
                                 [](const Model& m) { return m.ready(); });
    return slot->get([&] {
      auto model = o_.cache_dir.empty()
                       ? std::make_shared<const propagation::FreeFieldModel>(site, f.sleeper, f.time_s.size(), f.dt_s(), o_.free_field)
                       : std::make_shared<const propagation::FreeFieldModel>(site, f.sleeper, f.time_s.size(), f.dt_s(), o_.free_field,
                                                                             o_.cache_dir);
      c.free_field_built = true;
      c.free_field_from_cache = model->from_cache();
      return model;
    });
  }

 private:
  using Model = Once<std::shared_ptr<const propagation::FreeFieldModel>>;
  const RunOptions& o_;
  RecentSlots<std::string, Model> slots_;
};

// What the cases of one configuration at one sweep point share: its study,
// read once, and the models of its problem (track on its foundation,
// vehicle, contact; study::problem_models_of) and its free-field site, built
// once; a case adds only its rail sample. The models are built by the first
// case that needs them (the others wait for it; an error reaches each case
// as its own). The least recently used point goes when more than `keep` are
// held (a point's cases are handed out together, Plan::run_order).
struct PointModels {
  Study study;
  std::shared_ptr<const coupled::Problem> problem;  ///< without a rail profile
  std::optional<propagation::Site> site;            ///< when the study has [soil] receivers
};

class PointCache {
 public:
  PointCache(const Plan& plan, std::size_t keep) : plan_(plan), held_(std::max<std::size_t>(keep, 1)) {}
  /// The study of a configuration at a point (parsed once while held).
  std::shared_ptr<const Study> study(std::size_t configuration, std::size_t point) {
    return study_of(*slot(configuration, point), configuration, point);
  }
  /// The point models of case `i`'s point.
  std::shared_ptr<const PointModels> models(std::size_t i) {
    const std::size_t ci = plan_.cases[i].configuration, pi = plan_.cases[i].point;
    const auto s = slot(ci, pi);
    const auto st = study_of(*s, ci, pi);
    return s->models.get([&] {
      auto m = std::make_shared<PointModels>();
      m->study = *st;
      m->problem = std::make_shared<const coupled::Problem>(study::problem_models_of(m->study));
      if (m->study.soil && !m->study.soil->receivers_m.empty()) m->site = study::site_of(m->study);
      return std::shared_ptr<const PointModels>(std::move(m));
    });
  }

 private:
  struct Slot {
    Once<std::shared_ptr<const Study>> study;
    Once<std::shared_ptr<const PointModels>> models;
  };
  std::shared_ptr<const Study> study_of(Slot& s, std::size_t ci, std::size_t pi) {
    return s.study.get([&] { return std::make_shared<const Study>(plan_.point_study(ci, pi)); });
  }
  std::shared_ptr<Slot> slot(std::size_t ci, std::size_t pi) { return held_.get(ci * plan_.points.size() + pi); }
  const Plan& plan_;
  RecentSlots<std::size_t, Slot> held_;
};

// Measured rail profiles (kind "profile"), each file read once by the first
// case that needs it and shared by every case of this process.
class MeasuredProfiles {
 public:
  explicit MeasuredProfiles(irregularity::MeasuredProfileReader read) : read_(std::move(read)) {
    if (!read_) read_ = [](const fs::path& f) { return irregularity::measured_profile(f); };
  }
  irregularity::RailProfile get(const fs::path& file) {
    return slots_.get(file)->get([&] { return read_(file); });
  }

 private:
  irregularity::MeasuredProfileReader read_;
  RecentSlots<fs::path, Once<irregularity::RailProfile>> slots_{0};
};

// The random rail samples (kind "fra"), each made once and shared by the
// cases that ask for the same one: the paired samples of a campaign (seed k
// on the same stretch in every configuration). The same inputs give the
// same profile, so a shared one changes no bit. At most `keep` are held (the
// least recently used goes), so that a long campaign does not grow.
class RandomProfiles {
 public:
  explicit RandomProfiles(std::size_t keep) : slots_(std::max<std::size_t>(keep, 1)) {}
  irregularity::RailProfile get(const coupled::Problem& problem, const irregularity::IrregularityConfig& c,
                                const coupled::Options& options, const irregularity::MeasuredProfileReader& read) {
    if (c.kind != irregularity::IrregularityConfig::Kind::fra) return study::rail_profile_of(problem, &c, options, read);
    const coupled::ProfileRange r = coupled::profile_range(problem, options);
    std::string key;
    auto add = [&](double v) { key += io::format_number(v) + ","; };
    add(c.fra_class), key += std::to_string(c.seed) + ",";
    add(c.wavelength_min_m), add(c.wavelength_max_m), add(c.components), add(r.x_begin_m), add(r.x_end_m);
    for (const auto& d : c.defects) add(d.x_start_m), add(d.length_m), add(d.amplitude_m);
    return slots_.get(key)->get([&] { return study::rail_profile_of(problem, &c, options, read); });
  }

 private:
  RecentSlots<std::string, Once<irregularity::RailProfile>> slots_;
};

// Simulation, free field and analysis of case `i`, its files in `dir`: the
// point's models with the case's rail sample.
void run_case(const Plan& plan, std::size_t i, PointCache& points, MeasuredProfiles& measured, RandomProfiles& samples, const fs::path& dir,
              FreeFieldModels& models, CaseResult& c, io::SeriesFormat format,
              const std::function<void(double)>& advance) {
  constexpr double kSimulationShare = 0.7;  // of a case's progress bar (the rest: free field)
  const Case& k = plan.cases[i];
  Study st = *points.study(k.configuration, k.point);
  plan.apply_sample(i, st);
  (void)st.require_simulation();
  auto& sim = *st.simulation;
  sim.options.progress = [&, last = std::size_t{0}](std::size_t done, std::size_t total) mutable {
    if (done - last >= total / 50 || done == total) advance(kSimulationShare * static_cast<double>(done) / static_cast<double>(total)), last = done;
  };
  auto t0 = Clock::now();
  const auto point = points.models(i);
  soil::GroundForces forces;
  {
    coupled::Problem problem = *point->problem;
    if (st.irregularity)
      problem.profile = samples.get(problem, *st.irregularity, sim.options, [&](const fs::path& f) { return measured.get(f); });
    const coupled::SimulationResult r = study::simulate(st, problem);
    c.simulate_s = seconds_since(t0);
    const auto& tc = st.require_track();
    reduce_forces(r, tc, c);
    const auto& vc = st.require_vehicle();
    c.train = train_geometry(vc.composition, vc.speed_m_s);
    spectral_lines(c);
    if (k.sample.smooth || k.folder == plan.point_folder(k.configuration, k.point)) {
      write_time_table(dir / io::series_file("ground_forces", format), "sleeper_", r.time_s, r.ground_force_n);
    } else {
      // Further samples keep the central sleeper only (160 columns per sample add up).
      io::write_table(dir / io::series_file("central_force", format), {"time_s", "sleeper_" + std::to_string(c.central_sleeper)}, {c.time_s, c.central_force_n});
    }
    write_time_table(dir / io::series_file("contact_forces", format), "wheelset_", r.time_s, r.contact_force_n);
    forces = coupled::to_ground_forces(r);
  }
  advance(kSimulationShare);
  if (!point->site) return;

  t0 = Clock::now();
  const auto model = models.get(*point->site, forces, c);
  const auto r = model->velocity(forces, 1);
  c.receivers_m = model->site().receivers_m;
  c.velocity_m_s = r.velocity_m_s;
  auto m = analysis::receiver_metrics(c.receivers_m, c.velocity_m_s, c.dt_s);
  c.ppv_m_s = std::move(m.ppv_m_s);
  c.kb_fmax = std::move(m.kb_fmax);
  // Both fits or none (e.g. a silent receiver: no fit, reported as missing).
  // (As the record always held: the PPV fit when it was made, the KB one when both were.)
  c.has_fits = m.ppv_fit && m.kb_fit;
  if (m.ppv_fit) c.ppv_fit = *m.ppv_fit;
  if (c.has_fits) c.kb_fit = *m.kb_fit;
  const auto s = padded_spectrum(c.velocity_m_s.front(), c.dt_s);
  c.velocity_peak_hz = peak_in_band(s, 2.0, std::min(100.0, 0.45 / c.dt_s)).frequency_hz;
  write_free_field(dir, c, format);
  c.free_field_s = seconds_since(t0);
}

// One line for summary.csv: no commas, quotes or line breaks.
std::string one_line(std::string s) {
  for (char& ch : s)
    if (ch == ',' || ch == '\n' || ch == '\r' || ch == '"') ch = ch == ',' ? ';' : ' ';
  return s;
}

}  // namespace

CampaignResult run_plan(const Plan& plan, const fs::path& folder, const RunOptions& options) {
  CampaignResult out;
  const std::size_t C = plan.cases.size();
  LocalDistributor local(options.threads);
  CaseDistributor& dist = options.distributor ? *options.distributor : local;
  const bool root = dist.root();
  // Each worker of this process holds one point's study, models and soil set at a time, and one more for the next case.
  const auto keep = static_cast<std::size_t>(worker_count(options.threads, C)) + 1;
  PointCache point_cache(plan, keep);

  // 1. Receptance of each configuration at each sweep point (its study
  // without a sample), and the references of Fig. 9 on the reference track:
  // on the root, before its share of the cases. The report draws those of
  // the first point; the others are written only.
  auto receptances = [&] {
    StageClock clock(out, options, "receptance");
    out.receptance.resize(plan.configurations.size());
    std::vector<std::pair<std::size_t, std::size_t>> points;  // (configuration, point) with cases
    for (const auto& c : plan.cases)
      if (points.empty() || points.back() != std::pair{c.configuration, c.point}) points.emplace_back(c.configuration, c.point);
    struct Job {
      std::size_t configuration, point;  ///< whose study
      const char* model;                 ///< a reference's foundation (nullptr: the study's)
      ConfigurationReceptance* result;   ///< nullptr: written only
      fs::path file;                     ///< empty: not written
    };
    std::vector<Job> jobs;
    for (const auto& [ci, pi] : points)
      jobs.push_back({ci, pi, nullptr, pi == 0 ? &out.receptance[ci] : nullptr, folder / plan.point_folder(ci, pi) / "receptance.csv"});
    const auto held_ref = point_cache.study(plan.reference, 0);
    const Study& ref = *held_ref;
    if (ref.soil && ref.track && ref.track->sleeper_length_m > 0 && ref.track->sleeper_width_m > 0) {
      out.reference_receptance.reserve(2);
      auto add = [&](const char* model, const char* label) {
        out.reference_receptance.push_back({{}, {}, label});
        jobs.push_back({plan.reference, 0, model, &out.reference_receptance.back(), {}});
      };
      if (plan.fitted_reference) add("impedance-fitted", "CLM fitted to the soil (impedance-fitted, 1-100 Hz)");
      if (plan.soil_reference) add("layered-soil", "soil-coupled reference (layered-soil)");
    }
    std::atomic<std::size_t> done = 0;
    // Longest first: the soil-coupled reference, if any, is the last job.
    // Under MPI the root has one worker here: the other ranks are busy with cases.
    const int threads = dist.size() > 1 ? 1 : options.threads;
    parallel_for(jobs.size(), worker_count(threads, jobs.size()), Schedule::interleaved, [&](std::size_t n, int) {
      const Job& j = jobs[jobs.size() - 1 - n];
      const auto held = point_cache.study(j.configuration, j.point);
      const Study& st = *held;
      Parameters params("foundation", {});
      const auto foundation = j.model ? st.plugin_loader().make_foundation(j.model, params, st.plugin_context()) : st.require_foundation();
      const track::TrackModel model(st.require_track(), foundation);
      ConfigurationReceptance scratch;
      auto& r = j.result ? *j.result : scratch;
      r.frequency_hz = (st.receptance ? *st.receptance : ReceptanceConfig{}).frequencies_hz();
      r.receptance = track::track_receptance(model, r.frequency_hz, 1);
      if (!j.file.empty()) {
        fs::create_directories(j.file.parent_path());
        write_receptance(j.file, r.frequency_hz, r.receptance);
        // Provenance of the configuration at this point (issue 23), as a
        // single command has it: run.json with its overrides, and its
        // effective study as study.toml.
        io::Provenance provenance = io::collect_provenance();
        provenance.overrides = plan.point_overrides(j.configuration, j.point);
        provenance.threads = options.threads;
        io::write_provenance(j.file.parent_path(), provenance, st.document->to_toml());
      }
      clock.report(static_cast<double>(++done) / static_cast<double>(jobs.size()));
    });
  };

  // 2. The cases, whole; those already complete (--resume) are not run.
  std::vector<std::size_t> todo;
  double sim = 0, ff = 0;  // CPU seconds over the runs
  if (root) {
    for (std::size_t i = 0; i < C; ++i) {
      if (options.resume) {
        if (auto record = read_case_marker(folder / plan.cases[i].folder, case_hash(plan, i, options.free_field))) {
          try {
            const CaseResult c = decode_case(*record);
            // A run the report now draws (a reordered sweep) needs the time series its marker may lack.
            if (!shows_series(plan, i) || !c.time_s.empty()) {
              sim += c.simulate_s, ff += c.free_field_s;
              ++out.resumed;
              continue;
            }
          } catch (const NumericalError&) {
            // a corrupt marker: the case runs again
          }
        }
      }
      todo.push_back(i);
    }
    todo = plan.run_order(std::move(todo));
  }
  FreeFieldModels models(options, keep);
  MeasuredProfiles measured(options.read_measured_profile);
  // Enough for every sample of a configuration to wait for the next
  // configuration's (the cases run configuration by configuration).
  RandomProfiles samples(std::max<std::size_t>(64, 2 * static_cast<std::size_t>(std::max(plan.seeds, 0)) + keep));
  std::mutex m;
  std::vector<double> fraction(C, 1.0);  // of each case; the resumed ones are done
  for (std::size_t i : todo) fraction[i] = 0;
  double total = static_cast<double>(C - todo.size());
  StageClock clock(out, options, "cases", false);
  auto advance = [&](std::size_t i, double f, bool own) {
    double now = 0;
    {
      std::lock_guard lock(m);
      total += f - fraction[i];
      fraction[i] = f;
      now = total;
    }
    if (own && options.case_progress) options.case_progress(plan.cases[i].folder, f);
    clock.report(now / static_cast<double>(C));
  };
  auto work = [&](std::size_t i) {
    const Case& k = plan.cases[i];
    const fs::path dir = folder / k.folder;
    CaseResult c;
    try {
      fs::create_directories(dir);
      // Markers of an earlier run (another hash, or a failure) and a
      // temporary file left by a process killed while writing one.
      for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name == kCaseMarker || name == kCaseFailure || name.starts_with(std::string(kCaseMarker) + ".tmp-") ||
            name.starts_with(std::string(kCaseFailure) + ".tmp-"))
          fs::remove(e.path());
      }
      run_case(plan, i, point_cache, measured, samples, dir, models, c, options.series_format, [&](double f) { advance(i, f, true); });
      write_case_marker(dir, case_hash(plan, i, options.free_field), encode_case(c, shows_series(plan, i)));
    } catch (const Error& e) {
      c = CaseResult{};
      c.ok = false;
      c.error = one_line(e.what());
    }
    advance(i, 1, true);
    return encode_case(c, false);
  };
  // The record of a case just run: counted, and a failure's written to its
  // folder (a completed case's is in its marker already).
  auto gather = [&](std::size_t i, std::string&& record) {
    const CaseResult c = decode_case(record);
    if (!c.ok) {
      const fs::path dir = folder / plan.cases[i].folder;
      fs::create_directories(dir);
      write_case_marker(dir, case_hash(plan, i, options.free_field), record, kCaseFailure);
      ++out.failed;
    }
    out.free_field_models += c.free_field_built ? 1 : 0;
    out.free_field_cached += c.free_field_from_cache ? 1 : 0;
    sim += c.simulate_s, ff += c.free_field_s;
    if (fraction[i] < 1) advance(i, 1, false);  // a case of another process
  };
  auto first = [&] {
    receptances();
    clock.start();
  };
  dist.run(todo, first, work, gather);
  clock.finish();
  if (root) {
    out.stages.push_back({"simulation (CPU, sum over runs)", sim});
    out.stages.push_back({"free field (CPU, sum over runs)", ff});
  }
  return out;
}

}  // namespace railvib::campaign
