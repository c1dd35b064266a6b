// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/analysis/plots.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <railvib/io/csv.hpp>
#include <railvib/io/gnuplot.hpp>

namespace railvib::analysis::plots {

namespace {

using io::gnuplot_quote;

std::string num(double v) { return io::format_number(v); }

// Plain-ASCII numbers with a few significant digits for legends.
std::string short_num(double v, int digits = 3) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

std::string head(const std::string& png, const std::string& title, int width = 1000, int height = 600) {
  std::ostringstream s;
  s << io::png_terminal(width, height, 11) << "set output " << gnuplot_quote(png) << "\n"
    << "set datafile separator ','\n"
    << "set title " << gnuplot_quote(title) << "\n"
    << "set grid\nset key top right box opaque\n";
  return s.str();
}


}  // namespace

std::string log_tics(double lo, double hi) {
  std::ostringstream s;
  s << "(";
  bool first = true;
  for (int e = static_cast<int>(std::floor(std::log10(lo))) - 1; e <= static_cast<int>(std::ceil(std::log10(hi))); ++e) {
    for (double m : {1.0, 2.0, 3.0, 5.0}) {
      const double v = m * std::pow(10.0, e);
      if (v < lo || v > hi) continue;
      s << (first ? "" : ", ") << "'" << short_num(v, 3) << "' " << num(v);
      first = false;
    }
  }
  s << ")";
  return first ? std::string() : s.str();
}


std::string colour(std::size_t i) {
  static const char* const palette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"};
  return std::string("rgb '") + palette[i % 7] + "'";
}

std::vector<std::array<double, 2>> max_envelope(const Spectrum& sp, double f_max_hz, std::size_t cells) {
  std::vector<std::array<double, 2>> out;
  if (cells == 0 || sp.bins() < 2) return out;
  const double width = f_max_hz / static_cast<double>(cells);
  std::size_t k = 1;
  for (std::size_t c = 0; c < cells && k < sp.bins(); ++c) {
    const double end = width * static_cast<double>(c + 1);
    std::size_t best = k;
    bool any = false;
    for (; k < sp.bins() && sp.frequency_hz(k) < end; ++k) {
      if (!any || sp.amplitude[k] > sp.amplitude[best]) best = k;
      any = true;
    }
    if (any) out.push_back({sp.frequency_hz(best), sp.amplitude[best]});
  }
  return out;
}

std::string spectrum_script(const std::string& csv, const std::string& png, const std::string& title,
                            const std::string& unit, double f_max_hz, const std::vector<std::array<double, 2>>& envelope) {
  std::ostringstream s;
  s << "# Single-sided amplitude spectrum (peak amplitude per bin, input units).\n"
    << head(png, title) << "set xlabel 'frequency [Hz]'\n"
    << "set ylabel " << gnuplot_quote("amplitude [" + unit + "]") << "\n"
    << "set xrange [0:" << num(f_max_hz) << "]\nset yrange [0:*]\n";
  if (envelope.empty()) {
    s << "# 'every ::1' leaves out the DC line (a static part, e.g. gravity in a ground force, would dwarf the rest).\n"
      << "plot " << gnuplot_quote(csv) << " skip 1 every ::1 using 1:2 with lines lw 1.5 title 'single-sided amplitude (DC not shown)'\n";
  } else {
    s << "# The largest line of each of " << envelope.size() << " frequency cells of " << csv
      << " (DC left out), so that gnuplot draws\n# a few thousand points, not every line; to draw them all:\n"
      << "#   plot " << gnuplot_quote(csv) << " skip 1 every ::1 using 1:2 with lines\n$envelope << EOD\n";
    for (const auto& p : envelope) s << num(p[0]) << "," << num(p[1]) << "\n";
    s << "EOD\nplot $envelope using 1:2 with lines lw 1.5 title 'single-sided amplitude (DC not shown)'\n";
  }
  return s.str();
}

std::string third_octave_script(const std::string& csv, const std::string& png, const std::string& title,
                                const std::string& level_label) {
  std::ostringstream s;
  s << "# One-third-octave band levels (IEC 61260-1 base 10); x labels are nominal mid-band frequencies.\n"
    << head(png, title) << "set xlabel 'one-third-octave band, nominal mid-band frequency [Hz]'\n"
    << "set ylabel " << gnuplot_quote("band level [" + level_label + "]") << "\n"
    << "set style fill solid 0.6 border -1\nset boxwidth 0.8\nset xtics rotate by -45 nomirror\n"
    << "set yrange [*:*]\n"
    << "plot " << gnuplot_quote(csv) << " skip 1 using 0:3:xtic(sprintf('%g', $6)) with boxes lc rgb '#3060a0' title 'band level'\n";
  return s.str();
}

std::string kb_script(const std::string& csv, const std::string& png, const std::string& title, double kb_fmax,
                      double kb_fmax_time_s, std::size_t every) {
  std::ostringstream s;
  s << "# DIN 4150-2 weighted severity KB_F(t), tau = 0.125 s, from the velocity in mm/s.\n"
    << head(png, title) << "set xlabel 'time [s]'\nset ylabel 'KB_F [-]'\nset yrange [0:*]\n"
    << "plot " << gnuplot_quote(csv) << " skip 1 every " << std::max<std::size_t>(every, 1)
    << " using 1:2 with lines lw 1.5 title 'KB_F(t)', \\\n"
    << "     '+' using (" << num(kb_fmax_time_s) << "):(" << num(kb_fmax) << ") every ::0::0 with points pt 7 ps 1.5 lc rgb 'red' title "
    << gnuplot_quote("KB_Fmax = " + short_num(kb_fmax, 4)) << "\n";
  return s.str();
}

std::string attenuation_script(const std::string& csv, const std::string& png, const std::string& title,
                               const std::vector<AttenuationSeries>& series, double d_min, double d_max, double y_min,
                               double y_max) {
  std::ostringstream s;
  s << "# Metrics against distance from the track, log-log, with power-law (A d^-n) and Bornitz fits.\n"
    << head(png, title) << "set logscale xy\nset xlabel 'distance from the track [m]'\nset ylabel 'metric (units in legend)'\n"
    << "set xrange [" << num(d_min / 1.25) << ":" << num(d_max * 1.25) << "]\n"
    << "set yrange [" << num(y_min / 2.5) << ":" << num(y_max * 1.6) << "]\n";
  const std::string xt = log_tics(d_min / 1.25, d_max * 1.25), yt = log_tics(y_min / 2.5, y_max * 1.6);
  if (!xt.empty()) s << "set xtics " << xt << "\n";
  if (!yt.empty()) s << "set ytics " << yt << "\n";
  s << "set key bottom left box opaque\nset samples 200\n";
  const char* colours[] = {"#1f4e9a", "#c0392b", "#2e8b57", "#8e44ad"};
  s << "plot ";
  for (std::size_t i = 0; i < series.size(); ++i) {
    const auto& a = series[i];
    const std::string c = colours[i % 4];
    const auto& p = a.power_law;
    if (i) s << ", \\\n     ";
    s << gnuplot_quote(csv) << " skip 1 using 1:" << a.column << " with points pt 7 ps 1.3 lc rgb '" << c << "' title "
      << gnuplot_quote(a.label) << ", \\\n     "
      << num(p.A) << "*x**(-(" << num(p.n) << ")) with lines lw 2 lc rgb '" << c << "' title "
      << gnuplot_quote("power law: n = " + short_num(p.n) + " +/- " + short_num(p.se_n, 2));
    if (a.has_bornitz) {
      const auto& b = a.bornitz;
      s << ", \\\n     " << num(b.A) << "*(" << num(b.d0_m) << "/x)**(" << num(b.n) << ")*exp(-(" << num(b.alpha_per_m)
        << ")*(x-(" << num(b.d0_m) << "))) with lines lw 1.5 dt 2 lc rgb '" << c << "' title "
        << gnuplot_quote("Bornitz: n = " + short_num(b.n) + (b.n_fixed ? " (fixed)" : "") +
                         ", alpha = " + short_num(b.alpha_per_m) + " 1/m");
    }
  }
  s << "\n";
  return s.str();
}

std::string comparison_script(const std::string& csv, const std::string& png, const std::string& title,
                              const std::vector<std::string>& names, std::size_t base, const std::string& unit) {
  std::ostringstream s;
  const std::size_t k = names.size();
  s << "# Configuration comparison: series (top) and relative difference to the base (bottom).\n"
    << io::png_terminal(1000, 800, 11) << "set output " << gnuplot_quote(png) << "\n"
    << "set datafile separator ','\nset grid\nset key top right box opaque\n"
    << "set multiplot layout 2,1 title " << gnuplot_quote(title) << "\n"
    << "set ylabel " << gnuplot_quote("value [" + unit + "]") << "\nplot ";
  for (std::size_t i = 0; i < k; ++i) {
    s << (i ? ", \\\n     " : "") << gnuplot_quote(csv) << " skip 1 using 1:" << i + 2 << " with lines lw 1.5 title "
      << gnuplot_quote(names[i] + (i == base ? " (base)" : ""));
  }
  s << "\nset xlabel 'time [s]'\nset ylabel " << gnuplot_quote("difference to " + names[base] + " [%]") << "\nplot ";
  bool first = true;
  for (std::size_t i = 0; i < k; ++i) {
    if (i == base) continue;
    s << (first ? "" : ", \\\n     ") << gnuplot_quote(csv) << " skip 1 using 1:($" << k + 2 + i
      << "*100) with lines lw 1.5 lc " << i + 1 << " title " << gnuplot_quote(names[i] + " vs " + names[base]);
    first = false;
  }
  s << "\nunset multiplot\n";
  return s.str();
}

std::string comparison_spectra_script(const std::string& csv, const std::string& png, const std::string& title,
                                      const std::vector<std::string>& names, const std::string& unit, double f_max_hz) {
  std::ostringstream s;
  s << "# Single-sided amplitude spectra of the compared series.\n"
    << head(png, title) << "set xlabel 'frequency [Hz]'\nset ylabel " << gnuplot_quote("amplitude [" + unit + "]") << "\n"
    << "set xrange [0:" << num(f_max_hz) << "]\n"
    << "# Log axis over five decades below the largest line above DC (DC left out: a static part would dwarf the rest).\n"
    << "stats " << gnuplot_quote(csv) << " skip 1 every ::1 using 2 nooutput\n"
    << "set logscale y\nset yrange [STATS_max*1e-5:STATS_max*2]\nset format y '%g'\nplot ";
  for (std::size_t i = 0; i < names.size(); ++i) {
    s << (i ? ", \\\n     " : "") << gnuplot_quote(csv) << " skip 1 every ::1 using 1:" << i + 2 << " with lines lw 1.5 title "
      << gnuplot_quote(names[i]);
  }
  s << "\n";
  return s.str();
}

std::string measured_script(const std::string& series_csv, const std::string& bands_csv, const std::string& png,
                            const std::string& title, const std::string& simulated_label, const std::string& measured_label,
                            const std::string& unit, const std::string& level_label) {
  std::ostringstream s;
  s << "# A measured record (resampled onto the simulation's grid and aligned) beside the simulation:\n"
    << "# time series (top), one-third-octave band levels and their difference (bottom).\n"
    << io::png_terminal(1000, 800, 11) << "set output " << gnuplot_quote(png) << "\n"
    << "set datafile separator ','\nset grid\nset key top right box opaque\n"
    << "set multiplot layout 2,1 title " << gnuplot_quote(title) << "\n"
    << "set xlabel 'time [s]'\nset ylabel " << gnuplot_quote("velocity [" + unit + "]") << "\n"
    << "set offsets 0, 0, graph 0.25, 0\n"
    << "plot " << gnuplot_quote(series_csv) << " skip 1 using 1:2 with lines lw 1.5 lc " << colour(0) << " title "
    << gnuplot_quote(simulated_label) << ", \\\n     " << gnuplot_quote(series_csv) << " skip 1 using 1:3 with lines lw 1.2 lc "
    << colour(1) << " title " << gnuplot_quote(measured_label) << "\n"
    << "set offsets 0, 0, 0, 0\nset logscale x\nset xlabel 'one-third-octave band, mid-band frequency [Hz]'\n"
    << "set ylabel " << gnuplot_quote("band level [" + level_label + "]") << "\nset y2label 'measured - simulated [dB]'\n"
    << "set y2tics\nset ytics nomirror\nset bmargin 5\nset key at screen 0.5, screen 0.01 center bottom horizontal box\n"
    << "# The labels in full are the top panel's; short ones here fit in one row below the axis.\n"
    << "plot " << gnuplot_quote(bands_csv) << " skip 1 using 1:3 with linespoints lw 1.5 pt 7 lc " << colour(0)
    << " title 'simulated', \\\n     " << gnuplot_quote(bands_csv) << " skip 1 using 1:4 with linespoints lw 1.5 pt 5 lc "
    << colour(1) << " title 'measured', \\\n     " << gnuplot_quote(bands_csv)
    << " skip 1 using 1:5 axes x1y2 with impulses lw 4 lc rgb 'gray40' title 'difference (right axis)'\n"
    << "unset multiplot\n";
  return s.str();
}

}  // namespace railvib::analysis::plots
