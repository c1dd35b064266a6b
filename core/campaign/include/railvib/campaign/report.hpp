// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The campaign's written results (docs/study.md), in `folder`:
//   statistics.csv  metric,configuration,point,rail,n,mean,sd,min,max (metrics.hpp)
//   summary.csv     one row per case: folder, configuration, sweep values, seed, metrics
//   figures/        the paper's Figs 9, 13a, 13b, 14, 15–17 and 18 (and one
//                   per swept number), each a CSV, its gnuplot script and the PNG
//   report.md       parameters and assumptions, findings (paper beside
//                   simulated, with the spread over samples and a verdict
//                   with its tolerance), measured records beside the
//                   simulation when given, statistics, figures and stage
//                   timings; every number from this run (or the records).
#include <filesystem>
#include <string>
#include <vector>

#include <railvib/campaign/measured.hpp>
#include <railvib/campaign/metrics.hpp>
#include <railvib/campaign/run.hpp>

namespace railvib::campaign {

struct ReportOptions {
  bool plots = true;  ///< run gnuplot (the CSV and scripts are written either way)
  int threads = 0;    ///< gnuplot processes at once (≤ 0: the hardware's)
  propagation::FreeFieldOptions free_field{};  ///< as run (for the parameter table)
  /// Measured records (`--measured DIR`), set beside the simulated
  /// receivers in report.md ("Simulated beside measured") and figures/.
  std::vector<MeasuredRecord> measured{};
  /// Warnings (a figure gnuplot could not make) go here.
  std::function<void(const std::string&)> warn{};
  /// A block under the title: how the run was made (io::provenance_markdown).
  std::string provenance_markdown{};
  /// Where the decoupling check of the findings is kept and read back
  /// (HypothesisOptions::cache_dir; the soil cache in `railvib study`);
  /// empty: computed every time.
  std::filesystem::path cache_dir{};
};

/// Writes every file above. `timings` are extra stage timings to list
/// (e.g. reading the plan), in order before the run's own.
void write_report(const Plan& plan, const CampaignResult& result, const std::filesystem::path& folder,
                  const ReportOptions& options = {}, const std::vector<CampaignResult::Stage>& timings = {});

/// The number format of report.md's tables (4 significant digits).
[[nodiscard]] std::string report_number(double v);

}  // namespace railvib::campaign
