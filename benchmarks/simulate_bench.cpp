// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of the time-domain engine (issue 8; docs/benchmarks.md):
// coupled::simulate() on
//   - the power-car case (benchmarks/studies/power-car.toml: one Thalys power
//     car, rigid subgrade, smooth rail, 300 km/h, dt = 0.1 ms, 7 920 steps),
//   - the full Thalys, model C (examples/thalys-mevergnies/C.toml: CLM
//     foundation, FRA class 6) at dt = 0.1 ms,
//   - a scaling table on that track: 80, 160, 320, 640 sleepers × one car,
//     four cars, the full Thalys (benchmarks/studies/*-composition.toml).
// Per case: the whole coupled::simulate() (set-up included: models, rail
// profile, static equilibrium, factorisations), and the step loop alone —
// the same engine built here from the public API as simulate() builds it,
// integrator->step() timed with the output sampling of every output_dt — in
// thread CPU time and wall time; steps per second; the peak resident memory
// of a process that runs that case alone (each case runs in a child
// process). Medians of `repeats` runs.
//
// Also the regression figure of the rewrite: the power car's peak ground
// force under the central sleeper against the value main gave before it
// (b9eb61c, the assembled KLU Newton engine).
// And the track solve it rests on: the banded LDLᵀ of railvib/coupled/
// banded_ldlt.hpp against Eigen's SimplicialLDLT (natural and AMD orderings)
// on the Newmark iteration matrix of both tracks (µs per solve, thread CPU,
// best of 7 batches).
//
//   simulate_bench [repeats = 5] [--no-scaling]
//
// Run from anywhere: study paths come from RAILVIB_SOURCE_DIR, compiled in.
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/SparseCholesky>

#include <railvib/coupled/banded_ldlt.hpp>
#include <railvib/coupled/simulation.hpp>
#include <railvib/irregularity/irregularity_config.hpp>
#include <railvib/study/study.hpp>
#include <railvib/vehicle/rigid_track.hpp>

namespace {

const std::string kSource = RAILVIB_SOURCE_DIR;

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

std::string slurp(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Case {
  std::string name;
  std::string text;  ///< study file contents
  std::string file;  ///< where it stands for (relative paths, messages)
  std::vector<std::string> overrides;
};

struct Figures {
  int sleepers = 0, wheelsets = 0, dofs = 0;
  long steps = 0;
  double run_cpu_s = 0, run_wall_s = 0, step_cpu_us = 0, step_wall_us = 0;
  long peak_kib = 0;
};

railvib::Study load(const Case& c) { return railvib::parse_study(c.text, c.file, c.overrides); }

// The step loop of simulate(), timed alone: the engine is built as
// coupled::simulate() builds it (same models, profile range, start from the
// static equilibrium), then integrator->step() runs to the end, sampling
// ground and contact forces every output_dt.
struct LoopTime {
  double cpu_s = 0, wall_s = 0;
  long steps = 0;
  int dofs = 0;
};

LoopTime time_loop(const railvib::Study& study) {
  using namespace railvib;
  const auto& sc = study.require_simulation();
  const coupled::Problem problem = study::problem_of(study);
  const coupled::Passage pass = coupled::passage(problem, sc.options);
  coupled::CoupledSystem system(problem, pass.start_x_m);
  const auto integrator = study.plugin_loader().make_integrator(sc.integrator, sc.integrator_parameters);
  coupled::StaticStart start = coupled::start_at_static_equilibrium(problem, system);
  IntegratorState& s = start.state;
  const double output_dt_s = sc.options.output_dt_s;
  const double dt_s = sc.options.dt_s;
  integrator->initialize(system, s, dt_s);
  const auto samples = static_cast<long>(pass.samples) - 1;
  std::vector<double> gf, cf(static_cast<std::size_t>(system.wheelsets()));
  std::vector<double> sink;
  sink.reserve(static_cast<std::size_t>(samples + 1));
  std::string why;
  LoopTime t;
  t.dofs = system.size();
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_s();
  for (long k = 1; k <= samples; ++k) {
    const double t_end = static_cast<double>(k) * output_dt_s;
    while (s.t < t_end - 1e-9 * dt_s) {
      if (!integrator->step(system, s, t_end, why)) throw std::runtime_error(why);
      ++t.steps;
    }
    s.t = t_end;
    system.ground_forces(s.q, s.qd, gf);
    for (int w = 0; w < system.wheelsets(); ++w) cf[static_cast<std::size_t>(w)] = system.contact_force(w, s.t, s.q);
    sink.push_back(gf[gf.size() / 2] + cf[0]);
  }
  t.cpu_s = thread_cpu_s() - c0;
  t.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return t;
}

// One case, in this process.
Figures measure(const Case& c, int repeats) {
  Figures f;
  const railvib::Study study = load(c);
  f.sleepers = study.require_track().sleepers;
  std::vector<double> run_cpu, run_wall, step_cpu, step_wall;
  for (int r = 0; r < repeats; ++r) {
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_s();
    const auto result = railvib::coupled::simulate(load(c));
    run_cpu.push_back(thread_cpu_s() - c0);
    run_wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
    const LoopTime loop = time_loop(study);
    step_cpu.push_back(1e6 * loop.cpu_s / static_cast<double>(loop.steps));
    step_wall.push_back(1e6 * loop.wall_s / static_cast<double>(loop.steps));
    f.steps = loop.steps;
    f.dofs = loop.dofs;
    f.wheelsets = static_cast<int>(result.contact_force_n.front().size());
  }
  f.run_cpu_s = median(run_cpu);
  f.run_wall_s = median(run_wall);
  f.step_cpu_us = median(step_cpu);
  f.step_wall_us = median(step_wall);
  return f;
}

// The case in a child process, for its own peak memory.
bool measure_alone(const Case& c, int repeats, Figures& f) {
  int fd[2];
  if (pipe(fd) != 0) return false;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    int status = 0;
    try {
      const Figures g = measure(c, repeats);
      if (write(fd[1], &g, sizeof g) != static_cast<ssize_t>(sizeof g)) status = 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", c.name.c_str(), e.what());
      status = 1;
    }
    close(fd[1]);
    _exit(status);
  }
  close(fd[1]);
  const bool got = read(fd[0], &f, sizeof f) == static_cast<ssize_t>(sizeof f);
  close(fd[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  f.peak_kib = usage.ru_maxrss;
  return got && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

void print(const Case& c, const Figures& f) {
  std::printf("%-32s %8d %9d %6d %8ld %11.2f %12.2f %9.0f %9.3f %10.3f %8.1f\n", c.name.c_str(), f.sleepers, f.wheelsets,
              f.dofs, f.steps, f.step_cpu_us, f.step_wall_us, 1e6 / f.step_cpu_us, f.run_cpu_s, f.run_wall_s,
              static_cast<double>(f.peak_kib) / 1024.0);
  std::fflush(stdout);
}

template <class F>
double best_us(F&& f, int per_batch) {
  double best = 1e300;
  for (int b = 0; b < 7; ++b) {
    const double c0 = thread_cpu_s();
    for (int i = 0; i < per_batch; ++i) f();
    best = std::min(best, 1e6 * (thread_cpu_s() - c0) / per_batch);
  }
  return best;
}

// µs per solve of S = M + ½h C + ¼h² K (h = 0.1 ms) of the case's track.
void solve_figures(const Case& c) {
  const railvib::Study study = load(c);
  const railvib::track::TrackModel track(study.require_track(), study.require_foundation());
  const double h = 1e-4;
  const Eigen::SparseMatrix<double> s = track.M() + (0.5 * h) * track.C() + (0.25 * h * h) * track.K();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(s.rows(), -1.0, 1.0);
  Eigen::VectorXd x(s.rows());
  railvib::coupled::BandedLdlt banded;
  banded.compute(s);
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> natural(s);
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> amd(s);
  const double t_banded = best_us([&] { x = b; banded.solve_in_place(x.data()); }, 2000);
  const double t_natural = best_us([&] { x = natural.solve(b); }, 2000);
  const double t_amd = best_us([&] { x = amd.solve(b); }, 2000);
  std::printf("%-32s %6ld %9d %12.2f %14.2f %10.2f\n", c.name.c_str(), static_cast<long>(s.rows()), banded.bandwidth(),
              t_banded, t_natural, t_amd);
}

// The Thalys C study with another composition in place of the preset.
std::string with_composition(const std::string& c_study, const std::string& composition_file) {
  std::string text = c_study;
  const std::string preset = "preset = \"thalys\"";
  const auto at = text.find(preset);
  if (at == std::string::npos) throw std::runtime_error("C.toml: no 'preset = \"thalys\"' line to replace");
  text.replace(at, preset.size(), "composition_file = \"" + composition_file + "\"");
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5;
  bool scaling = true;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-scaling") == 0) scaling = false;
    else repeats = std::max(1, std::atoi(argv[i]));
  }
  const std::string studies = kSource + "/benchmarks/studies/";
  const std::string c_file = kSource + "/examples/thalys-mevergnies/C.toml";
  const std::string c_text = slurp(c_file);
  double loadavg[3] = {0, 0, 0};
  if (getloadavg(loadavg, 3) < 0) loadavg[0] = loadavg[1] = loadavg[2] = -1;
  std::printf("# simulate_bench: median of %d runs; load average %.2f %.2f %.2f at start\n", repeats, loadavg[0], loadavg[1],
              loadavg[2]);

  std::vector<Case> cases;
  cases.push_back({"power car (power-car.toml)", slurp(studies + "power-car.toml"), studies + "power-car.toml", {}});
  cases.push_back({"Thalys C, FRA 6, dt = 0.1 ms", c_text, c_file, {"simulation.dt=1e-4"}});
  if (scaling) {
    const std::vector<std::pair<std::string, std::string>> vehicles = {
        {"1 car", with_composition(c_text, studies + "power-car-composition.toml")},
        {"4 cars", with_composition(c_text, studies + "thalys-4-cars-composition.toml")},
        {"Thalys", c_text}};
    for (const auto& [vname, text] : vehicles)
      for (int n : {80, 160, 320, 640})
        cases.push_back({"scaling: C track, " + vname, text, c_file,
                         {"simulation.dt=1e-4", "track.sleepers=" + std::to_string(n)}});
  }
  std::printf("# track solve, us per solve (thread CPU, best of 7 batches)\n");
  std::printf("%-32s %6s %9s %12s %14s %10s\n", "track of", "dofs", "bandwidth", "banded_ldlt", "eigen_natural",
              "eigen_amd");
  for (std::size_t i = 0; i < 2; ++i) solve_figures(cases[i]);
  std::printf("# step: the step loop alone (output sampling included); run: the whole simulate(); peak: the case's process\n");
  std::printf("%-32s %8s %9s %6s %8s %11s %12s %9s %9s %10s %8s\n", "case", "sleepers", "wheelsets", "dofs", "steps",
              "step_cpu_us", "step_wall_us", "steps/s", "run_cpu_s", "run_wall_s", "peak_MiB");
  int failures = 0;
  for (const auto& c : cases) {
    Figures f;
    if (measure_alone(c, repeats, f)) print(c, f);
    else {
      std::printf("%-34s failed\n", c.name.c_str());
      ++failures;
    }
  }
  {
    // b9eb61c: `railvib simulate benchmarks/studies/power-car.toml`, column
    // sleeper_80 of ground_forces.csv, its largest value (t = 0.329 s).
    constexpr double before_n = 34316.797112342756;
    const auto r = railvib::coupled::simulate(load(cases.front()));
    double peak = 0;
    for (const auto& g : r.ground_force_n) peak = std::max(peak, g[80]);
    std::printf("# power car, peak ground force under sleeper 80: %.17g N (b9eb61c: %.17g N, relative difference %.1e)\n",
                peak, before_n, (peak - before_n) / before_n);
  }
  if (getloadavg(loadavg, 3) >= 0) std::printf("# load average %.2f %.2f %.2f at end\n", loadavg[0], loadavg[1], loadavg[2]);
  return failures == 0 ? 0 : 1;
}
