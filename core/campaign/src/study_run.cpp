// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/campaign/study_run.hpp>

#include <chrono>
#include <cstdlib>

#include <railvib/campaign/measured.hpp>
#include <railvib/campaign/output_tree.hpp>
#include <railvib/campaign/plan.hpp>
#include <railvib/campaign/report.hpp>
#include <railvib/io/gnuplot.hpp>
#include <railvib/io/provenance.hpp>
#include <railvib/study/document.hpp>

namespace railvib::campaign {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

StudyRunSummary run_study(const std::filesystem::path& file, const std::filesystem::path& out_dir,
                          const StudyRunOptions& options) {
  const auto t0 = Clock::now();
  const Plan plan = read_plan(file, options.overrides, options.seeds);
  std::vector<MeasuredRecord> measured;
  if (!options.measured_dir.empty()) {
    const Study first = plan.case_study(0);
    if (!first.soil || first.soil->receivers_m.empty()) {
      throw InputError({options.measured_dir.string(), 0, 0}, "--measured", "the study has no [soil] receivers to compare with");
    }
    measured = read_measured_records(options.measured_dir, first.soil->receivers_m);
  }
  const double plan_s = seconds_since(t0);
  CaseDistributor* dist = options.run.distributor;
  RunOptions run = options.run;
  run.resume = options.resume;
  if (dist && !dist->root()) {
    dist->barrier();  // rank 0 has prepared the staging folder
    (void)run_plan(plan, OutputTree::staging_for(out_dir), run);
    StudyRunSummary s;
    s.root = false;
    s.total_s = seconds_since(t0);
    return s;
  }
  OutputTree out(out_dir, options.resume);
  if (dist) dist->barrier();
  const CampaignResult result = run_plan(plan, out.staging(), run);
  const auto t1 = Clock::now();
  ReportOptions ro;
  ro.plots = options.plots && io::gnuplot_available();
  ro.threads = options.run.threads;
  ro.free_field = options.run.free_field;
  ro.warn = options.warn;
  ro.measured = std::move(measured);
  ro.cache_dir = options.run.cache_dir;
  if (options.plots && !ro.plots && options.warn) options.warn("gnuplot not found: figures written as CSV and scripts only");
  std::vector<CampaignResult::Stage> timings{{"read and check the plan", plan_s}};
  // The campaign (or study) file as read, with --set applied when it is a
  // plain study; --set of a campaign is in run.json (it reaches every configuration).
  io::Provenance provenance = io::collect_provenance();
  provenance.overrides = options.overrides;
  provenance.threads = options.run.threads;
  const bool plain_study = plan.configurations.size() == 1 && plan.configurations[0].file == std::filesystem::absolute(plan.file);
  const auto doc = study::Document::load(plan.file, plain_study ? options.overrides : std::vector<std::string>{});
  io::write_provenance(out.staging(), provenance, doc->to_toml());
  ro.provenance_markdown = io::provenance_markdown(provenance);
  write_report(plan, result, out.staging(), ro, timings);
  out.commit();
  StudyRunSummary s;
  s.configurations = plan.configurations.size();
  s.runs = plan.cases.size();
  s.stages = result.stages;
  s.stages.push_back({"report", seconds_since(t1)});
  s.total_s = seconds_since(t0);
  s.report = out.target() / "report.md";
  s.failed = result.failed;
  s.resumed = result.resumed;
  return s;
}

std::filesystem::path default_cache_dir() {
  if (const char* d = std::getenv("RAILVIB_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::filesystem::path(x) / "railvib";
  if (const char* h = std::getenv("HOME"); h && *h) return std::filesystem::path(h) / ".cache" / "railvib";
  return {};
}

}  // namespace railvib::campaign
