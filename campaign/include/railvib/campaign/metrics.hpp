#pragma once
// The campaign's statistics (issue 10, docs/study.md): each metric of each
// configuration at each sweep point over its irregularity samples (mean, sd,
// range; statistics.hpp), the smooth-rail run's value beside it, and the
// differences to the reference configuration, paired sample by sample (same
// seed, same sweep point): d = (x − x_ref)/x_ref in percent.
#include <string>
#include <vector>

#include <railvib/campaign/run.hpp>
#include <railvib/campaign/statistics.hpp>

namespace railvib::campaign {

struct MetricRow {
  std::string metric;         ///< name with its unit, e.g. "central_peak_n", "ppv_9m_m_s"
  std::string configuration;  ///< name; a difference reads "C-A"
  std::size_t point = 0;      ///< sweep point
  bool smooth = false;        ///< the smooth-rail run (n = 1) instead of the samples
  std::vector<double> values;  ///< per sample (pooled over nominal sleepers for sleeper_peak)
  Summary summary;
};

/// The per-case metrics that summary.csv lists, as (name with unit, value).
[[nodiscard]] std::vector<std::pair<std::string, double>> case_metrics(const CaseResult& c);

/// Every row of statistics.csv.
[[nodiscard]] std::vector<MetricRow> campaign_metrics(const Plan& plan, const CampaignResult& result);

/// The row of `metric` for a configuration (or "C-A") at a point; nullptr if none.
[[nodiscard]] const MetricRow* find_metric(const std::vector<MetricRow>& rows, const std::string& metric,
                                           const std::string& configuration, std::size_t point, bool smooth = false);

}  // namespace railvib::campaign
