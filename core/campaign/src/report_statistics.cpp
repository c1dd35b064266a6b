// SPDX-License-Identifier: BSD-3-Clause
// The report's generic part: statistics.csv (campaign_metrics per configuration,
// point and rail), summary.csv (one row per case) and a figure per swept number.
#include "report_common.hpp"

namespace railvib::campaign::report_detail {

namespace {

// The points along the first sweep, the others at their first value (ascending).
std::vector<std::size_t> swept_points(const Plan& p) {
  std::vector<std::size_t> points;
  if (p.sweeps.empty()) return points;
  for (std::size_t pi = 0; pi < p.points.size(); ++pi) {
    bool rest_first = true;
    for (std::size_t k = 1; k < p.sweeps.size(); ++k) rest_first = rest_first && p.points[pi][k] == 0;
    if (rest_first) points.push_back(pi);
  }
  return points;
}

// The metrics drawn against the first sweep (those of the nearest receiver
// from `c0`, the first case).
std::vector<std::string> swept_metrics(const CaseResult& c0) {
  std::vector<std::string> metrics{"central_peak_n", "nominal_peak_n"};
  if (!c0.receivers_m.empty()) {
    metrics.push_back("ppv_" + io::format_number(c0.receivers_m.front()) + "m_m_s");
    metrics.push_back("kb_fmax_" + io::format_number(c0.receivers_m.front()) + "m");
  }
  return metrics;
}

// A table whose first cells are text: CsvWriter takes one text cell only.
class MixedCsv {
 public:
  MixedCsv(const fs::path& file, const std::vector<std::string>& header) : file_(file), out_(file) {
    for (std::size_t i = 0; i < header.size(); ++i) out_ << (i ? "," : "") << header[i];
    out_ << "\n";
  }
  void row(const std::vector<std::string>& text, const std::vector<double>& values) {
    for (std::size_t i = 0; i < text.size(); ++i) out_ << (i ? "," : "") << text[i];
    for (double v : values) out_ << ',' << io::format_number(v);
    out_ << '\n';
  }
  void close() {
    out_.close();
    if (!out_) throw InputError({file_.string(), 0, 0}, "", "writing this file failed (disk full?)");
  }

 private:
  fs::path file_;
  std::ofstream out_;
};

}  // namespace

// statistics.csv, row by row as campaign_metrics() gives them; keeps the
// rows the report reads (the first sweep point's, and the swept metrics
// along the first sweep), so its memory grows with neither the samples nor
// the other sweeps' points.
std::vector<MetricRow> write_statistics(const fs::path& file, const Plan& p, const RecordFn& record) {
  std::vector<MetricRow> kept;
  const auto along = swept_points(p);
  const auto metrics = swept_metrics(record(0));
  MixedCsv csv(file, {"metric", "configuration", "point", "rail", "n", "mean", "sd", "min", "max"});
  campaign_metrics(p, record, [&](MetricRow&& r) {
    csv.row({r.metric, r.configuration, std::to_string(r.point), r.smooth ? "smooth" : "irregular"},
            {static_cast<double>(r.summary.n), r.summary.mean, r.summary.sd, r.summary.min, r.summary.max});
    if (r.point == 0 || (std::binary_search(along.begin(), along.end(), r.point) &&
                         std::find(metrics.begin(), metrics.end(), r.metric) != metrics.end()))
      kept.push_back(std::move(r));
  });
  csv.close();
  return kept;
}

// One row per case, read back case by case (twice: the header needs the
// widest case's metrics first). Returns the cases that failed.
std::vector<std::size_t> write_summary(const fs::path& file, const Plan& p, const RecordFn& record) {
  std::vector<std::string> header{"case", "configuration"};
  for (const auto& s : p.sweeps) header.push_back(s.key);
  header.push_back("rail"), header.push_back("status"), header.push_back("error"), header.push_back("seed");
  // The metric names of the widest case (every case of a campaign has the same receivers).
  std::vector<std::string> names;
  std::vector<std::size_t> failed;
  for (std::size_t i = 0; i < p.cases.size(); ++i) {
    const CaseResult c = record(i);
    if (!c.ok) failed.push_back(i);
    const auto m = case_metrics(c);
    if (m.size() > names.size()) {
      names.clear();
      for (const auto& x : m) names.push_back(x.first);
    }
  }
  header.insert(header.end(), names.begin(), names.end());
  MixedCsv csv(file, header);
  for (std::size_t i = 0; i < p.cases.size(); ++i) {
    const auto& k = p.cases[i];
    std::vector<std::string> text{k.folder, p.configurations[k.configuration].name};
    for (std::size_t s = 0; s < p.sweeps.size(); ++s) {
      std::string v = p.sweeps[s].values[p.points[k.point][s]];
      if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'')) v = v.substr(1, v.size() - 2);  // a TOML string
      text.push_back(v);
    }
    text.push_back(k.sample.smooth ? "smooth" : "irregular");
    const CaseResult c = record(i);
    text.push_back(c.ok ? "ok" : "failed");
    text.push_back(c.error);
    std::vector<double> values{k.sample.smooth ? NAN : static_cast<double>(k.sample.seed)};
    const auto m = c.ok ? case_metrics(c) : std::vector<std::pair<std::string, double>>{};
    for (const auto& n : names) {
      double v = NAN;
      for (const auto& x : m)
        if (x.first == n) v = x.second;
      values.push_back(v);
    }
    csv.row(text, values);
  }
  csv.close();
  return failed;
}

// One figure per numeric sweep: the metric's mean ± sd over samples against the swept value.
std::vector<Figure> sweep_figures(const Plan& p, const std::vector<MetricRow>& rows, const Shown& r, const fs::path& dir) {
  std::vector<Figure> out;
  if (p.sweeps.empty() || p.sweeps.front().numbers.empty()) return out;
  const auto& sw = p.sweeps.front();
  for (const auto& m : swept_metrics(r(p, &p.cases.front()))) {
    std::vector<std::string> header{sw.key};
    std::vector<std::vector<double>> cols(1);
    const std::vector<std::size_t> points = swept_points(p);
    for (std::size_t pi : points) cols[0].push_back(sw.numbers[p.points[pi][0]]);
    std::ostringstream plot;
    for (std::size_t i = 0; i < p.configurations.size(); ++i) {
      for (bool smooth : {false, true}) {
        std::vector<double> mean, sd;
        bool any = false;
        for (std::size_t pi : points) {
          const auto* row = find_metric(rows, m, p.configurations[i].name, pi, smooth);
          mean.push_back(row ? row->summary.mean : NAN), sd.push_back(row ? row->summary.sd : NAN);
          any = any || row;
        }
        if (!any) continue;
        const std::string tag = p.configurations[i].name + (smooth ? "_smooth" : "");
        header.push_back(tag + "_mean"), header.push_back(tag + "_sd");
        cols.push_back(mean), cols.push_back(sd);
        plot << (plot.tellp() > 0 ? ", \\\n     " : "") << "'sweep_" << m << ".csv' skip 1 using 1:" << cols.size() - 1 << ":" << cols.size()
             << " with yerrorlines lw 1.5" << lc(i) << " " << (smooth ? "dt 2 " : "") << "title " << q(legend(p, i) + (smooth ? " (smooth rail)" : ""));
      }
    }
    write_columns(dir / ("sweep_" + m + ".csv"), header, cols);
    std::ostringstream gp;
    gp << kHead << "set output 'sweep_" << m << ".png'\nset title " << q(m + " against " + sw.key + " (mean and sd over samples)")
       << "\nset xlabel " << q(sw.key) << "\nset ylabel " << q(m) << "\nplot " << plot.str() << "\n";
    out.push_back({"sweep_" + m, m + " against " + sw.key, gp.str()});
  }
  return out;
}

}  // namespace railvib::campaign::report_detail
