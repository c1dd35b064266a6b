// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the parts of the campaign report share (private to core/campaign):
// a figure (name, caption, gnuplot script), the cases the figures show, the
// common script head and the column/difference plots. report.cpp writes
// report.md from them; report_statistics.cpp holds the generic statistics,
// summary and sweep figures; paper_figures.cpp the paper's Figs 9-18 and
// its findings table.
#include <railvib/campaign/report.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <algorithm>
#include <functional>
#include <map>
#include <sstream>

#include <railvib/analysis/din4150.hpp>
#include <railvib/analysis/metrics.hpp>
#include <railvib/analysis/plots.hpp>
#include <railvib/analysis/record_comparison.hpp>
#include <railvib/analysis/third_octave.hpp>
#include <railvib/campaign/case_record.hpp>
#include <railvib/campaign/hypothesis.hpp>
#include <railvib/campaign/spectral_peak.hpp>
#include <railvib/core/parallel.hpp>
#include <railvib/io/csv.hpp>
#include <railvib/io/gnuplot.hpp>

namespace railvib::campaign::report_detail {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

struct Figure {
  std::string name;   ///< file stem in figures/
  std::string title;  ///< caption in report.md
  std::string script;
};

inline std::string legend(const Plan& p, std::size_t ci) {
  const auto& c = p.configurations[ci];
  return c.label == c.name ? c.name : c.name + ": " + c.label;
}

inline std::string q(const std::string& s) { return io::gnuplot_quote(s); }

// The case shown for a configuration in the figures: its first sample (at
// the first sweep point), or its smooth run when asked.
inline const Case* shown(const Plan& p, std::size_t ci, bool smooth) {
  const Case* first = nullptr;
  for (const auto& c : p.cases) {
    if (c.configuration != ci || c.point != 0) continue;
    if (!first) first = &c;
    if (c.sample.smooth == smooth) return &c;
  }
  return first;
}

inline std::size_t index_of(const Plan& p, const Case* c) { return static_cast<std::size_t>(c - p.cases.data()); }

// A case's record read back from its folder (case_record.hpp).
using RecordFn = std::function<CaseResult(std::size_t)>;

// What the figures and tables read: the run's receptances and the records
// of the cases they show, read back from the case folders with their time
// series (the few shown() gives, never one per case).
struct Shown {
  const CampaignResult& run;
  std::map<std::size_t, CaseResult> cases;  ///< by case index
  std::map<std::size_t, Study> studies;     ///< of the shown irregular case, by configuration
  const CaseResult& operator()(const Plan& p, const Case* c) const { return cases.at(index_of(p, c)); }
};

// Headroom above the curves (offsets) keeps the top-right key off them.
inline const std::string kHead = io::png_terminal(1000, 700, 10) +
                          "set datafile separator ','\nset grid\nset key top right box opaque\nset offsets 0, 0, graph 0.12, 0\n";

// Configuration i's colour, the same in every figure (analysis/plots.hpp).
inline std::string lc(std::size_t i) { return " lc " + analysis::plots::colour(i); }

// Columns side by side, each from one configuration.
inline void write_columns(const fs::path& file, const std::vector<std::string>& header, const std::vector<std::vector<double>>& columns) {
  io::CsvWriter csv(file, header);
  std::size_t n = 0;
  for (const auto& c : columns) n = std::max(n, c.size());
  std::vector<double> row(columns.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < columns.size(); ++j) row[j] = i < columns[j].size() ? columns[j][i] : NAN;
    csv.row(row);
  }
  csv.close();
}

// Columns first_col, first_col+1, … against column 1, column j in the
// colour of configuration colours[j]; titles empty: no key entries.
inline std::string plot_columns(const std::string& csv, std::size_t first_col, const std::vector<std::string>& titles,
                         const std::vector<std::size_t>& colours) {
  std::ostringstream gp;
  gp << "plot ";
  for (std::size_t j = 0; j < colours.size(); ++j) {
    gp << (j ? ", \\\n     " : "") << q(csv) << " skip 1 using 1:" << first_col + j << " with lines lw 1.5" << lc(colours[j])
       << (titles.empty() ? std::string(" notitle") : " title " + q(titles[j]));
  }
  gp << "\n";
  return gp.str();
}

// The difference of every column but the reference's (index `ref` among
// them) to it, in the configurations' colours: a panel where curves that
// overlay each other above can be told apart.
inline std::string plot_differences(const std::string& csv, std::size_t first_col, std::size_t ref, const std::vector<std::string>& names,
                             const std::vector<std::size_t>& colours) {
  std::ostringstream gp;
  gp << "plot ";
  bool any = false;
  for (std::size_t j = 0; j < colours.size(); ++j) {
    if (j == ref) continue;
    gp << (any ? ", \\\n     " : "") << q(csv) << " skip 1 using 1:($" << first_col + j << "-$" << first_col + ref
       << ") with lines lw 1.5" << lc(colours[j]) << " title " << q(names[j] + " - " + names[ref]);
    any = true;
  }
  gp << (any ? "" : "0 notitle") << "\n";
  return gp.str();
}

inline std::vector<std::size_t> all_configurations(const Plan& p) {
  std::vector<std::size_t> c(p.configurations.size());
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = i;
  return c;
}

inline std::vector<std::string> legends(const Plan& p) {
  std::vector<std::string> l;
  for (std::size_t i = 0; i < p.configurations.size(); ++i) l.push_back(legend(p, i));
  return l;
}

inline std::string spread(const MetricRow* r, double scale = 1) {
  if (!r || r->summary.n == 0) return "–";
  const auto& s = r->summary;
  if (s.n == 1) return report_number(s.mean * scale) + " (one run)";
  return report_number(s.mean * scale) + " ± " + report_number(s.sd * scale) + " [" + report_number(s.min * scale) + ", " +
         report_number(s.max * scale) + "], n = " + std::to_string(s.n);
}

// A signed percentage, rounded to whole percent ("+3 %").
inline std::string pct(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%+.0f %%", v);
  return b;
}

// --- report_statistics.cpp: statistics.csv, summary.csv, one figure per swept number.
std::vector<MetricRow> write_statistics(const fs::path& file, const Plan& p, const RecordFn& record);
std::vector<std::size_t> write_summary(const fs::path& file, const Plan& p, const RecordFn& record);
std::vector<Figure> sweep_figures(const Plan& p, const std::vector<MetricRow>& rows, const Shown& r, const fs::path& dir);

// --- paper_figures.cpp: the paper's figures (each writes its CSV into `dir`) and findings.
Figure fig09(const Plan& p, const Shown& r, const fs::path& dir);
Figure fig13a(const Plan& p, const Shown& r, const fs::path& dir);
Figure fig13b(const Plan& p, const Shown& r, const fs::path& dir);
Figure fig14(const Plan& p, const Shown& r, const fs::path& dir);
std::vector<Figure> fig15_17(const Plan& p, const Shown& r, const fs::path& dir);
Figure fig18(const Plan& p, const std::vector<MetricRow>& rows, const Shown& r, const fs::path& dir);
/// `decoupling`: the options of its decoupling-hypothesis rows (hypothesis.hpp).
void findings_table(std::ostream& md, const Plan& p, const std::vector<MetricRow>& rows, const Shown& r,
                    const HypothesisOptions& decoupling);

}  // namespace railvib::campaign::report_detail
