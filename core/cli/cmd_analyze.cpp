// SPDX-License-Identifier: BSD-3-Clause
// railvib analyze CSV [--column NAME] -o DIR: spectrum, one-third-octave bands,
// DIN 4150-2 KB_F, PPV and levels of a time series (DESIGN §6); with several
// series, a configuration comparison or an attenuation fit against distance;
// with a measured record on another grid, that record resampled, aligned and
// differenced (record_comparison.hpp).
// Options and outputs: docs/analysis.md.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include <railvib/analysis/attenuation.hpp>
#include <railvib/analysis/comparison.hpp>
#include <railvib/analysis/din4150.hpp>
#include <railvib/analysis/metrics.hpp>
#include <railvib/analysis/plots.hpp>
#include <railvib/analysis/record_comparison.hpp>
#include <railvib/analysis/spectrum.hpp>
#include <railvib/analysis/third_octave.hpp>
#include <railvib/analysis/time_series.hpp>
#include <railvib/analysis/vibration_metrics.hpp>
#include <railvib/core/error.hpp>
#include <railvib/io/csv.hpp>
#include <railvib/io/run_output.hpp>
#include <railvib/io/gnuplot.hpp>
#include <railvib/io/output_dir.hpp>

#include "cli.hpp"

namespace railvib::cli {

namespace {

namespace an = railvib::analysis;

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(' ');
    const auto e = item.find_last_not_of(' ');
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}

struct Args {
  std::filesystem::path csv;
  std::filesystem::path output;
  std::string column;
  std::string columns;
  std::string time_column = "time_s";
  std::string unit = "m/s";
  std::string window = "rectangular";
  std::size_t nfft = 0;
  bool detrend = false;
  double band_min = 0;  // 0: chosen from the record (third_octave_bands_for_record)
  double band_max = 0;
  std::string bands = "spectrum";
  double reference = 0;
  double rms_tau = 1.0;
  double kb_cycle = an::kKbCycle_s;
  double kb_threshold = an::kKbThreshold;
  double welch_segment = 4.0;
  double welch_overlap = 0.5;
  std::vector<std::string> compare;
  std::string base;
  std::string relative = "peak";
  std::string peak = "abs";
  std::string distances;
  std::string bornitz_n = "0.5";
  std::optional<double> shift_s;
  double min_correlation = 0.5;
  bool plot = true;
  mutable bool bands_said = false;  // the automatic band range is reported once
};

// The bands asked for; an end not given (--band-min, --band-max) is chosen
// from the record within 1–250 Hz (third_octave_bands_for_record) and said
// on stdout. A given end is kept as asked (a record too short for it is an error).
std::vector<an::Band> bands_of(const an::TimeSeries& s, const Args& a) {
  if (a.band_min > 0 && a.band_max > 0) return an::third_octave_bands(a.band_min, a.band_max);
  const double lo = a.band_min > 0 ? a.band_min : 1.0, hi = a.band_max > 0 ? a.band_max : 250.0;
  const auto fitting = an::third_octave_bands_for_record(s.duration_s(), s.dt_s, lo, hi);
  std::vector<an::Band> b;
  for (const auto& band : an::third_octave_bands(lo, hi)) {
    const bool low_ok = a.band_min > 0 || band.index >= fitting.front().index;
    const bool high_ok = a.band_max > 0 || band.index <= fitting.back().index;
    if (low_ok && high_ok) b.push_back(band);
  }
  if (!a.bands_said) {
    std::cout << "bands: " << io::format_number(b.front().nominal_hz) << "-" << io::format_number(b.back().nominal_hz)
              << " Hz, " << (a.band_min > 0 ? "the lowest as asked" : "the lowest chosen from the record")
              << (a.band_max > 0 ? ", the highest as asked" : ", the highest chosen from the record") << " ("
              << io::format_number(s.duration_s()) << " s at " << io::format_number(1 / s.dt_s)
              << " Hz: lowest band with duration x bandwidth >= 1, highest below Nyquist; --band-min/--band-max to choose)\n";
  }
  a.bands_said = true;
  return b;
}

// Rates from rounded time stamps (2047.99988 Hz) read better to 6 digits.
std::string hz6(double dt_s) {
  std::ostringstream o;
  o.precision(6);
  o << 1 / dt_s;
  return o.str();
}

std::vector<std::string> header_of(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw InputError({file.string(), 0, 0}, "", "no such file");
  if (io::is_npz(file)) return io::read_table(file).names;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return split_list(line);
}


double parse_double(const std::string& s, const std::string& option) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || s.empty()) throw po::error("--" + option + ": not a number: '" + s + "'");
  return v;
}

// Library functions report bad arguments as InputErrors without a location;
// for the user they are errors in this file's column.
template <class F>
auto in_column(const an::TimeSeries& s, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    if (!e.where().empty()) throw;
    throw InputError({s.file.string(), 0, 0}, s.name, e.what());
  }
}

struct Unit {
  bool velocity = false;
  double to_mm_s = 1;       // factor to mm/s for KB
  double reference = 1;     // default level reference in the column's units
  std::string level_label;  // "dB re 1e-09 m/s"
};

Unit unit_of(const Args& a) {
  Unit u;
  if (a.unit == "m/s") {
    u = {true, 1e3, an::kVelocityReference_m_s, ""};
  } else if (a.unit == "mm/s") {
    u = {true, 1.0, an::kVelocityReference_m_s * 1e3, ""};
  } else {
    u = {false, 1.0, 1.0, ""};
  }
  if (a.reference != 0) {
    if (!(a.reference > 0)) throw po::error("--reference must be > 0");
    u.reference = a.reference;
  }
  u.level_label = "dB re " + io::format_number(u.reference) + " " + a.unit;
  return u;
}

// The single-series analysis of DESIGN §6.
void analyse_one(const an::TimeSeries& s, const Args& a, const Unit& u, io::OutputDir& out) {
  const double dt = s.dt_s;
  an::SpectrumOptions so;
  so.window = an::parse_window(a.window);
  so.n_fft = a.nfft;
  so.remove_mean = a.detrend;
  const auto bands = in_column(s, [&] { return bands_of(s, a); });
  const an::Spectrum sp = in_column(s, [&] { return an::spectrum(s.values, dt, so); });
  const an::BandLevels bl = in_column(s, [&] {
    if (a.bands == "filter-bank") return an::third_octave_filter_bank(s.values, dt, bands, u.reference);
    return an::third_octave_from_spectrum(sp, bands, u.reference);
  });

  {
    io::CsvWriter csv(out.file("spectrum.csv"), {"frequency_hz", "amplitude", "fourier_abs_unit_s"});
    for (std::size_t k = 0; k < sp.bins(); ++k) {
      const double row[3] = {sp.frequency_hz(k), sp.amplitude[k], sp.fourier_abs[k]};
      csv.row(row, 3);
    }
    csv.close();
  }
  {
    io::CsvWriter csv(out.file("third_octave.csv"), {"centre_hz", "rms", "level_db", "lower_hz", "upper_hz", "nominal_hz"});
    for (std::size_t b = 0; b < bl.bands.size(); ++b) {
      const auto& band = bl.bands[b];
      const double row[6] = {band.centre_hz, bl.rms[b], bl.level_db[b], band.lower_hz, band.upper_hz, band.nominal_hz};
      csv.row(row, 6);
    }
    csv.close();
  }
  {
    an::WelchOptions wo;
    const auto seg = static_cast<std::size_t>(std::llround(a.welch_segment / dt));
    wo.segment = std::clamp<std::size_t>(seg, 2, s.values.size());
    wo.overlap = a.welch_overlap;
    const an::Psd psd = in_column(s, [&] { return an::welch_psd(s.values, dt, wo); });
    io::CsvWriter csv(out.file("psd.csv"), {"frequency_hz", "psd_unit2_per_hz"});
    for (std::size_t k = 0; k < psd.psd.size(); ++k) {
      const double row[2] = {psd.frequency_hz(k), psd.psd[k]};
      csv.row(row, 2);
    }
    csv.close();
  }

  std::vector<std::pair<std::string, double>> metrics;
  const double peak = an::peak_abs(s.values);
  const double r = an::rms(s.values);
  const auto run = in_column(s, [&] { return an::running_rms(s.values, dt, a.rms_tau); });
  const double run_max = *std::max_element(run.begin(), run.end());
  std::size_t k_peak = 1;
  for (std::size_t k = 1; k < sp.bins(); ++k) {
    if (sp.amplitude[k] > sp.amplitude[k_peak]) k_peak = k;
  }
  metrics.emplace_back(u.velocity ? "ppv" : "peak", peak);
  if (u.velocity) metrics.emplace_back("peak", peak);
  metrics.emplace_back("rms", r);
  metrics.emplace_back("level_db", an::level_db(r, u.reference));
  metrics.emplace_back("max_running_rms", run_max);
  metrics.emplace_back("max_running_level_db", an::level_db(run_max, u.reference));
  metrics.emplace_back("running_rms_tau_s", a.rms_tau);
  if (u.velocity) {
    const double to_m_s = 1e-3 * u.to_mm_s;
    metrics.emplace_back("vdb", an::velocity_level_vdb(r * to_m_s));
    metrics.emplace_back("max_running_vdb", an::velocity_level_vdb(run_max * to_m_s));
  }
  metrics.emplace_back("peak_frequency_hz", sp.frequency_hz(k_peak));
  metrics.emplace_back("samples", static_cast<double>(s.values.size()));
  metrics.emplace_back("dt_s", dt);
  metrics.emplace_back("duration_s", s.duration_s());

  an::KbResult kb;
  if (u.velocity) {
    std::vector<double> v_mm_s(s.values);
    for (double& v : v_mm_s) v *= u.to_mm_s;
    an::KbOptions ko;
    ko.cycle_s = a.kb_cycle;
    ko.threshold = a.kb_threshold;
    kb = in_column(s, [&] { return an::din4150_kb(v_mm_s, dt, ko); });
    io::CsvWriter csv(out.file("kb.csv"), {"time_s", "kb_f"});
    for (std::size_t i = 0; i < kb.kb_f.size(); ++i) {
      const double row[2] = {s.t0_s + static_cast<double>(i) * dt, kb.kb_f[i]};
      csv.row(row, 2);
    }
    csv.close();
    io::CsvWriter cyc(out.file("kb_cycles.csv"), {"cycle", "start_s", "kb_fti"});
    for (std::size_t i = 0; i < kb.kb_fti.size(); ++i) {
      const double row[3] = {static_cast<double>(i), s.t0_s + static_cast<double>(i) * a.kb_cycle, kb.kb_fti[i]};
      cyc.row(row, 3);
    }
    cyc.close();
    metrics.emplace_back("kb_fmax", kb.kb_fmax);
    metrics.emplace_back("kb_fmax_time_s", s.t0_s + kb.kb_fmax_time_s);
    metrics.emplace_back("kb_ftm", kb.kb_ftm);
    metrics.emplace_back("kb_cycles", static_cast<double>(kb.kb_fti.size()));
  }
  {
    io::CsvWriter csv(out.file("metrics.csv"), {"metric", "value"});
    for (const auto& [name, value] : metrics) csv.row(name, {value});
    csv.close();
  }

  if (a.plot) {
    const std::string what = s.name + " (" + s.file.filename().string() + ")";
    const double f_plot = bands.back().upper_hz;
    plot(out, "analyze", "spectrum", an::plots::spectrum_script("spectrum.csv", "spectrum.png", "Amplitude spectrum of " + what, a.unit,
                                                     f_plot, sp.bins() > 20000 ? an::plots::max_envelope(sp, f_plot, 4000)
                                                                               : std::vector<std::array<double, 2>>{}));
    plot(out, "analyze", "third_octave",
         an::plots::third_octave_script("third_octave.csv", "third_octave.png",
                                        "One-third-octave bands of " + what + (a.bands == "filter-bank" ? " (filter bank)" : ""),
                                        u.level_label));
    if (u.velocity) {
      // Draw ≤ ~20 000 points, never coarser than τ/4.
      const auto coarsest = static_cast<std::size_t>(std::max(1.0, std::floor(an::kKbTau_s / (4 * dt))));
      const std::size_t every = std::clamp<std::size_t>((kb.kb_f.size() + 19999) / 20000, 1, coarsest);
      plot(out, "analyze", "kb", an::plots::kb_script("kb.csv", "kb.png", "DIN 4150-2 weighted severity of " + what, kb.kb_fmax,
                                           s.t0_s + kb.kb_fmax_time_s, every));
    }
  }
  std::cout << s.name << ": " << s.values.size() << " samples, dt = " << dt << " s; " << (u.velocity ? "PPV" : "peak")
            << " = " << peak << " " << a.unit;
  if (u.velocity) std::cout << ", KB_Fmax = " << kb.kb_fmax << ", KB_FTm = " << kb.kb_ftm;
  std::cout << "\n";
}

void compare(const std::vector<an::TimeSeries>& all, const Args& a, io::OutputDir& out) {
  std::vector<std::vector<double>> values;
  std::vector<std::string> names;
  std::map<std::string, int> seen;
  for (const auto& s : all) ++seen[s.name];
  for (const auto& s : all) {
    values.push_back(s.values);
    names.push_back(seen[s.name] > 1 ? s.file.stem().string() + ":" + s.name : s.name);
  }
  an::ComparisonOptions co;
  co.peak = an::parse_peak_kind(a.peak);
  co.relative = an::parse_relative_to(a.relative);
  co.spectrum.window = an::parse_window(a.window);
  co.spectrum.remove_mean = a.detrend;
  if (!a.base.empty()) {
    auto it = std::find(names.begin(), names.end(), a.base);
    if (it == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw po::error("--base '" + a.base + "' is none of the compared series (" + list + ")");
    }
    co.base = static_cast<std::size_t>(it - names.begin());
  }
  const an::TimeSeries& first = all.front();
  const auto c = in_column(first, [&] { return an::compare_series(values, names, first.dt_s, co); });

  const std::size_t k = names.size();
  std::vector<std::string> header{"time_s"};
  for (const auto& n : names) header.push_back(n);
  for (const auto& n : names) header.push_back("rel_" + n);
  io::CsvWriter csv(out.file("comparison.csv"), header);
  std::vector<double> row(2 * k + 1);
  for (std::size_t i = 0; i < values[0].size(); ++i) {
    row[0] = first.t0_s + static_cast<double>(i) * first.dt_s;
    for (std::size_t j = 0; j < k; ++j) {
      row[1 + j] = values[j][i];
      row[1 + k + j] = c.series[j].relative[i];
    }
    csv.row(row);
  }
  csv.close();
  io::CsvWriter peaks(out.file("comparison_peaks.csv"),
                      {"series", "peak", "peak_time_s", "peak_relative", "at_base_peak_relative"});
  for (const auto& s : c.series) {
    peaks.row(s.name, {s.peak, first.t0_s + s.peak_time_s, s.peak_relative, s.at_base_peak_relative});
  }
  peaks.close();
  std::vector<std::string> sh{"frequency_hz"};
  for (const auto& n : names) sh.push_back("amplitude_" + n);
  io::CsvWriter spc(out.file("comparison_spectra.csv"), sh);
  std::vector<double> srow(k + 1);
  for (std::size_t b = 0; b < c.series[0].spectrum.bins(); ++b) {
    srow[0] = c.series[0].spectrum.frequency_hz(b);
    for (std::size_t j = 0; j < k; ++j) srow[1 + j] = c.series[j].spectrum.amplitude[b];
    spc.row(srow);
  }
  spc.close();
  if (a.plot) {
    plot(out, "analyze", "comparison",
         an::plots::comparison_script("comparison.csv", "comparison.png", "Comparison with " + names[c.base], names, c.base,
                                      a.unit));
    plot(out, "analyze", "comparison_spectra",
         an::plots::comparison_spectra_script("comparison_spectra.csv", "comparison_spectra.png",
                                              "Single-sided amplitude spectra (DC not shown)", names, a.unit,
                                              a.band_max > 0 ? a.band_max : std::min(250.0, 0.5 / first.dt_s)));
  }
  for (const auto& s : c.series) {
    std::cout << "compare " << s.name << " vs " << names[c.base] << ": peak " << s.peak << " " << a.unit << " ("
              << 100 * s.peak_relative << " %)\n";
  }
}

// A record on another grid (a measurement): resampled onto the simulation's
// grid, placed in time (--shift, or the envelope correlation), and its PPV,
// KB_Fmax and band levels set beside the simulation's (measured_*.csv and
// measured.png). Returns it on the simulation's grid for the comparison.
an::TimeSeries compare_measured(const an::TimeSeries& sim, const an::TimeSeries& rec, const Args& a, const Unit& u,
                                io::OutputDir& out) {
  if (!u.velocity) throw po::error("--compare with a record on another time grid compares velocities (PPV, KB_Fmax): give --unit m/s or mm/s");
  an::PlacementOptions placement;
  placement.shift_s = a.shift_s;
  placement.alignment.min_correlation = a.min_correlation;
  const an::UniformGrid grid{sim.t0_s, sim.dt_s, sim.values.size()};
  const an::UniformGrid from{rec.t0_s, rec.dt_s, rec.values.size()};
  const an::PlacedRecord p = in_column(rec, [&] { return an::place_record(sim.values, grid, rec.values, from, placement); });
  const auto bands = in_column(sim, [&] { return bands_of(sim, a); });
  const auto d = in_column(rec, [&] { return an::record_differences(sim.values, p.values, sim.dt_s, u.to_mm_s, bands, u.reference); });
  const std::string sim_label = "simulated: " + sim.file.filename().string() + ":" + sim.name;
  const std::string rec_label = "measured: " + rec.file.filename().string() + " (" + hz6(rec.dt_s) + " Hz, shifted " +
                                io::format_number(std::round(p.shift_s * 1e4) / 1e4) + " s)";
  {
    io::CsvWriter csv(out.file("measured.csv"), {"time_s", "simulated", "measured"});
    for (std::size_t i = 0; i < grid.n; ++i) {
      const double row[3] = {grid.time_s(i), sim.values[i], p.values[i]};
      csv.row(row, 3);
    }
    csv.close();
  }
  {
    io::CsvWriter csv(out.file("measured_differences.csv"), {"metric", "simulated", "measured", "difference", "relative_difference"});
    const std::pair<const char*, std::pair<double, double>> rows[] = {{"ppv", {d.ppv_simulated, d.ppv_measured}},
                                                                      {"kb_fmax", {d.kb_fmax_simulated, d.kb_fmax_measured}}};
    for (const auto& [name, v] : rows) csv.row(name, {v.first, v.second, v.second - v.first, (v.second - v.first) / v.first});
    csv.close();
  }
  {
    io::CsvWriter csv(out.file("measured_bands.csv"), {"centre_hz", "nominal_hz", "simulated_db", "measured_db", "difference_db"});
    for (std::size_t b = 0; b < bands.size(); ++b) {
      const double ls = d.bands_simulated.level_db[b], lm = d.bands_measured.level_db[b];
      const double row[5] = {bands[b].centre_hz, bands[b].nominal_hz, ls, lm, lm - ls};
      csv.row(row, 5);
    }
    csv.close();
  }
  {
    io::CsvWriter csv(out.file("measured_alignment.csv"), {"quantity", "value"});
    csv.row("shift_s", {p.shift_s});
    csv.row("aligned_by_envelope_correlation", {p.aligned ? 1.0 : 0.0});
    csv.row("envelope_correlation", {p.correlation});
    csv.row("record_t0_s", {rec.t0_s});
    csv.row("record_dt_s", {rec.dt_s});
    csv.row("record_samples", {static_cast<double>(rec.values.size())});
    csv.row("antialiasing_stop_hz", {p.stop_hz});
    csv.row("coverage", {p.coverage});
    csv.close();
  }
  if (a.plot) {
    plot(out, "analyze", "measured",
         an::plots::measured_script("measured.csv", "measured_bands.csv", "measured.png",
                                    "Measured record beside the simulation (resampled, anti-aliased below " +
                                        io::format_number(std::round(p.stop_hz)) + " Hz, aligned)",
                                    sim_label, rec_label, a.unit, u.level_label));
  }
  std::cout << "measured " << rec.name << " (" << rec.file.string() << ", " << rec.values.size() << " samples at "
            << hz6(rec.dt_s) << " Hz) on the simulation's grid: shift " << p.shift_s << " s"
            << (p.aligned ? " (envelope correlation " + io::format_number(std::round(p.correlation * 1000) / 1000) + ")"
                          : std::string(" (given)"))
            << ", coverage " << std::round(p.coverage * 1000) / 10 << " %; PPV " << d.ppv_measured << " vs simulated "
            << d.ppv_simulated << " " << a.unit << ", KB_Fmax " << d.kb_fmax_measured << " vs " << d.kb_fmax_simulated << "\n";
  if (p.coverage < 0.999) {
    std::cerr << "railvib analyze: warning: the measured record covers " << std::round(p.coverage * 1000) / 10
              << " % of the simulation's span; it is taken as 0 elsewhere\n";
  }
  an::TimeSeries placed;
  placed.file = rec.file;
  placed.name = "measured:" + rec.file.stem().string();
  placed.t0_s = sim.t0_s;
  placed.dt_s = sim.dt_s;
  placed.values = p.values;
  return placed;
}

void attenuation(const std::vector<an::TimeSeries>& all, const std::vector<double>& d, const Args& a, const Unit& u,
                 io::OutputDir& out) {
  if (!u.velocity) throw po::error("--distances fits PPV and KB_Fmax: needs a velocity --unit (m/s or mm/s)");
  if (d.size() != all.size()) {
    throw po::error("--distances gives " + std::to_string(d.size()) + " distances for " + std::to_string(all.size()) +
                    " columns");
  }
  std::vector<double> ppv, kbf;
  for (const auto& s : all) {
    const auto m = in_column(s, [&] { return an::vibration_metrics(s.values, s.dt_s, u.to_mm_s); });
    ppv.push_back(m.ppv * u.to_mm_s);  // the unit's factor scales the peak exactly (rounding is monotone)
    kbf.push_back(m.kb_fmax);
  }
  an::BornitzOptions bo;
  if (a.bornitz_n != "free") bo.fixed_n = parse_double(a.bornitz_n, "bornitz-n");
  const an::TimeSeries& first = all.front();
  io::CsvWriter pts(out.file("attenuation.csv"), {"distance_m", "ppv_mm_s", "kb_fmax"});
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double row[3] = {d[i], ppv[i], kbf[i]};
    pts.row(row, 3);
  }
  pts.close();
  io::CsvWriter fits(out.file("attenuation_fits.csv"), {"fit", "A", "se_A", "n", "se_n", "alpha_1_per_m",
                                                        "se_alpha_1_per_m", "d0_m"});
  std::vector<an::plots::AttenuationSeries> ps;
  const std::pair<const char*, const std::vector<double>*> metrics[] = {{"ppv", &ppv}, {"kb_fmax", &kbf}};
  int column = 2;
  for (const auto& [name, y] : metrics) {
    an::plots::AttenuationSeries p;
    p.label = std::string(name) == "ppv" ? "PPV [mm/s]" : "KB_Fmax [-]";
    p.column = column++;
    p.power_law = in_column(first, [&] { return an::fit_power_law(d, *y); });
    fits.row(std::string(name) + "_power_law", {p.power_law.A, p.power_law.se_A, p.power_law.n, p.power_law.se_n, 0, 0, 1});
    std::cout << name << " ~ " << p.power_law.A << " d^-" << p.power_law.n << " (se " << p.power_law.se_n << ")\n";
    if (d.size() > (bo.fixed_n ? 2u : 3u)) {
      try {
        p.bornitz = an::fit_bornitz(d, *y, bo);
        p.has_bornitz = true;
        const auto& b = p.bornitz;
        fits.row(std::string(name) + "_bornitz", {b.A, b.se_A, b.n, b.se_n, b.alpha_per_m, b.se_alpha_per_m, b.d0_m});
      } catch (const NumericalError& e) {
        std::cerr << "railvib analyze: warning: " << name << ": " << e.what() << "\n";
      }
    }
    ps.push_back(p);
  }
  fits.close();
  if (a.plot) {
    const auto [dmin, dmax] = std::minmax_element(d.begin(), d.end());
    double ymin = ppv[0], ymax = ppv[0];
    for (const auto* y : {&ppv, &kbf}) {
      ymin = std::min(ymin, *std::min_element(y->begin(), y->end()));
      ymax = std::max(ymax, *std::max_element(y->begin(), y->end()));
    }
    plot(out, "analyze", "attenuation", an::plots::attenuation_script("attenuation.csv", "attenuation.png",
                                                           "Attenuation with distance from the track: " + first.file.filename().string(),
                                                           ps, *dmin, *dmax, ymin, ymax));
  }
}

}  // namespace

int run_analyze(int argc, char** argv) {
  po::options_description options("options");
  po::positional_options_description positional;
  Args a;
  options.add_options()
    ("csv", po::value<std::filesystem::path>(&a.csv)->required(), "input time series, CSV or .npz (by its extension): a uniform time column and value columns")
    ("output,o", po::value<std::filesystem::path>(&a.output)->default_value("analyze-out"),
     "output folder; written only when the command succeeds")
    ("column,c", po::value<std::string>(&a.column), "column to analyse (default: the first of --columns)")
    ("columns", po::value<std::string>(&a.columns), "several columns, comma-separated: compared (or fitted with --distances)")
    ("time-column", po::value<std::string>(&a.time_column)->default_value("time_s"), "name of the time column [s]")
    ("unit", po::value<std::string>(&a.unit)->default_value("auto"),
     "units of the values: m/s, mm/s (velocity: KB_F, PPV, VdB) or any other label (e.g. N: spectra and levels only); "
     "auto: N for railvib's force columns (sleeper_*, wheelset_*, *_n), mm/s for *_mm_s, else m/s")
    ("window", po::value<std::string>(&a.window)->default_value("rectangular"), "spectral window: rectangular or hann")
    ("nfft", po::value<std::size_t>(&a.nfft)->default_value(0), "zero-pad the spectrum to this many points (0: none)")
    ("detrend", po::bool_switch(&a.detrend), "remove the mean before the spectrum")
    ("band-min", po::value<double>(&a.band_min)->default_value(0, "auto"),
     "lowest one-third-octave band, nominal [Hz] (auto: the lowest of 1-250 Hz the record's length supports)")
    ("band-max", po::value<double>(&a.band_max)->default_value(0, "auto"),
     "highest one-third-octave band, nominal [Hz] (auto: the highest of 1-250 Hz below Nyquist)")
    ("bands", po::value<std::string>(&a.bands)->default_value("spectrum"), "band RMS from the 'spectrum' or a 'filter-bank'")
    ("reference", po::value<double>(&a.reference)->default_value(0),
     "level reference in the column's units (0: 1e-9 m/s for velocity, 1 otherwise)")
    ("rms-tau", po::value<double>(&a.rms_tau)->default_value(1.0), "time constant of the running RMS metric [s]")
    ("kb-cycle", po::value<double>(&a.kb_cycle)->default_value(an::kKbCycle_s), "DIN 4150-2 cycle for KB_FTi [s]")
    ("kb-threshold", po::value<double>(&a.kb_threshold)->default_value(an::kKbThreshold), "KB_FTi at or below this count as 0")
    ("welch-segment", po::value<double>(&a.welch_segment)->default_value(4.0), "Welch PSD segment length [s] (clipped to the record)")
    ("welch-overlap", po::value<double>(&a.welch_overlap)->default_value(0.5), "Welch segment overlap fraction [0, 1)")
    ("compare", po::value<std::vector<std::string>>(&a.compare)->composing(),
     "add FILE or FILE:COLUMN to the comparison (COLUMN: --column, else the file's only value column); repeatable. "
     "A record on another time grid (a measurement: other rate, other start) is resampled onto this one "
     "(anti-aliased) and aligned (envelope cross-correlation, or --shift); measured*.csv give the differences")
    ("shift", po::value<double>()->notifier([&](double v) { a.shift_s = v; }),
     "place the measured --compare record at t + SECONDS on the simulation's time axis instead of aligning it")
    ("min-correlation", po::value<double>(&a.min_correlation)->default_value(0.5),
     "alignment: the least envelope correlation accepted as a peak")
    ("base", po::value<std::string>(&a.base), "base series of the comparison (default: the first)")
    ("relative", po::value<std::string>(&a.relative)->default_value("peak"),
     "relative difference over the base's 'peak' or its 'instantaneous' value")
    ("peak", po::value<std::string>(&a.peak)->default_value("abs"), "peak of a series: abs (max |x|), max or min")
    ("distances", po::value<std::string>(&a.distances),
     "with --columns: distance of each column's receiver [m]; fits PPV and KB_Fmax against distance")
    ("bornitz-n", po::value<std::string>(&a.bornitz_n)->default_value("0.5"),
     "geometric exponent of the Bornitz fit, or 'free' to fit it")
    ("no-plot", po::bool_switch()->notifier([&](bool v) { a.plot = !v; }), "skip the PNG plots");
  positional.add("csv", 1);
  if (!parse(argc, argv, "railvib analyze FILE.csv|FILE.npz [--column NAME] [-o DIR] [--compare MEASURED.csv [--shift S]] [options]",
             "Signal metrics of a time series: single-sided amplitude spectrum (spectrum.csv),\n"
             "Welch PSD (psd.csv), one-third-octave bands IEC 61260-1 (third_octave.csv), DIN 4150-2\n"
             "KB_F(t) (kb.csv, kb_cycles.csv; from the velocity in mm/s), PPV, RMS, levels, KB_Fmax,\n"
             "KB_FTm (metrics.csv), PNG plots. Several series (--columns, --compare): comparison\n"
             "against --base (comparison*.csv). --columns with --distances: PPV and KB_Fmax against\n"
             "distance with power-law and Bornitz fits (attenuation*.csv). A --compare record on\n"
             "another time grid (a measurement) is resampled onto this one, aligned, and its PPV,\n"
             "KB_Fmax and band levels set beside the simulation's (measured*.csv, measured.png).\n"
             "See docs/analysis.md.",
             options, positional)) {
    return 0;
  }
  if (a.column.empty() && a.columns.empty()) {
    // The first value column (e.g. receiver_9m of ground_velocity.csv).
    for (const auto& n : header_of(a.csv)) {
      if (n != a.time_column) {
        a.column = n;
        break;
      }
    }
    if (a.column.empty()) throw InputError({a.csv.string(), 1, 1}, a.time_column, "no value column besides the time column");
    std::cout << "column: " << a.column << " (the first value column; --column to choose)\n";
  }
  if (a.bands != "spectrum" && a.bands != "filter-bank") throw po::error("--bands must be spectrum or filter-bank");
  try {
    (void)an::parse_window(a.window);
    (void)an::parse_peak_kind(a.peak);
    (void)an::parse_relative_to(a.relative);
  } catch (const InputError& e) {
    throw po::error(e.what());
  }
  if (a.unit == "auto") {
    if (a.column.empty() && split_list(a.columns).empty()) throw po::error("--columns: no column named");
    const std::string c = a.column.empty() ? split_list(a.columns).front() : a.column;
    auto ends = [&](const std::string& e) { return c.size() >= e.size() && c.compare(c.size() - e.size(), e.size(), e) == 0; };
    a.unit = c.starts_with("sleeper_") || c.starts_with("wheelset_") || ends("_n") ? "N" : ends("_mm_s") ? "mm/s" : "m/s";
    std::cout << "unit: " << a.unit << " (from the column name " << c << "; --unit to choose)\n";
  }
  const Unit u = unit_of(a);

  std::vector<std::string> cols = split_list(a.columns);
  if (a.column.empty() && !cols.empty()) a.column = cols.front();
  if (std::find(cols.begin(), cols.end(), a.column) == cols.end()) cols.insert(cols.begin(), a.column);
  std::vector<an::TimeSeries> series = an::read_time_series(a.csv, cols, a.time_column);
  // Records on the primary's grid are compared sample for sample; one on
  // another grid (a measurement) is resampled and aligned first.
  std::vector<an::TimeSeries> off_grid;
  for (const auto& spec : a.compare) {
    std::filesystem::path file = spec;
    std::string col;
    const auto colon = spec.rfind(':');
    if (colon != std::string::npos && !std::filesystem::exists(spec)) {
      file = spec.substr(0, colon);
      col = spec.substr(colon + 1);
    }
    if (col.empty()) {
      // --column, else the file's only value column (a measured record: time_s,velocity_m_s).
      const auto names = header_of(file);
      std::vector<std::string> values;
      for (const auto& n : names)
        if (n != a.time_column) values.push_back(n);
      col = std::find(names.begin(), names.end(), a.column) != names.end() || values.size() != 1 ? a.column : values.front();
    }
    // A field record's time stamps are often rounded (1/2048 s to the µs is
    // 0.1 % of a step): each step within 1 % of the first is uniform enough,
    // the step used being the mean.
    auto more = an::read_time_series(file, std::vector<std::string>{col}, a.time_column, 1e-2).front();
    const auto& ref = series.front();
    if (more.values.size() != ref.values.size() || std::abs(more.dt_s - ref.dt_s) > 1e-9 * ref.dt_s ||
        std::abs(more.t0_s - ref.t0_s) > 1e-6 * ref.dt_s) {
      off_grid.push_back(std::move(more));
      continue;
    }
    series.push_back(std::move(more));
  }
  if (off_grid.size() > 1) throw po::error("--compare: one record on another time grid (a measurement) at a time");
  if (a.shift_s && off_grid.empty()) throw po::error("--shift places a --compare record on another time grid; there is none");

  io::OutputDir out(a.output);
  const auto primary = std::find_if(series.begin(), series.end(), [&](const an::TimeSeries& s) { return s.name == a.column; });
  analyse_one(*primary, a, u, out);
  for (const auto& rec : off_grid) series.push_back(compare_measured(*primary, rec, a, u, out));
  if (!a.distances.empty()) {
    std::vector<double> d;
    for (const auto& s : split_list(a.distances)) d.push_back(parse_double(s, "distances"));
    std::vector<an::TimeSeries> receivers;
    for (const auto& c : split_list(a.columns)) {
      receivers.push_back(*std::find_if(series.begin(), series.end(), [&](const an::TimeSeries& s) { return s.name == c; }));
    }
    attenuation(receivers, d, a, u, out);
  } else if (series.size() > 1) {
    compare(series, a, out);
  }
  out.commit();
  std::cout << "analyze -> " << out.target().string() << "\n";
  return 0;
}

}  // namespace railvib::cli
