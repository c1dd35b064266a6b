// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/campaign/hypothesis.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <numbers>
#include <ostream>
#include <sstream>

#include <railvib/analysis/fft.hpp>
#include <railvib/campaign/report.hpp>
#include <railvib/core/error.hpp>
#include <railvib/core/parallel.hpp>
#include <railvib/soil/layered_soil.hpp>
#include <railvib/study/moving_load_study.hpp>
#include <railvib/version.hpp>

namespace railvib::campaign {

namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;

}  // namespace

namespace {

// The check of a moving-load setup (moving_load_setup(study) of `study`).
HypothesisCheck check_setup(propagation::MovingLoadSetup setup, const Study& study, const HypothesisOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (setup.model.soil.empty() || setup.options.receivers_m.empty())
    throw InputError(study.soil ? study.soil->where : SourceLocation{study.file().string(), 0, 0}, "soil.receivers",
                     "the decoupling check needs a [soil] with receivers");
  setup.options.f_max_hz = o.f_max_hz;
  setup.options.threads = o.threads;
  const auto& model = setup.model;
  const auto& axles = setup.axles;
  const auto& y = setup.options.receivers_m;
  const auto grid = propagation::wavenumber_grid(model, axles, setup.options);
  soil::TrackSoilModel rigid = model;
  rigid.soil.clear();
  rigid.bed = soil::WinklerBed{.rigid = true};

  const std::size_t N = grid.count, bins = N / 2 + 1, nr = y.size();
  const double v = setup.options.speed_m_s, dk = grid.dk_rad_m();
  // Receiver velocities (−iω Ũ, upward), coupled [0] and decoupled [1].
  std::vector<std::vector<std::vector<Complex>>> vel(2, std::vector<std::vector<Complex>>(nr, std::vector<Complex>(bins, 0.0)));
  parallel_for(bins, worker_count(o.threads, bins, 16), Schedule::interleaved, [&](std::size_t m, int) {
    if (m == 0) return;  // a velocity has no k = 0 term
    const double k = dk * static_cast<double>(m), w = k * v;
    // The same band and the same skipped wavenumbers as moving_load_response.
    const double lp = propagation::moving_load_low_pass(w / (2 * kPi), o.f_max_hz);
    if (lp == 0) return;
    if (!propagation::wavenumber_reaches_support(model.track, k, w)) return;
    const Complex load = propagation::axle_train_spectrum(axles, k);
    const auto c = soil::track_soil_transfer(model, k, w, y);
    const Complex f_rigid = soil::track_soil_transfer(rigid, k, 0).ground_force;
    for (std::size_t j = 0; j < nr; ++j) {
      const Complex flexibility = c.receivers[j] / c.ground_force;  // the soil's, per N/m
      vel[0][j][m] = -Complex(0, w) * lp * load * c.receivers[j];
      vel[1][j][m] = -Complex(0, w) * lp * load * f_rigid * flexibility;
    }
  });

  HypothesisCheck r;
  r.speed_m_s = v;
  r.rayleigh_speed_m_s = setup.rayleigh_speed_m_s;
  r.receivers_m = y;
  analysis::RealFft fft(N);
  auto ppv = [&](const std::vector<Complex>& spectrum) {
    std::vector<Complex> X(bins);
    for (std::size_t m = 0; m < bins; ++m) X[m] = std::conj(spectrum[m]);
    double peak = 0;
    for (double u : fft.inverse(X)) peak = std::max(peak, std::abs(u) / grid.window_m);
    return peak;
  };
  for (std::size_t j = 0; j < nr; ++j) {
    r.ppv_coupled_m_s.push_back(ppv(vel[0][j]));
    r.ppv_decoupled_m_s.push_back(ppv(vel[1][j]));
    r.max_difference_percent =
        std::max(r.max_difference_percent, 100 * std::abs(r.ppv_coupled_m_s[j] - r.ppv_decoupled_m_s[j]) / r.ppv_decoupled_m_s[j]);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// Everything a check's numbers depend on (its thread count aside: the
// wavenumbers are independent), exactly: the file name hashes it and the
// file begins with it, so a file is used only for the very same inputs.
std::string cache_key(const propagation::MovingLoadSetup& s, const HypothesisOptions& o) {
  std::ostringstream k;
  k.precision(17);
  const auto& m = s.model;
  const auto& t = m.track;
  k << "railvib " << kVersion << " decoupling check, format 1, soil numerics " << soil::kSoilNumericsRevision << "\nf_max " << o.f_max_hz << "\ntrack " << t.bending_stiffness_nm2 << ' '
    << t.rail_mass_kg_m << ' ' << t.pad_stiffness_n_m2 << ' ' << t.pad_damping_ns_m2 << ' ' << t.sleeper_mass_kg_m << ' '
    << t.ballast_stiffness_n_m2 << ' ' << t.ballast_damping_ns_m2 << "\nlayers";
  for (const auto& l : m.soil) k << ' ' << l.thickness_m << ' ' << l.E_pa << ' ' << l.nu << ' ' << l.rho_kg_m3 << ' ' << l.damping;
  k << "\nbed " << m.bed.rigid << ' ' << m.bed.stiffness_n_m2 << ' ' << m.bed.damping_ns_m2 << ' ' << m.bed.mass_kg_m2 << "\nstrip "
    << m.strip_width_m << ' ' << static_cast<int>(m.strip) << ' ' << m.tolerance << "\naxles";
  for (const auto& a : s.axles) k << ' ' << a.position_m << ' ' << a.load_n;
  const auto& p = s.options;
  k << "\nspeed " << p.speed_m_s << "\ngrid " << p.wavenumbers << ' ' << p.window_m << ' ' << p.clearance_m << "\nreceivers";
  for (double y : p.receivers_m) k << ' ' << y;
  k << "\nrayleigh " << s.rayleigh_speed_m_s << "\n--\n";
  return k.str();
}

std::filesystem::path cache_file(const std::filesystem::path& dir, const std::string& key) {
  char name[48];
  std::snprintf(name, sizeof name, "decoupling-%016zx.txt", std::hash<std::string>{}(key));
  return dir / name;
}

// The numbers as hexadecimal floating point: read back to the bit.
void put(std::ostream& out, double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%a\n", x);
  out << b;
}

bool get(std::istream& in, double& x) {
  std::string w;
  if (!(in >> w)) return false;
  char* end = nullptr;
  x = std::strtod(w.c_str(), &end);
  return end == w.c_str() + w.size();
}

bool read_check(const std::filesystem::path& file, const std::string& key, HypothesisCheck& c) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  std::string stored(key.size(), '\0');
  in.read(stored.data(), static_cast<std::streamsize>(stored.size()));
  if (!in || stored != key) return false;
  HypothesisCheck r;
  double n = 0;
  if (!get(in, r.speed_m_s) || !get(in, r.rayleigh_speed_m_s) || !get(in, r.max_difference_percent) || !get(in, n)) return false;
  if (!(n >= 0 && n <= 1e6)) return false;
  for (auto* v : {&r.receivers_m, &r.ppv_coupled_m_s, &r.ppv_decoupled_m_s}) {
    v->resize(static_cast<std::size_t>(n));
    for (double& x : *v)
      if (!get(in, x)) return false;
  }
  std::string end, rest;
  if (!(in >> end) || end != "end" || in >> rest) return false;
  c = std::move(r);
  return true;
}

// Written whole or not at all (a temporary file renamed); a cache that
// cannot be written costs only the time of the next check.
void write_check(const std::filesystem::path& file, const std::string& key, const HypothesisCheck& c) {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  auto tmp = file;
  tmp += ".partial-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << key;
    for (double x : {c.speed_m_s, c.rayleigh_speed_m_s, c.max_difference_percent, static_cast<double>(c.receivers_m.size())}) put(out, x);
    for (const auto* v : {&c.receivers_m, &c.ppv_coupled_m_s, &c.ppv_decoupled_m_s})
      for (double x : *v) put(out, x);
    out << "end\n";  // a file cut short lacks it
    if (!out) {
      out.close();
      std::filesystem::remove(tmp, ec);
      return;
    }
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) std::filesystem::remove(tmp, ec);
}

// The check of a setup, from the cache folder when it holds it (and into
// it when not).
HypothesisCheck cached_check(const propagation::MovingLoadSetup& setup, const Study& study, const HypothesisOptions& o) {
  if (o.cache_dir.empty()) return check_setup(setup, study, o);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string key = cache_key(setup, o);
  const auto file = cache_file(o.cache_dir, key);
  HypothesisCheck c;
  if (read_check(file, key, c)) {
    c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    c.from_cache = true;
    return c;
  }
  c = check_setup(setup, study, o);
  write_check(file, key, c);
  return c;
}

// The check of each study, each distinct moving-load model computed once:
// the check reads only the track, soil, axles and options of the 2.5-D model
// (not [foundation] when there is a [soil], nor the vehicle model beyond its
// static axle loads), so configurations that differ elsewhere (the paper's
// A, B and C) share it. An error is the study's own.
class DecouplingChecks {
 public:
  explicit DecouplingChecks(const HypothesisOptions& o) : o_(o) {}
  HypothesisCheck operator()(const Study& study) {
    auto setup = propagation::moving_load_setup(study);
    for (const auto& [input, check] : done_)
      if (input.model == setup.model && input.axles == setup.axles && input.options == setup.options) return check;
    HypothesisCheck c = cached_check(setup, study, o_);
    done_.emplace_back(std::move(setup), c);
    return c;
  }

 private:
  HypothesisOptions o_;
  std::vector<std::pair<propagation::MovingLoadSetup, HypothesisCheck>> done_;
};

}  // namespace

HypothesisCheck check_decoupling(const Study& study, const HypothesisOptions& o) {
  return cached_check(propagation::moving_load_setup(study), study, o);
}

void decoupling_rows(std::ostream& md, const Plan& plan, const std::map<std::size_t, Study>& studies,
                     const std::function<void(const std::string&)>& warn, const HypothesisOptions& o) {
  DecouplingChecks check(o);
  for (const auto& [i, s] : studies) {
    const Study* study = &s;
    const std::string& name = plan.configurations.at(i).name;
    if (!study->soil) continue;
    md << "| decoupling hypothesis (" << name << "): v/c_R of the top layer; PPV of the coupled track-soil model against the "
          "decoupled route (quasi-static ground forces on a rigid subgrade applied to the soil), 2.5-D, f ≤ "
       << report_number(o.f_max_hz) << " Hz | holds when the soil is rigid against the ballast (§7.2.3) | difference ≤ "
       << report_number(o.threshold_percent) << " % | ";
    std::string verdict = "–";
    try {
      const auto c = check(*study);
      md << "v/c_R = " << report_number(c.speed_ratio()) << " (" << report_number(c.speed_m_s * 3.6) << " / "
         << report_number(c.rayleigh_speed_m_s * 3.6) << " km/h); PPV coupled / decoupled:";
      for (std::size_t j = 0; j < c.receivers_m.size(); ++j)
        md << (j ? "," : "") << " " << report_number(c.receivers_m[j]) << " m " << report_number(c.ppv_coupled_m_s[j] * 1e3) << " / "
           << report_number(c.ppv_decoupled_m_s[j] * 1e3) << " mm/s";
      md << "; max difference " << report_number(c.max_difference_percent) << " %";
      const std::string tolerance = "≤ " + report_number(o.threshold_percent) + " %";
      verdict = c.max_difference_percent <= o.threshold_percent ? "holds (" + tolerance + ")"
                                                                 : "**differs** (outside " + tolerance + ")";
      if (c.max_difference_percent > o.threshold_percent) {
        md << " — **warning: outside the decoupling hypothesis; use `railvib moving-load`**";
        if (warn)
          warn(name + ": the decoupled route's PPV differs from the coupled track-soil model's by " +
               report_number(c.max_difference_percent) + " % (> " + report_number(o.threshold_percent) + " %) at v/c_R = " +
               report_number(c.speed_ratio()) + ": the track and the soil should not be solved apart here (railvib moving-load)");
      }
    } catch (const Error& e) {  // a check that cannot run must not cost the report
      md << "not checked: " << e.what();
    }
    md << " | – | " << verdict << " |\n";
  }
}

}  // namespace railvib::campaign
