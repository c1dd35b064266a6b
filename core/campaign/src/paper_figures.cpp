// SPDX-License-Identifier: BSD-3-Clause
// The paper's part of the report (Kouroussis, Verlinden & Conti 2013): Figs 9,
// 13a, 13b, 14, 15-17 and 18 from the shown cases, and the findings table that
// sets the paper's numbers beside the simulated ones with a verdict.
#include "report_common.hpp"

namespace railvib::campaign::report_detail {

namespace {

// A finding's verdict: the simulated mean against the paper's value with
// the tolerance judged right for it (docs/study.md, "Verdicts").
struct Verdict {
  std::string cell;
};

// Within ±tol (a fraction) of the paper's value.
Verdict near_relative(const MetricRow* r, double paper, double tol) {
  if (!r || r->summary.n == 0) return {"–"};
  const double e = (r->summary.mean - paper) / paper;
  const std::string t = "±" + report_number(100 * tol) + " %";
  return {std::abs(e) <= tol ? "agrees: " + pct(100 * e) + " (" + t + ")" : "**differs**: " + pct(100 * e) + " (outside " + t + ")"};
}

// Within ±tol (absolute, in `unit`) of the paper's value; `magnitude`: the
// mean's magnitude (the paper quotes the size of a difference, not its sign).
Verdict near_absolute(const MetricRow* r, double paper, double tol, const std::string& unit, bool magnitude = false) {
  if (!r || r->summary.n == 0) return {"–"};
  const double e = (magnitude ? std::abs(r->summary.mean) : r->summary.mean) - paper;
  const std::string d = (e >= 0 ? "+" : "") + report_number(e) + unit, t = "±" + report_number(tol) + unit;
  return {std::abs(e) <= tol ? "agrees: " + d + " (" + t + ")" : "**differs**: " + d + " (outside " + t + ")"};
}

// Above (or, `below`, under) a threshold; `magnitude` as above.
Verdict beyond(const MetricRow* r, double threshold, bool below, const std::string& unit, bool magnitude = false) {
  if (!r || r->summary.n == 0) return {"–"};
  const double m = magnitude ? std::abs(r->summary.mean) : r->summary.mean;
  const bool ok = below ? m <= threshold : m > threshold;
  const std::string t = std::string(below ? "≤ " : "> ") + report_number(threshold) + unit;
  return {ok ? "agrees: " + report_number(m) + unit + " (" + t + ")" : "**differs**: " + report_number(m) + unit + " (not " + t + ")"};
}

}  // namespace

Figure fig09(const Plan& p, const Shown& r, const fs::path& dir) {
  std::vector<std::string> header{"frequency_hz"};
  std::vector<std::vector<double>> cols{r.run.receptance[0].frequency_hz};
  for (std::size_t i = 0; i < p.configurations.size(); ++i) {
    const auto& rc = r.run.receptance[i];
    std::vector<double> db, ph;
    for (const auto& z : rc.receptance.direct_m_per_n) db.push_back(20 * std::log10(std::abs(z))), ph.push_back(180 / kPi * std::arg(z));
    header.push_back(p.configurations[i].name + "_direct_db_re_1m_per_n");
    cols.push_back(db);
    header.push_back(p.configurations[i].name + "_direct_phase_deg");
    cols.push_back(ph);
  }
  std::vector<std::string> titles = legends(p);
  for (std::size_t k = 0; k < r.run.reference_receptance.size(); ++k) {
    const auto& rc = r.run.reference_receptance[k];
    std::vector<double> db, ph;
    for (const auto& z : rc.receptance.direct_m_per_n) db.push_back(20 * std::log10(std::abs(z))), ph.push_back(180 / kPi * std::arg(z));
    header.push_back("reference_" + std::to_string(k) + "_direct_db_re_1m_per_n");
    cols.push_back(db);
    header.push_back("reference_" + std::to_string(k) + "_direct_phase_deg");
    cols.push_back(ph);
    titles.push_back(p.configurations[p.reference].name + " track, " + rc.label);
  }
  write_columns(dir / "fig09_receptance.csv", header, cols);
  std::ostringstream gp;
  gp << kHead << "set output 'fig09_receptance.png'\nset multiplot layout 2,1 title 'Direct track receptance (paper Fig. 9)'\n"
     << "set ylabel 'receptance [dB re 1 m/N]'\nplot ";
  for (std::size_t i = 0; i < titles.size(); ++i)
    gp << (i ? ", " : "") << "'fig09_receptance.csv' skip 1 using 1:" << 2 + 2 * i << " with lines lw 1.5" << lc(i) << " title " << q(titles[i]);
  gp << "\nunset key\nset xlabel 'frequency [Hz]'\nset ylabel 'phase [deg] (colours as above)'\nset yrange [-180:180]\nset ytics 45\nplot ";
  for (std::size_t i = 0; i < titles.size(); ++i)
    gp << (i ? ", " : "") << "'fig09_receptance.csv' skip 1 using 1:" << 3 + 2 * i << " with lines lw 1.5" << lc(i) << " notitle";
  gp << "\nunset multiplot\n";
  return {"fig09_receptance", "Direct receptance of each configuration's track (Fig. 9)", gp.str()};
}

Figure fig13a(const Plan& p, const Shown& r, const fs::path& dir) {
  std::vector<std::string> header{"sleeper"};
  std::vector<std::vector<double>> cols(1);
  const Case* c0 = shown(p, 0, true);
  for (std::size_t s = 0; s < r(p, c0).distribution_n.size(); ++s) cols[0].push_back(static_cast<double>(s));
  for (std::size_t i = 0; i < p.configurations.size(); ++i) {
    header.push_back(p.configurations[i].name + "_ground_force_kn");
    std::vector<double> kn;
    for (double f : r(p, shown(p, i, true)).distribution_n) kn.push_back(f / 1e3);
    cols.push_back(kn);
  }
  write_columns(dir / "fig13a_load_distribution.csv", header, cols);
  std::ostringstream gp;
  gp << kHead << "set output 'fig13a_load_distribution.png'\n"
     << "set title 'Ground force on each sleeper at the central peak, smooth rail (paper Fig. 13a)'\n"
        "set xlabel 'sleeper index'\nset ylabel 'ground force [kN] (positive downward)'\n"
     << plot_columns("fig13a_load_distribution.csv", 2, legends(p), all_configurations(p));
  return {"fig13a_load_distribution", "Load distribution on the sleepers when the central one peaks (smooth rail; Fig. 13a)", gp.str()};
}

Figure fig13b(const Plan& p, const Shown& r, const fs::path& dir) {
  const auto& base = r(p, shown(p, p.reference, false));
  std::vector<std::string> header{"time_s"};
  std::vector<std::vector<double>> cols{base.time_s};
  double peak = 0;
  for (double f : base.central_force_n) peak = std::max(peak, std::abs(f));
  for (std::size_t i = 0; i < p.configurations.size(); ++i) {
    const auto& c = r(p, shown(p, i, false));
    std::vector<double> kn, rel;
    for (std::size_t k = 0; k < c.central_force_n.size(); ++k) {
      kn.push_back(c.central_force_n[k] / 1e3);
      rel.push_back(k < base.central_force_n.size() ? 100 * (c.central_force_n[k] - base.central_force_n[k]) / peak : NAN);
    }
    header.push_back(p.configurations[i].name + "_kn");
    cols.push_back(kn);
    header.push_back(p.configurations[i].name + "_minus_ref_percent_of_ref_peak");
    cols.push_back(rel);
  }
  write_columns(dir / "fig13b_central_force.csv", header, cols);
  std::ostringstream gp;
  gp << kHead << "set output 'fig13b_central_force.png'\nset multiplot layout 2,1 title "
     << q("Ground force under the central sleeper " + std::to_string(base.central_sleeper) + " (paper Fig. 13b), first sample") << "\n"
     << "set ylabel 'ground force [kN] (positive downward)'\nplot ";
  for (std::size_t i = 0; i < p.configurations.size(); ++i)
    gp << (i ? ", " : "") << "'fig13b_central_force.csv' skip 1 using 1:" << 2 + 2 * i << " with lines lw 1.5" << lc(i) << " title " << q(legend(p, i));
  gp << "\nset xlabel 'time [s]'\nset ylabel " << q("difference to " + p.configurations[p.reference].name + " [% of its peak]") << "\nplot ";
  bool any = false;
  for (std::size_t i = 0; i < p.configurations.size(); ++i) {
    if (i == p.reference) continue;
    gp << (any ? ", " : "") << "'fig13b_central_force.csv' skip 1 using 1:" << 3 + 2 * i << " with lines lw 1.5" << lc(i) << " title "
       << q(p.configurations[i].name + " - " + p.configurations[p.reference].name);
    any = true;
  }
  if (!any) gp << "0 notitle";
  gp << "\nunset multiplot\n";
  return {"fig13b_central_force", "Central ground force of each configuration and its difference to the reference (Fig. 13b)", gp.str()};
}

Figure fig14(const Plan& p, const Shown& r, const fs::path& dir) {
  const auto& base = r(p, shown(p, p.reference, false));
  const auto& g = base.train;
  const double f_max = g.axle_hz() > 0 ? std::min(0.45 / base.dt_s, 2.2 * g.axle_hz()) : 60.0;
  std::vector<std::string> header{"frequency_hz"};
  std::vector<std::vector<double>> cols(1);
  for (std::size_t i = 0; i < p.configurations.size(); ++i) {
    const auto& c = r(p, shown(p, i, false));
    const auto s = padded_spectrum(c.central_force_n, c.dt_s);
    std::vector<double> a;
    for (std::size_t k = 0; k < s.bins() && s.frequency_hz(k) <= f_max; ++k) {
      if (i == 0) cols[0].push_back(s.frequency_hz(k));
      a.push_back(s.amplitude[k] / 1e3);
    }
    header.push_back(p.configurations[i].name + "_amplitude_kn");
    cols.push_back(a);
  }
  write_columns(dir / "fig14_force_spectra.csv", header, cols);
  std::ostringstream gp;
  gp << kHead << "set output 'fig14_force_spectra.png'\n"
     << "set title " << q("Central ground force spectrum (Fig. 14): f_c = v/b = " + report_number(g.carriage_hz()) +
                          " Hz and harmonics dotted, f_a = v/l_w = " + report_number(g.axle_hz()) + " Hz dashed, odd f_a/2 red") << "\n"
     << "set xlabel 'frequency [Hz]'\nset ylabel 'amplitude [kN]'\nset xrange [0:" << f_max << "]\n";
  if (g.carriage_hz() > 0) {
    for (double f = g.carriage_hz(); f <= f_max; f += g.carriage_hz())
      gp << "set arrow from " << f << ", graph 0 to " << f << ", graph 1 nohead dt 3 lc rgb 'gray50'\n";
    gp << "set arrow from " << g.axle_hz() << ", graph 0 to " << g.axle_hz() << ", graph 1 nohead dt 2 lw 2 lc rgb 'black'\n";
    for (double f : g.suppressed_hz(f_max)) gp << "set arrow from " << f << ", graph 0 to " << f << ", graph 0.15 nohead lw 2 lc rgb 'red'\n";
  }
  gp << plot_columns("fig14_force_spectra.csv", 2, legends(p), all_configurations(p));
  return {"fig14_force_spectra", "Spectra of the central ground force, with f_c, f_a and the suppressed lines marked (Fig. 14)", gp.str()};
}

// Figs 15–17 at the nearest receiver.
std::vector<Figure> fig15_17(const Plan& p, const Shown& r, const fs::path& dir) {
  std::vector<Figure> out;
  const auto& base = r(p, shown(p, p.reference, false));
  if (base.receivers_m.empty()) return out;
  const std::string d = io::format_number(base.receivers_m.front());
  std::vector<std::string> hv{"time_s"}, hk{"time_s"}, hs{"frequency_hz"}, hb{"centre_hz"};
  std::vector<std::vector<double>> cv{base.time_s}, ck{base.time_s}, cs(1), cb(1);
  const double f_max = std::min(100.0, 0.45 / base.dt_s);
  for (std::size_t i = 0; i < p.configurations.size(); ++i) {
    const auto& c = r(p, shown(p, i, false));
    if (c.velocity_m_s.empty()) continue;
    std::vector<double> mm;
    for (double v : c.velocity_m_s.front()) mm.push_back(v * 1e3);
    hv.push_back(p.configurations[i].name + "_mm_s");
    cv.push_back(mm);
    const auto kb = analysis::din4150_kb(mm, c.dt_s);
    hk.push_back(p.configurations[i].name + "_kb_f");
    ck.push_back(kb.kb_f);
    analysis::SpectrumOptions so;
    const auto s = analysis::spectrum(mm, c.dt_s, so);
    std::vector<double> a;
    for (std::size_t k = 0; k < s.bins() && s.frequency_hz(k) <= f_max; ++k) {
      if (cs[0].size() < k + 1) cs[0].push_back(s.frequency_hz(k));
      a.push_back(s.amplitude[k]);
    }
    hs.push_back(p.configurations[i].name + "_amplitude_mm_s");
    cs.push_back(a);
    try {
      const auto bands = analysis::third_octave_bands(std::max(2.0, 1.0 / s.duration_s() * 5), std::min(80.0, f_max));
      const auto lv = analysis::third_octave_from_spectrum(s, bands, 1e-6);
      if (cb[0].empty())
        for (const auto& b : lv.bands) cb[0].push_back(b.centre_hz);
      hb.push_back(p.configurations[i].name + "_level_db_re_1e-9_m_s");
      cb.push_back(lv.level_db);
    } catch (const InputError&) {
      // Too short a record for the bands: the figure shows the spectrum only.
    }
  }
  write_columns(dir / "fig15_velocity.csv", hv, cv);
  write_columns(dir / "fig16_kb.csv", hk, ck);
  write_columns(dir / "fig17_velocity_spectrum.csv", hs, cs);
  std::vector<std::string> names;
  for (std::size_t i = 0; i + 1 < hv.size(); ++i) names.push_back(hv[i + 1].substr(0, hv[i + 1].size() - 5));
  std::vector<std::string> leg;
  std::vector<std::size_t> colours;
  std::size_t ref = 0;  // the reference's place among the drawn configurations
  for (std::size_t i = 0; i < p.configurations.size(); ++i) {
    if (r(p, shown(p, i, false)).velocity_m_s.empty()) continue;
    if (i == p.reference) ref = colours.size();
    leg.push_back(legend(p, i));
    colours.push_back(i);
  }
  // The configurations' curves overlay each other: each figure gets a panel
  // of their differences to the reference.
  const std::string diff_title = "difference to " + p.configurations[p.reference].name;
  // Two panels: the configurations' time series, their differences to the reference.
  auto time_figure = [&](const std::string& stem, const std::string& title, const std::string& ylabel, const std::string& unit) {
    std::ostringstream g;
    g << kHead << io::png_terminal(1000, 800, 10) << "set output '" << stem << ".png'\n"
      << "set multiplot layout 2,1 title " << q(title) << "\nset ylabel " << q(ylabel) << "\n"
      << plot_columns(stem + ".csv", 2, leg, colours) << "set xlabel 'time [s]'\nset ylabel " << q(diff_title + " [" + unit + "]")
      << "\n" << plot_differences(stem + ".csv", 2, ref, names, colours) << "unset multiplot\n";
    return g.str();
  };
  out.push_back({"fig15_velocity", "Ground velocity at " + d + " m and the differences to the reference (Fig. 15)",
                 time_figure("fig15_velocity", "Vertical ground velocity at " + d + " m (paper Fig. 15)", "velocity [mm/s] (upward)", "mm/s")});
  out.push_back({"fig16_kb", "KB_F(t) at " + d + " m and the differences to the reference (Fig. 16)",
                 time_figure("fig16_kb", "DIN 4150-2 KB_F(t) at " + d + " m (paper Fig. 16)", "KB_F [-]", "-")});
  std::ostringstream c;
  c << kHead << "set output 'fig17_velocity_spectrum.png'\nset multiplot layout 2,1 title "
    << q("Ground velocity spectrum at " + d + " m and its 1/3-octave bands (paper Fig. 17)") << "\n"
    << "set xlabel 'frequency [Hz]'\nset ylabel 'amplitude [mm/s]'\n" << plot_columns("fig17_velocity_spectrum.csv", 2, leg, colours);
  if (cb.size() > 1) {
    write_columns(dir / "fig17_third_octave.csv", hb, cb);
    // Same colours as above: no second key over the band levels.
    c << "unset key\nset logscale x\nset xlabel 'one-third-octave band, mid-band frequency [Hz]'\n"
         "set ylabel 'level [dB re 1e-9 m/s]'\nset style data linespoints\n"
      << plot_columns("fig17_third_octave.csv", 2, {}, colours);
  }
  c << "unset multiplot\n";
  out.push_back({"fig17_velocity_spectrum", "Velocity spectrum and 1/3-octave band levels at " + d + " m (Fig. 17)", c.str()});
  return out;
}

namespace {
// The row over the irregularity samples at the first point, or the smooth run's when there are none.
const MetricRow* sampled_or_smooth(const std::vector<MetricRow>& rows, const std::string& metric, const std::string& c) {
  const auto* r = find_metric(rows, metric, c, 0, false);
  return r ? r : find_metric(rows, metric, c, 0, true);
}
}  // namespace

Figure fig18(const Plan& p, const std::vector<MetricRow>& rows, const Shown& r, const fs::path& dir) {
  const auto& base = r(p, shown(p, p.reference, false));
  std::vector<std::string> header{"receiver_m"};
  std::vector<std::vector<double>> cols{base.receivers_m};
  std::vector<std::string> ppv_plots, kb_plots;
  double ppv_lo = INFINITY, ppv_hi = 0, kb_lo = INFINITY, kb_hi = 0;  // mean ± sd over every configuration
  auto span = [](const std::vector<double>& m, const std::vector<double>& sd, double& lo, double& hi) {
    for (std::size_t k = 0; k < m.size(); ++k) {
      if (!std::isfinite(m[k])) continue;
      const double e = std::isfinite(sd[k]) ? sd[k] : 0;
      if (m[k] - e > 0) lo = std::min(lo, m[k] - e);
      lo = std::min(lo, m[k]);
      hi = std::max(hi, m[k] + e);
    }
  };
  // Log y fitted to the data, room below for the key.
  auto y_axis = [](double lo, double hi) {
    if (!(lo > 0 && hi >= lo && std::isfinite(hi))) return std::string();
    const double a = lo / 1.8, b = hi * 1.15;
    const std::string t = analysis::plots::log_tics(a, b);
    return "set yrange [" + io::format_number(a) + ":" + io::format_number(b) + "]\n" + (t.empty() ? "" : "set ytics " + t + "\n");
  };
  for (std::size_t i = 0; i < p.configurations.size(); ++i) {
    const auto& name = p.configurations[i].name;
    std::vector<double> pm, ps, km, ks;
    for (double d : base.receivers_m) {
      const auto* a = sampled_or_smooth(rows, "ppv_" + io::format_number(d) + "m_m_s", name);
      const auto* b = sampled_or_smooth(rows, "kb_fmax_" + io::format_number(d) + "m", name);
      pm.push_back(a ? a->summary.mean * 1e3 : NAN), ps.push_back(a ? a->summary.sd * 1e3 : NAN);
      km.push_back(b ? b->summary.mean : NAN), ks.push_back(b ? b->summary.sd : NAN);
    }
    span(pm, ps, ppv_lo, ppv_hi);
    span(km, ks, kb_lo, kb_hi);
    const std::size_t col = cols.size() + 1;
    for (auto [h, v] : {std::pair{"_ppv_mean_mm_s", &pm}, std::pair{"_ppv_sd_mm_s", &ps}, std::pair{"_kb_fmax_mean", &km},
                        std::pair{"_kb_fmax_sd", &ks}}) {
      header.push_back(name + h);
      cols.push_back(*v);
    }
    const auto* n_ppv = sampled_or_smooth(rows, "ppv_exponent", name);
    const auto* n_kb = sampled_or_smooth(rows, "kb_exponent", name);
    const std::string lp = legend(p, i) + (n_ppv ? ": n = " + report_number(n_ppv->summary.mean) : "");
    const std::string lk = legend(p, i) + (n_kb ? ": n = " + report_number(n_kb->summary.mean) : "");
    ppv_plots.push_back("'fig18_attenuation.csv' skip 1 using 1:" + std::to_string(col) + ":" + std::to_string(col + 1) +
                        " with yerrorlines lw 1.5 pt 7" + lc(i) + " title " + q(lp));
    kb_plots.push_back("'fig18_attenuation.csv' skip 1 using 1:" + std::to_string(col + 2) + ":" + std::to_string(col + 3) +
                       " with yerrorlines lw 1.5 pt 5" + lc(i) + " title " + q(lk));
  }
  write_columns(dir / "fig18_attenuation.csv", header, cols);
  // Axes fitted to the receivers (log x, ticks at each), one panel per
  // metric (they have different units), keys in the empty lower left.
  const auto [dmin, dmax] = std::minmax_element(base.receivers_m.begin(), base.receivers_m.end());
  std::string xt;
  for (double d : base.receivers_m) xt += (xt.empty() ? "" : ", ") + io::format_number(d);
  std::ostringstream gp;
  gp << kHead << io::png_terminal(1200, 600, 10) << "set output 'fig18_attenuation.png'\n"
     << "set multiplot layout 1,2 title 'Attenuation with distance: mean and sd over samples, exponent n of the fit A d^-n (paper Fig. 18)'\n"
     << "set offsets 0, 0, 0, 0\nset logscale xy\nset xrange [" << *dmin / 1.1 << ":" << *dmax * 1.1 << "]\nset xtics (" << xt
     << ")\nset mxtics 1\nset format y '%g'\nset key bottom left box opaque\nset xlabel 'distance from the track [m]'\n"
     << "set title 'PPV'\nset ylabel 'PPV [mm/s]'\n" << y_axis(ppv_lo, ppv_hi) << "plot ";
  for (std::size_t i = 0; i < ppv_plots.size(); ++i) gp << (i ? ", \\\n     " : "") << ppv_plots[i];
  gp << "\nset title 'DIN 4150-2 KB_Fmax'\nset ylabel 'KB_Fmax [-]'\n" << y_axis(kb_lo, kb_hi) << "plot ";
  for (std::size_t i = 0; i < kb_plots.size(); ++i) gp << (i ? ", \\\n     " : "") << kb_plots[i];
  gp << "\nunset multiplot\n";
  return {"fig18_attenuation", "PPV and KB_Fmax against distance with their fits (Fig. 18)", gp.str()};
}

void findings_table(std::ostream& md, const Plan& p, const std::vector<MetricRow>& rows, const Shown& r,
                    const HypothesisOptions& decoupling) {
  const std::size_t main = p.configurations.size() - 1;
  const std::string mn = p.configurations[main].name, ref = p.configurations[p.reference].name;
  const auto& c = r(p, shown(p, main, false));
  md << "## Findings: paper beside this run\n\n"
        "Simulated: mean ± sd [min, max] over the irregularity samples (n), at the first sweep point; "
        "\"smooth\" is the smooth-rail run. Differences are paired by seed. The verdict sets the simulated mean "
        "against the paper with the tolerance in brackets (why each: below the table).\n\n"
        "| finding | paper | expected here | simulated | smooth rail | verdict (tolerance) |\n|---|---|---|---|---|---|\n";
  const auto& g = c.train;
  auto row_end = [&](const Verdict& v) { md << " " << v.cell << " |\n"; };
  const auto* fc = find_metric(rows, "carriage_peak_hz", mn, 0);
  md << "| carriage passage frequency f_c (" << mn << ") | ≈ 4.5 Hz | v/b = " << report_number(g.carriage_hz()) << " Hz | "
     << spread(fc) << " Hz | " << spread(find_metric(rows, "carriage_peak_hz", mn, 0, true)) << " Hz |";
  row_end(near_relative(fc, 4.5, 0.05));
  const double nearest = g.carriage_hz() > 0 ? std::round(g.axle_hz() / g.carriage_hz()) * g.carriage_hz() : NAN;
  const auto* fa = find_metric(rows, "axle_peak_hz", mn, 0);
  md << "| axle passage frequency f_a: the f_c line nearest it (" << mn << ") | ≈ 27.8 Hz | v/l_w = " << report_number(g.axle_hz())
     << " Hz; nearest f_c line " << report_number(nearest) << " Hz | "
     << spread(fa) << " Hz | " << spread(find_metric(rows, "axle_peak_hz", mn, 0, true)) << " Hz |";
  row_end(near_absolute(fa, 27.8, std::isfinite(g.carriage_hz()) && g.carriage_hz() > 0 ? g.carriage_hz() / 2 : 2.0, " Hz"));
  const auto* sup = find_metric(rows, "half_axle_suppression", mn, 0);
  md << "| amplitude at f_a/2 over the largest f_c line (" << mn << ") | suppressed | 0 (quasi-static) | "
     << spread(sup) << " | " << spread(find_metric(rows, "half_axle_suppression", mn, 0, true)) << " |";
  row_end(beyond(sup, 0.1, true, ""));
  for (std::size_t i = 0; i < p.configurations.size(); ++i) {
    if (i == p.reference) continue;
    const std::string d = p.configurations[i].name + "-" + ref;
    const bool large = i == main;
    const char* paper = large ? "> 5 %" : "≈ 2 %";
    for (const auto& [what, metric] : {std::pair{"central sleeper", "diff_central_peak_percent"}, std::pair{"each nominal sleeper", "diff_sleeper_peak_percent"}}) {
      const auto* m = find_metric(rows, metric, d, 0);
      md << "| " << d << ", peak ground force, " << what << " | " << paper << " | | " << spread(m) << " % | "
         << spread(find_metric(rows, metric, d, 0, true)) << " % |";
      row_end(large ? beyond(m, 5.0, false, " %", true) : near_absolute(m, 2.0, 1.0, " %", true));
    }
  }
  if (!c.receivers_m.empty()) {
    const std::string d = io::format_number(c.receivers_m.front());
    std::string expected;
    const auto* st = &r.studies.at(main);
    if (st->soil && st->soil->layers.size() > 1) {
      const auto& l = st->soil->layers.front();
      expected = "c_P/4d = " + report_number(l.pressure_speed_m_s() / (4 * l.thickness_m)) + " Hz";
    }
    const auto* fv = find_metric(rows, "velocity_peak_" + d + "m_hz", mn, 0);
    md << "| peak of the ground velocity spectrum at " << d << " m (" << mn << ") | ≈ 26 Hz | " << expected << " | "
       << spread(fv) << " Hz | " << spread(find_metric(rows, "velocity_peak_" + d + "m_hz", mn, 0, true)) << " Hz |";
    row_end(near_relative(fv, 26.0, 0.10));
    const auto* se_p = find_metric(rows, "ppv_exponent_se", mn, 0);
    const auto* se_k = find_metric(rows, "kb_exponent_se", mn, 0);
    const auto* np = find_metric(rows, "ppv_exponent", mn, 0);
    const auto* nk = find_metric(rows, "kb_exponent", mn, 0);
    md << "| attenuation PPV ∝ d^-n (" << mn << ") | n ≈ 0.7 | | " << spread(np)
       << (se_p ? ", fit se " + report_number(se_p->summary.mean) : "") << " | " << spread(find_metric(rows, "ppv_exponent", mn, 0, true)) << " |";
    row_end(near_absolute(np, 0.7, 0.1, ""));
    md << "| attenuation KB_Fmax ∝ d^-n (" << mn << ") | n ≈ 0.5 | | " << spread(nk)
       << (se_k ? ", fit se " + report_number(se_k->summary.mean) : "") << " | " << spread(find_metric(rows, "kb_exponent", mn, 0, true)) << " |";
    row_end(near_absolute(nk, 0.5, 0.1, ""));
  }
  decoupling_rows(md, p, r.studies, [](const std::string& w) { std::cerr << "railvib study: warning: " << w << "\n"; }, decoupling);
  md << "\nTolerances: f_c ±5 % (the paper's 4.5 Hz has two digits, and its speed is quoted as about 300 km/h); "
        "f_a ± f_c/2 (the force spectrum has lines only at multiples of f_c, so the f_a lobe is located to half a line spacing); "
        "f_a/2 suppressed: ≤ 0.1 of the largest f_c line (−20 dB); the configuration differences by the magnitude of their mean, "
        "B−A ≈ 2 %: ±1 point (the paper's one digit), C−A > 5 %: the paper's bound itself; the 9 m spectral peak ±10 % (about half a one-third-octave band, ±11 %: "
        "the resolution a field comparison works at, coarser than reading the paper's figure, ±1 Hz); "
        "attenuation exponents ±0.1 (the paper's one decimal; compare the fit's own se); "
        "the decoupling hypothesis holds where the two routes' PPV differ by ≤ 10 % (the paper's chain then stands; docs/moving-load.md). "
        "A **differs** is a finding this run does not reproduce, not a failed run.\n\n";
}

}  // namespace railvib::campaign::report_detail
