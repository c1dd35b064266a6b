// SPDX-License-Identifier: BSD-3-Clause
// report.md: the campaign's written results, from the statistics
// (report_statistics.cpp) and the paper's figures and findings
// (paper_figures.cpp), with the parameter table and the measured records.
#include "report_common.hpp"

namespace railvib::campaign {

std::string report_number(double v) {
  if (!std::isfinite(v)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

using namespace report_detail;

namespace {

void parameter_table(std::ostream& md, const Plan& p, const Shown& r, const ReportOptions& o) {
  md << "## Parameters and assumptions\n\n| parameter | unit |";
  for (const auto& c : p.configurations) md << " " << c.name << " |";
  md << " source |\n|---|---|";
  for (std::size_t i = 0; i < p.configurations.size(); ++i) md << "---|";
  md << "---|\n";
  std::vector<const Study*> st;
  for (std::size_t i = 0; i < p.configurations.size(); ++i) st.push_back(&r.studies.at(i));
  auto row = [&](const std::string& name, const std::string& unit, auto&& value, const std::string& source) {
    md << "| " << name << " | " << unit << " |";
    for (const auto* s : st) md << " " << value(*s) << " |";
    md << " " << source << " |\n";
  };
  auto num = [](double v) { return io::format_number(v); };
  std::string blanks;  // the cells after a row's first configuration column
  for (std::size_t i = 1; i < p.configurations.size(); ++i) blanks += " |";
  row("study file", "", [&](const Study& s) { return s.file().filename().string(); }, "campaign");
  row("sleepers (spacing)", "m", [&](const Study& s) { return s.track ? std::to_string(s.track->sleepers) + " (" + num(s.track->spacing_m) + ")" : "–"; }, "paper Table 3");
  row("transition sleepers each end", "", [&](const Study& s) { return s.track ? std::to_string(s.track->transition_sleepers) : "–"; }, "assumed (docs/track-model.md)");
  row("nominal sleepers", "", [&](const Study& s) {
    if (!s.track) return std::string("–");
    const auto [a, b] = nominal_sleepers(*s.track);
    return std::to_string(a) + "–" + std::to_string(b);
  }, "2 transition lengths clear of the ends");
  row("rail E, I, rho, A", "Pa, m⁴, kg/m³, m²", [&](const Study& s) {
    return s.track ? num(s.track->rail.E_pa) + ", " + num(s.track->rail.I_m4) + ", " + num(s.track->rail.rho_kg_m3) + ", " + num(s.track->rail.A_m2) : "–";
  }, "paper Table 3");
  row("railpad k, c", "N/m, N s/m", [&](const Study& s) { return s.track ? num(s.track->railpad.k_n_m) + ", " + num(s.track->railpad.c_ns_m) : "–"; }, "paper Table 3");
  row("ballast k, c", "N/m, N s/m", [&](const Study& s) { return s.track ? num(s.track->ballast.k_n_m) + ", " + num(s.track->ballast.c_ns_m) : "–"; }, "paper Table 3");
  row("sleeper mass; footprint", "kg; m", [&](const Study& s) {
    return s.track ? num(s.track->sleeper_mass_kg) + "; " + num(s.track->sleeper_length_m) + " × " + num(s.track->sleeper_width_m) : "–";
  }, "paper Table 3; footprint assumed");
  row("foundation", "", [&](const Study& s) {
    if (!s.foundation) return std::string("–");
    std::string t = s.foundation->model;
    for (const auto& [k, e] : s.foundation->parameters.entries()) {
      if (const auto* d = std::get_if<double>(&e.value)) t += ", " + k + " = " + num(*d);
      else if (const auto* n = std::get_if<std::int64_t>(&e.value)) t += ", " + k + " = " + std::to_string(*n);
    }
    return t;
  }, "paper Table 3 (Winkler: the CLM without coupling, assumed)");
  row("vehicle model; speed", "km/h", [&](const Study& s) {
    return s.vehicle ? std::string(s.vehicle->model == vehicle::ModelKind::A ? "A (bounce only)" : "C (bounce + pitch)") + "; " + num(s.vehicle->speed_m_s * 3.6) : "–";
  }, "paper §7");
  row("composition", "", [&](const Study& s) { return s.vehicle ? (s.vehicle->preset.empty() ? std::string("from the study") : s.vehicle->preset) + ", " + std::to_string(s.vehicle->composition.bogies.size()) + " bogies" : "–"; }, "paper Tables 1–2");
  row("Hertz constant (one wheel); wheel radius", "N/m^1.5; m", [&](const Study& s) { return s.vehicle ? num(s.vehicle->hertz_constant_n_m1_5) + "; " + num(s.vehicle->wheel_radius_m) : "–"; }, "assumed (not in the paper)");
  row("irregularity", "", [&](const Study& s) {
    if (!s.irregularity) return std::string("none");
    const auto& i = *s.irregularity;
    if (i.kind != irregularity::IrregularityConfig::Kind::fra) return std::string("profile or none");
    return "FRA class " + std::to_string(i.fra_class) + ", λ " + num(i.wavelength_min_m) + "–" + num(i.wavelength_max_m) + " m, " +
           std::to_string(i.components) + " components";
  }, "paper §7.2.1 (FRA 6); band and components assumed");
  md << "| irregularity samples | | " << p.seeds << " seeds each, from the study's seed" << std::string(p.configurations.size() > 1 ? " (paired across configurations)" : "")
     << (p.smooth ? "; plus a smooth-rail run" : "") << " |" << blanks << " campaign |\n";
  row("integrator; dt; output dt", "s", [&](const Study& s) {
    return s.simulation ? s.simulation->integrator + "; " + num(s.simulation->options.dt_s) + "; " + num(s.simulation->options.output_dt_s) : "–";
  }, "paper: Newmark-1/4");
  row("soil layers (h, E, ν, ρ, β)", "m, Pa, -, kg/m³, -", [&](const Study& s) {
    if (!s.soil) return std::string("–");
    std::string t;
    for (const auto& l : s.soil->layers)
      t += (t.empty() ? "" : "; ") + (l.thickness_m > 0 ? num(l.thickness_m) : std::string("∞")) + ", " + num(l.E_pa) + ", " + num(l.nu) + ", " + num(l.rho_kg_m3) + ", " + num(l.damping);
    return t;
  }, "paper Table 3; damping β assumed (not in the paper)");
  row("receivers", "m", [&](const Study& s) {
    std::string t;
    if (s.soil)
      for (double d : s.soil->receivers_m) t += (t.empty() ? "" : ", ") + num(d);
    return t.empty() ? std::string("–") : t;
  }, "paper Fig. 18");
  md << "| free field f_max; impulse length T_h | Hz; s | " << num(o.free_field.f_max_hz) << "; " << num(o.free_field.impulse_s)
     << " |" << blanks << " assumed (propagation/free_field.hpp) |\n\n";
}

// One measured record set beside the simulated receiver (--measured).
struct MeasuredRow {
  double receiver_m = 0;
  std::string file;
  double rate_hz = 0;
  analysis::PlacedRecord placed;
  analysis::RecordDifferences diff;
};

// The records placed on the grid of the main configuration's shown run
// (the one Figs 15-17 draw), through the resample/align code of `railvib
// analyze --compare`; a figure and two CSVs per record.
std::vector<Figure> measured_figures(const Plan& p, const Shown& r, const ReportOptions& o, const fs::path& dir,
                                     std::vector<MeasuredRow>& rows) {
  std::vector<Figure> out;
  if (o.measured.empty()) return out;
  const std::size_t main = p.configurations.size() - 1;
  const auto& c = r(p, shown(p, main, false));
  for (const auto& m : o.measured) {
    const auto it = std::find(c.receivers_m.begin(), c.receivers_m.end(), m.receiver_m);
    if (it == c.receivers_m.end() || c.velocity_m_s.size() <= static_cast<std::size_t>(it - c.receivers_m.begin())) continue;
    const auto& sim = c.velocity_m_s[static_cast<std::size_t>(it - c.receivers_m.begin())];
    const analysis::UniformGrid grid{c.time_s.empty() ? 0.0 : c.time_s.front(), c.dt_s, sim.size()};
    MeasuredRow row;
    row.receiver_m = m.receiver_m;
    row.file = m.series.file.filename().string();
    row.rate_hz = 1 / m.series.dt_s;
    try {
      row.placed = analysis::place_record(sim, grid, m.series.values, {m.series.t0_s, m.series.dt_s, m.series.values.size()});
      const auto bands = analysis::third_octave_bands_for_record(static_cast<double>(grid.n) * grid.dt_s, grid.dt_s, 1.0, 100.0);
      row.diff = analysis::record_differences(sim, row.placed.values, grid.dt_s, 1e3, bands, analysis::kVelocityReference_m_s);
    } catch (const InputError& e) {
      throw InputError({m.series.file.string(), 0, 0}, "velocity_m_s", e.what());
    }
    const std::string d = io::format_number(m.receiver_m), stem = "measured_" + d + "m";
    {
      io::CsvWriter csv(dir / (stem + ".csv"), {"time_s", "simulated", "measured"});
      for (std::size_t i = 0; i < grid.n; ++i) {
        const double v[3] = {grid.time_s(i), sim[i] * 1e3, row.placed.values[i] * 1e3};
        csv.row(v, 3);
      }
      csv.close();
      io::CsvWriter bands(dir / (stem + "_bands.csv"), {"centre_hz", "nominal_hz", "simulated_db", "measured_db", "difference_db"});
      const auto& bs = row.diff.bands_simulated;
      for (std::size_t b = 0; b < bs.bands.size(); ++b) {
        const double v[5] = {bs.bands[b].centre_hz, bs.bands[b].nominal_hz, bs.level_db[b], row.diff.bands_measured.level_db[b],
                             row.diff.bands_measured.level_db[b] - bs.level_db[b]};
        bands.row(v, 5);
      }
      bands.close();
    }
    char shift[64];
    std::snprintf(shift, sizeof shift, "%.4f", row.placed.shift_s);
    const std::string script = analysis::plots::measured_script(
        stem + ".csv", stem + "_bands.csv", stem + ".png",
        "Ground velocity at " + d + " m: simulated (" + legend(p, main) + ", first sample) beside measured",
        "simulated, " + p.configurations[main].name, "measured: " + row.file + " (" + report_number(row.rate_hz) + " Hz, shifted " + shift + " s)",
        "mm/s", "dB re 1e-9 m/s");
    out.push_back({stem, "Ground velocity at " + d + " m, simulated beside measured (" + row.file + ")", script});
    rows.push_back(std::move(row));
  }
  return out;
}

void measured_section(std::ostream& md, const Plan& p, const std::vector<MeasuredRow>& rows) {
  if (rows.empty()) return;
  const std::size_t main = p.configurations.size() - 1;
  md << "## Simulated beside measured\n\n"
        "The records of `--measured` (one per receiver, `time_s,velocity_m_s`), each resampled onto the simulation's grid "
        "(band-limited, anti-aliased below the lower Nyquist frequency) and aligned by the cross-correlation of the envelopes "
        "(docs/analysis.md, \"Measured records\"), against "
        << p.configurations[main].name << "'s first irregular sample, the run Figs 15–17 show. "
        "Differences are measured − simulated; band levels dB re 1e-9 m/s.\n\n"
        "| receiver | record | rate | shift; envelope correlation; coverage | PPV simulated / measured [mm/s] | PPV difference | "
        "KB_Fmax simulated / measured | KB_Fmax difference | largest band difference |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : rows) {
    const auto& d = row.diff;
    std::size_t worst = 0;
    for (std::size_t b = 0; b < d.bands_simulated.bands.size(); ++b) {
      if (std::abs(d.bands_measured.level_db[b] - d.bands_simulated.level_db[b]) >
          std::abs(d.bands_measured.level_db[worst] - d.bands_simulated.level_db[worst]))
        worst = b;
    }
    const double bd = d.bands_measured.level_db[worst] - d.bands_simulated.level_db[worst];
    md << "| " << io::format_number(row.receiver_m) << " m | `" << row.file << "` | " << report_number(row.rate_hz) << " Hz | "
       << report_number(row.placed.shift_s) << " s; " << report_number(row.placed.correlation) << "; "
       << report_number(100 * row.placed.coverage) << " % | " << report_number(d.ppv_simulated * 1e3) << " / "
       << report_number(d.ppv_measured * 1e3) << " | " << pct(100 * (d.ppv_measured / d.ppv_simulated - 1)) << " | "
       << report_number(d.kb_fmax_simulated) << " / " << report_number(d.kb_fmax_measured) << " | "
       << pct(100 * (d.kb_fmax_measured / d.kb_fmax_simulated - 1)) << " | " << (bd >= 0 ? "+" : "") << report_number(bd)
       << " dB at " << report_number(d.bands_simulated.bands[worst].nominal_hz) << " Hz |\n";
  }
  md << "\n";
}

}  // namespace

void write_report(const Plan& p, const CampaignResult& run, const fs::path& folder, const ReportOptions& o,
                  const std::vector<CampaignResult::Stage>& timings) {
  const RecordFn record = [&](std::size_t i) { return read_case_record(p, folder, i, o.free_field, false); };
  const auto rows = write_statistics(folder / "statistics.csv", p, record);
  const auto failed_cases = write_summary(folder / "summary.csv", p, record);
  Shown r{run, {}, {}};
  for (std::size_t i = 0; i < p.configurations.size(); ++i) {
    for (bool smooth : {false, true}) {
      const std::size_t k = index_of(p, shown(p, i, smooth));
      if (!r.cases.contains(k)) r.cases.emplace(k, read_case_record(p, folder, k, o.free_field, true));
    }
    r.studies.emplace(i, p.case_study(index_of(p, shown(p, i, false))));
  }
  const fs::path figs = folder / "figures";
  fs::create_directories(figs);
  // The time-series figures need every shown run; a failed one leaves them out.
  std::string missing;
  for (std::size_t i = 0; i < p.configurations.size(); ++i)
    for (bool smooth : {false, true})
      if (const Case* c = shown(p, i, smooth); !r(p, c).ok && missing.find(c->folder + ",") == std::string::npos) missing += c->folder + ",";
  std::vector<Figure> figures{fig09(p, r, figs)};
  if (missing.empty()) {
    for (auto& f : {fig13a(p, r, figs), fig13b(p, r, figs), fig14(p, r, figs)}) figures.push_back(f);
    for (auto& f : fig15_17(p, r, figs)) figures.push_back(std::move(f));
    if (!r(p, &p.cases.front()).receivers_m.empty()) figures.push_back(fig18(p, rows, r, figs));
  } else if (o.warn) {
    o.warn("figures 13-18 left out: the run(s) they show failed (" + missing.substr(0, missing.size() - 1) + ")");
  }
  for (auto& f : sweep_figures(p, rows, r, figs)) figures.push_back(std::move(f));
  std::vector<MeasuredRow> measured;
  if (missing.empty())
    for (auto& f : measured_figures(p, r, o, figs, measured)) figures.push_back(std::move(f));
  std::vector<fs::path> scripts;
  for (const auto& f : figures) scripts.push_back(io::write_gnuplot_script(figs, f.name, f.script));
  std::vector<std::string> failed(figures.size());
  if (o.plots) {
    parallel_for(figures.size(), worker_count(o.threads, figures.size()), Schedule::interleaved, [&](std::size_t i, int) {
      std::string why;
      if (!io::run_gnuplot(scripts[i], figs, why)) failed[i] = why;
    });
  }

  std::ofstream md(folder / "report.md");
  md << "# " << p.title << "\n\nGenerated by `railvib study " << p.file.filename().string() << "`: " << p.configurations.size()
     << " configuration(s) × " << p.points.size() << " sweep point(s), " << p.cases.size()
     << " runs in all. Every number below is computed from this run's own data (statistics.csv, summary.csv, the CSV files of each case).\n\n";
  md << o.provenance_markdown;
  md << "Configurations: ";
  for (std::size_t i = 0; i < p.configurations.size(); ++i) md << (i ? "; " : "") << "**" << legend(p, i) << "** (`" << p.configurations[i].name << "/`)";
  md << ". Differences are taken against " << p.configurations[p.reference].name << ".\n\n";
  if (!failed_cases.empty()) {
    md << "**" << failed_cases.size() << " of " << p.cases.size() << " runs failed**; they count in no statistic (summary.csv gives each one's `error`):";
    for (std::size_t i : failed_cases) md << " `" << p.cases[i].folder << "`";
    md << ".\n\n";
  }
  HypothesisOptions decoupling;
  decoupling.cache_dir = o.cache_dir;
  findings_table(md, p, rows, r, decoupling);
  measured_section(md, p, measured);
  parameter_table(md, p, r, o);
  md << "## Statistics (first sweep point)\n\n| metric | configuration | rail | n | mean | sd | min | max |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : rows) {
    if (row.point != 0) continue;
    md << "| " << row.metric << " | " << row.configuration << " | " << (row.smooth ? "smooth" : "irregular") << " | " << row.summary.n << " | "
       << report_number(row.summary.mean) << " | " << report_number(row.summary.sd) << " | " << report_number(row.summary.min) << " | "
       << report_number(row.summary.max) << " |\n";
  }
  md << "\nAll points and metrics: [statistics.csv](statistics.csv); one row per run: [summary.csv](summary.csv).\n\n## Figures\n\n";
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const auto& f = figures[i];
    md << "### " << f.title << "\n\n";
    if (o.plots && failed[i].empty()) md << "![" << f.title << "](figures/" << f.name << ".png)\n\n";
    else md << "(no PNG: " << (o.plots ? failed[i] : std::string("plots off")) << "; script figures/" << f.name << ".gp)\n\n";
    md << "Data: [figures/" << f.name << ".csv](figures/" << f.name << ".csv)\n\n";
    if (!failed[i].empty() && o.warn) o.warn(f.name + ".png not made: " + failed[i]);
  }
  md << "## Stage timings\n\n| stage | wall time [s] |\n|---|---|\n";
  for (const auto& s : timings) md << "| " << s.name << " | " << report_number(s.seconds) << " |\n";
  for (const auto& s : run.stages) md << "| " << s.name << " | " << report_number(s.seconds) << " |\n";
  md << "\nSoil transfer-function sets: " << run.free_field_models << ", of which " << run.free_field_cached
     << " read from the cache (each shared by every run on the same site and record shape).\n";
  if (!md) throw InputError({(folder / "report.md").string(), 0, 0}, "", "cannot write this file");
}

}  // namespace railvib::campaign
