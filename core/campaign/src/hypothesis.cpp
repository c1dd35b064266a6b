// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/campaign/hypothesis.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <numbers>
#include <ostream>

#include <railvib/analysis/fft.hpp>
#include <railvib/campaign/report.hpp>
#include <railvib/core/error.hpp>
#include <railvib/core/parallel.hpp>
#include <railvib/study/moving_load_study.hpp>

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
    HypothesisCheck c = check_setup(setup, study, o_);
    done_.emplace_back(std::move(setup), c);
    return c;
  }

 private:
  HypothesisOptions o_;
  std::vector<std::pair<propagation::MovingLoadSetup, HypothesisCheck>> done_;
};

}  // namespace

HypothesisCheck check_decoupling(const Study& study, const HypothesisOptions& o) {
  return check_setup(propagation::moving_load_setup(study), study, o);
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
