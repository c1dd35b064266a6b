// railvib study STUDY -o DIR: the whole chain of a campaign (docs/study.md):
// configurations × irregularity samples × sweep values, each through
// receptance, simulation, free field and analysis, then statistics, figures
// and report.md. The output folder appears only when everything succeeded.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>

#include <railvib/campaign/study_run.hpp>

#include "cli.hpp"

namespace railvib::cli {

namespace {

using Clock = std::chrono::steady_clock;

// One bar per stage on stderr, redrawn in place, with an ETA from the
// stage's own rate; a finished stage keeps its line.
class ProgressBar {
 public:
  void operator()(const std::string& stage, double fraction) {
    std::lock_guard lock(m_);
    const auto now = Clock::now();
    if (stage != stage_) {
      if (!stage_.empty()) std::fputs("\n", stderr);
      stage_ = stage, start_ = now, last_ = {};
    }
    if (fraction < 1 && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const int width = 30, filled = static_cast<int>(std::lround(fraction * width));
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    char eta[32] = "";
    if (fraction > 0.02 && fraction < 1) std::snprintf(eta, sizeof eta, ", ETA %.0f s", elapsed * (1 - fraction) / fraction);
    std::fprintf(stderr, "\r%-12s [%s] %3.0f%%  %.1f s%s   ", stage.c_str(), bar.c_str(), 100 * fraction, elapsed, eta);
    std::fflush(stderr);
  }
  ~ProgressBar() {
    if (!stage_.empty()) std::fputs("\n", stderr);
  }

 private:
  std::mutex m_;
  std::string stage_;
  Clock::time_point start_, last_;
};

// RAILVIB_CACHE_DIR, else $XDG_CACHE_HOME/railvib, else ~/.cache/railvib (none without a home).
}  // namespace

int run_study(int argc, char** argv) {
  po::options_description options("options");
  po::positional_options_description positional;
  StudyArgs args;
  bool quiet = false, no_plot = false, no_cache = false;
  int seeds = 0;
  campaign::RunOptions run;
  add_study_options(options, positional, args, "study-out");
  options.add_options()
    ("threads", po::value<int>(&run.threads)->default_value(0), "runs at once (0: all cores; RAILVIB_THREADS if set); the results do not depend on it")
    ("f-max", po::value<double>(&run.free_field.f_max_hz)->default_value(250), "free field: highest frequency [Hz]")
    ("impulse-duration", po::value<double>(&run.free_field.impulse_s)->default_value(2.0), "free field: assumed soil impulse-response length [s]")
    ("seeds", po::value<int>(&seeds)->default_value(0), "irregularity samples per configuration (0: the file's `seeds`)")
    ("no-cache", po::bool_switch(&no_cache), "compute the soil transfer functions even when the cache has them, and keep none")
    ("quiet,q", po::bool_switch(&quiet), "no progress bars (they are shown on a terminal only)")
    ("no-plot", po::bool_switch(&no_plot), "write the figure CSVs and scripts but do not run gnuplot");
  if (!parse(argc, argv, "railvib study STUDY [-o DIR] [--set key=value]... [--threads N] [--quiet]",
             "The paper's chain for every configuration of a campaign file (or one study file):\n"
             "receptance, simulation, free field at the receivers and analysis, on `seeds`\n"
             "irregularity samples plus a smooth rail, over any [sweep]. Writes DIR/<configuration>/\n"
             "(the files of `railvib receptance`, `simulate` and `freefield`), statistics.csv,\n"
             "summary.csv, figures/ and report.md. --set applies to every configuration's study.\n"
             "See docs/study.md.",
             options, positional)) {
    return 0;
  }
  if (seeds < 0) throw po::error("--seeds must be >= 0");
  if (run.threads == 0) {
    if (const char* t = std::getenv("RAILVIB_THREADS")) run.threads = std::atoi(t);
  }
  campaign::StudyRunOptions o;
  o.overrides = args.overrides;
  o.seeds = seeds;
  o.run = run;
  if (!no_cache) o.run.cache_dir = campaign::default_cache_dir();
  ProgressBar bar;
  if (!quiet && ::isatty(STDERR_FILENO)) o.run.progress = [&bar](const std::string& s, double f) { bar(s, f); };
  o.plots = !no_plot;
  o.warn = [](const std::string& w) { std::cerr << "railvib study: warning: " << w << "\n"; };
  const campaign::StudyRunSummary summary = campaign::run_study(args.study, args.output, o);
  if (!quiet) {
    std::cout << "study: " << summary.configurations << " configuration(s), " << summary.runs << " runs";
    for (const auto& st : summary.stages) std::cout << ", " << st.name << " " << std::round(st.seconds * 100) / 100 << " s";
    std::cout << "; " << std::round(summary.total_s * 100) / 100 << " s in all -> " << summary.report.string() << "\n";
  }
  return 0;
}

}  // namespace railvib::cli
