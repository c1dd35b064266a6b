// SPDX-License-Identifier: BSD-3-Clause
// railvib study STUDY -o DIR: the whole chain of a campaign (docs/study.md):
// configurations × irregularity samples × sweep values, each through
// receptance, simulation, free field and analysis, then statistics, figures
// and report.md. The output folder appears only when everything succeeded.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <vector>

#include <railvib/campaign/mpi.hpp>
#include <railvib/campaign/study_run.hpp>

#include "cli.hpp"

namespace railvib::cli {

namespace {

using Clock = std::chrono::steady_clock;

// On stderr, redrawn in place: one bar per stage with an ETA from the
// stage's own rate (a finished stage keeps its line), and under the running
// stage one bar per case in progress in this process, with its own ETA.
class ProgressBar {
 public:
  void stage(const std::string& stage, double fraction) {
    std::lock_guard lock(m_);
    const auto now = Clock::now();
    if (stage != stage_) {
      erase_cases();
      if (!stage_.empty()) std::fputs("\n", stderr);
      stage_ = stage, start_ = now, last_ = {}, fraction_ = 0;
    }
    fraction_ = fraction;
    draw(now, fraction >= 1);
  }
  void run(const std::string& folder, double fraction) {
    std::lock_guard lock(m_);
    const auto now = Clock::now();
    if (fraction >= 1) {
      std::erase_if(cases_, [&](const Case& c) { return c.folder == folder; });
    } else {
      auto it = std::find_if(cases_.begin(), cases_.end(), [&](const Case& c) { return c.folder == folder; });
      if (it == cases_.end()) it = cases_.insert(cases_.end(), Case{folder, now, 0});
      it->fraction = fraction;
    }
    draw(now, false);
  }
  ~ProgressBar() { done(); }
  /// Ends the last stage's line (before the summary on stdout).
  void done() {
    std::lock_guard lock(m_);
    if (stage_.empty()) return;
    erase_cases();
    draw(Clock::now(), true);
    std::fputs("\n", stderr);
    cases_.clear(), stage_.clear();
  }

 private:
  struct Case {
    std::string folder;
    Clock::time_point start;
    double fraction;
  };
  static std::string line(const std::string& name, double fraction, double elapsed) {
    const int width = 30, filled = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * width));
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    char eta[32] = "";
    if (fraction > 0.02 && fraction < 1) std::snprintf(eta, sizeof eta, ", ETA %.0f s", elapsed * (1 - fraction) / fraction);
    char out[256];
    std::snprintf(out, sizeof out, "%-24.40s [%s] %3.0f%%  %.1f s%s", name.c_str(), bar.c_str(), 100 * fraction, elapsed, eta);
    return out;
  }
  // Leaves the cursor at the start of the stage line, the case lines cleared.
  void erase_cases() {
    if (drawn_ > 0) std::fprintf(stderr, "\x1b[%dF\x1b[J", drawn_);
    else std::fputs("\r\x1b[K", stderr);
    drawn_ = 0;
  }
  void draw(Clock::time_point now, bool force) {
    if (!force && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    erase_cases();
    std::fputs(line(stage_, fraction_, std::chrono::duration<double>(now - start_).count()).c_str(), stderr);
    for (const auto& c : cases_) {
      std::fprintf(stderr, "\n  %s", line(c.folder, c.fraction, std::chrono::duration<double>(now - c.start).count()).c_str());
      ++drawn_;
    }
    std::fflush(stderr);
  }
  std::mutex m_;
  std::string stage_;
  Clock::time_point start_, last_;
  double fraction_ = 0;
  std::vector<Case> cases_;
  int drawn_ = 0;  // case lines below the stage line
};

// RAILVIB_CACHE_DIR, else $XDG_CACHE_HOME/railvib, else ~/.cache/railvib (none without a home).
}  // namespace

int run_study(int argc, char** argv) {
  StudyCommand cmd("study-out");
  bool quiet = false, no_plot = false, no_cache = false;
  std::filesystem::path resume, measured;
  int seeds = 0;
  campaign::RunOptions run;
  add_format_option(cmd.options, run.series_format);
  cmd.options.add_options()
    ("threads", po::value<int>(&run.threads)->default_value(0), "runs at once (0: all cores; RAILVIB_THREADS if set); the results do not depend on it")
    ("f-max", po::value<double>(&run.free_field.f_max_hz)->default_value(250), "free field: highest frequency [Hz]")
    ("impulse-duration", po::value<double>(&run.free_field.impulse_s)->default_value(2.0), "free field: assumed soil impulse-response length [s]")
    ("seeds", po::value<int>(&seeds)->default_value(0), "irregularity samples per configuration (0: the file's `seeds`)")
    ("no-cache", po::bool_switch(&no_cache), "compute the soil transfer functions and the decoupling check even when the cache has them, and keep none")
    ("resume", po::value<std::filesystem::path>(&resume), "continue the interrupted (or partly failed) campaign in DIR (the output folder): runs whose folder is complete are not run again")
    ("quiet,q", po::bool_switch(&quiet), "no progress bars (they are shown on a terminal only)")
    ("no-plot", po::bool_switch(&no_plot), "write the figure CSVs and scripts but do not run gnuplot")
    ("measured", po::value<std::filesystem::path>(&measured),
     "folder of measured records, receiver_<d>m.csv (time_s,velocity_m_s) per receiver: resampled, aligned and set beside the simulation in report.md");
  if (!cmd.parse(argc, argv, "railvib study STUDY [-o DIR | --resume DIR] [--set key=value]... [--threads N] [--format csv|npz] [--quiet]\n"
                 "       mpirun -np N railvib study STUDY -o DIR ...   (docs/mpi.md)",
                 "The paper's chain for every configuration of a campaign file (or one study file):\n"
                 "receptance, simulation, free field at the receivers and analysis, on `seeds`\n"
                 "irregularity samples plus a smooth rail, over any [sweep]. Writes DIR/<configuration>/\n"
                 "(the files of `railvib receptance`, `simulate` and `freefield`; their time series as\n"
                 ".npz with --format npz), statistics.csv,\n"
                 "summary.csv, figures/ and report.md. --set applies to every configuration's study.\n"
                 "A run that fails is listed in summary.csv (status, error), the others go on, and the\n"
                 "exit code is 3. Under mpirun the runs are shared among the ranks. See docs/study.md, docs/mpi.md.")) {
    return 0;
  }
  if (seeds < 0) throw po::error("--seeds must be >= 0");
  if (!resume.empty()) cmd.args.output = resume;
  // Under mpirun: MPI from here on; any error then aborts every rank
  // (MPI_Abort), after rank 0 (or the rank that failed alone) said why.
  const std::unique_ptr<campaign::CaseDistributor> mpi = campaign::mpi::start(argc, argv);
  const bool root = !mpi || mpi->root();
  if (run.threads == 0) {
    if (const char* t = std::getenv("RAILVIB_THREADS"); t && *t) {
      char* end = nullptr;
      const long n = std::strtol(t, &end, 10);
      if (*end != '\0' || n < 0 || n > 4096) throw po::error(std::string("RAILVIB_THREADS must be a whole number >= 0 (0: all cores), got '") + t + "'");
      run.threads = static_cast<int>(n);
    }
  }
  // Under MPI each rank runs one case at a time; `--threads` (default 1) is
  // then the soil step's own threads per rank: ranks × threads ≤ cores.
  if (mpi) run.threads = std::max(1, run.threads);
  run.free_field.threads = run.threads;
  campaign::StudyRunOptions o;
  o.overrides = cmd.args.overrides;
  o.seeds = seeds;
  o.run = run;
  o.run.distributor = mpi.get();
  o.resume = !resume.empty();
  o.measured_dir = measured;
  if (!no_cache) o.run.cache_dir = campaign::default_cache_dir();
  ProgressBar bar;
  if (root && !quiet && ::isatty(STDERR_FILENO)) {
    o.run.progress = [&bar](const std::string& s, double f) { bar.stage(s, f); };
    o.run.case_progress = [&bar](const std::string& c, double f) { bar.run(c, f); };
  }
  o.plots = !no_plot;
  o.warn = [](const std::string& w) { std::cerr << "railvib study: warning: " << w << "\n"; };
  campaign::StudyRunSummary summary;
  try {
    summary = campaign::run_study(cmd.args.study, cmd.args.output, o);
  } catch (const std::exception& e) {
    if (!mpi) throw;
    // A bad file fails alike on every rank: rank 0 says so.
    if (root || !dynamic_cast<const InputError*>(&e)) std::cerr << "railvib study: error: " << e.what() << std::endl;
    campaign::mpi::abort(dynamic_cast<const InputError*>(&e) ? 1 : 2);
  }
  bar.done();
  if (!summary.root) return 0;
  if (!quiet) {
    std::cout << "study: " << summary.configurations << " configuration(s), " << summary.runs << " runs";
    if (mpi) std::cout << " on " << mpi->size() << " MPI ranks";
    if (summary.resumed) std::cout << " (" << summary.resumed << " complete before, not run again)";
    for (const auto& st : summary.stages) std::cout << ", " << st.name << " " << std::round(st.seconds * 100) / 100 << " s";
    std::cout << "; " << std::round(summary.total_s * 100) / 100 << " s in all -> " << summary.report.string() << "\n";
  }
  if (summary.failed > 0) {
    std::cerr << "railvib study: " << summary.failed << " of " << summary.runs
              << " runs failed (summary.csv: status, error); the others are in " << cmd.args.output.string() << "\n";
    return 3;
  }
  return 0;
}

}  // namespace railvib::cli
