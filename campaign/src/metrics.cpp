#include <railvib/campaign/metrics.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include <railvib/io/csv.hpp>

namespace railvib::campaign {

namespace {

std::string at(double d) { return io::format_number(d) + "m"; }

double relative_percent(double x, double ref) { return ref != 0 ? 100.0 * (x - ref) / std::abs(ref) : NAN; }

}  // namespace

std::vector<std::pair<std::string, double>> case_metrics(const CaseResult& c) {
  std::vector<std::pair<std::string, double>> m{{"central_peak_n", c.central_peak_n}, {"nominal_peak_n", c.nominal_peak_n}};
  for (std::size_t j = 0; j < c.receivers_m.size(); ++j) m.emplace_back("ppv_" + at(c.receivers_m[j]) + "_m_s", c.ppv_m_s[j]);
  for (std::size_t j = 0; j < c.receivers_m.size(); ++j) m.emplace_back("kb_fmax_" + at(c.receivers_m[j]), c.kb_fmax[j]);
  if (c.has_fits) {
    m.emplace_back("ppv_exponent", c.ppv_fit.n);
    m.emplace_back("ppv_exponent_se", c.ppv_fit.se_n);
    m.emplace_back("kb_exponent", c.kb_fit.n);
    m.emplace_back("kb_exponent_se", c.kb_fit.se_n);
  }
  if (c.carriage_peak_hz > 0) {
    m.emplace_back("carriage_peak_hz", c.carriage_peak_hz);
    m.emplace_back("axle_peak_hz", c.axle_peak_hz);
    m.emplace_back("half_axle_suppression", c.suppression);
  }
  if (!c.receivers_m.empty()) m.emplace_back("velocity_peak_" + at(c.receivers_m.front()) + "_hz", c.velocity_peak_hz);
  return m;
}

std::vector<MetricRow> campaign_metrics(const Plan& plan, const CampaignResult& result) {
  std::vector<MetricRow> rows;
  // Case indices per (configuration, point, smooth), in seed order.
  std::map<std::tuple<std::size_t, std::size_t, bool>, std::vector<std::size_t>> groups;
  // A failed case counts nowhere; a difference needs both runs of its seed.
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const auto& k = plan.cases[i];
    groups[{k.configuration, k.point, k.sample.smooth}].push_back(i);
  }
  auto ok = [&](std::size_t i) { return result.cases[i].ok; };
  auto collect = [&](const std::vector<std::size_t>& cases, auto&& value) {
    std::vector<double> v;
    for (std::size_t i : cases)
      if (ok(i)) value(result.cases[i], v);
    return v;
  };
  for (const auto& [key, cases] : groups) {
    const auto [ci, pi, smooth] = key;
    const std::string& name = plan.configurations[ci].name;
    // Per-case metrics, by name (in the order of the first case that ran).
    const auto first_ok = std::find_if(cases.begin(), cases.end(), ok);
    if (first_ok == cases.end()) continue;
    const auto names = case_metrics(result.cases[*first_ok]);
    for (std::size_t m = 0; m < names.size(); ++m) {
      MetricRow r{names[m].first, name, pi, smooth, {}, {}};
      for (std::size_t i : cases) {
        if (!ok(i)) continue;
        const auto all = case_metrics(result.cases[i]);
        r.values.push_back(m < all.size() && all[m].first == r.metric ? all[m].second : NAN);
      }
      rows.push_back(std::move(r));
    }
    MetricRow pooled{"sleeper_peak_n", name, pi, smooth,
                     collect(cases, [](const CaseResult& c, std::vector<double>& v) {
                       for (int s = c.nominal_first; s <= c.nominal_last; ++s) v.push_back(c.sleeper_peak_n[static_cast<std::size_t>(s)]);
                     }),
                     {}};
    rows.push_back(std::move(pooled));

    // Paired differences to the reference configuration.
    if (ci == plan.reference) continue;
    const auto ref = groups.find({plan.reference, pi, smooth});
    if (ref == groups.end() || ref->second.size() != cases.size()) continue;
    const std::string diff = name + "-" + plan.configurations[plan.reference].name;
    auto paired = [&](const std::string& metric, auto&& value) {
      MetricRow r{metric, diff, pi, smooth, {}, {}};
      for (std::size_t s = 0; s < cases.size(); ++s)
        if (ok(cases[s]) && ok(ref->second[s])) value(result.cases[cases[s]], result.cases[ref->second[s]], r.values);
      rows.push_back(std::move(r));
    };
    paired("diff_central_peak_percent", [](const CaseResult& x, const CaseResult& b, std::vector<double>& v) {
      v.push_back(relative_percent(x.central_peak_n, b.central_peak_n));
    });
    paired("diff_nominal_peak_percent", [](const CaseResult& x, const CaseResult& b, std::vector<double>& v) {
      v.push_back(relative_percent(x.nominal_peak_n, b.nominal_peak_n));
    });
    paired("diff_sleeper_peak_percent", [](const CaseResult& x, const CaseResult& b, std::vector<double>& v) {
      for (int s = x.nominal_first; s <= x.nominal_last && static_cast<std::size_t>(s) < b.sleeper_peak_n.size(); ++s)
        v.push_back(relative_percent(x.sleeper_peak_n[static_cast<std::size_t>(s)], b.sleeper_peak_n[static_cast<std::size_t>(s)]));
    });
    const auto& first = result.cases[*first_ok];
    for (std::size_t j = 0; j < first.receivers_m.size(); ++j) {
      paired("diff_ppv_" + at(first.receivers_m[j]) + "_percent", [j](const CaseResult& x, const CaseResult& b, std::vector<double>& v) {
        v.push_back(j < x.ppv_m_s.size() && j < b.ppv_m_s.size() ? relative_percent(x.ppv_m_s[j], b.ppv_m_s[j]) : NAN);
      });
    }
  }
  for (auto& r : rows) r.summary = summarise(r.values);
  return rows;
}

const MetricRow* find_metric(const std::vector<MetricRow>& rows, const std::string& metric,
                             const std::string& configuration, std::size_t point, bool smooth) {
  for (const auto& r : rows)
    if (r.metric == metric && r.configuration == configuration && r.point == point && r.smooth == smooth) return &r;
  return nullptr;
}

}  // namespace railvib::campaign
