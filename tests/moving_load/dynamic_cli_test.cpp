// SPDX-License-Identifier: BSD-3-Clause
// `railvib moving-load` with [moving_load] dynamic = true: the study's
// simulation (one power car over an FRA class 6 rail on a Winkler track)
// run inside the command, its contact forces applied as moving loads. The
// dynamic loads act over the middle of the simulated flexible track only:
// while every axle is far from the observation section the rail moves as
// under the quasi-static loads (the rail's influence line on the bed,
// e^{−β|x|} with β ≈ 1.2 rad/m, is below 1e-5 at 10 m past the stretch),
// and near it the two differ. Guard rails: exit 1 or 2, the key named, no
// output folder.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <numbers>

#include <railvib/io/csv.hpp>
#include <railvib/soil/dynamic_moving_load.hpp>
#include <railvib/study/dynamic_moving_load_study.hpp>
#include <railvib/study/moving_load_study.hpp>
#include <railvib/study/study.hpp>

#include "support/cli_runner.hpp"
#include "support/coupled_fixtures.hpp"
#include "support/track_toml.hpp"

using namespace railvib::testing;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const std::string kIrregularity =
    "[irregularity]\nkind = \"fra\"\nfra_class = 6\nseed = 1\nwavelength_min = 1.0\nwavelength_max = 50.0\n";

std::string study(int sleepers, const std::string& moving_load, const std::string& irregularity = kIrregularity,
                  const std::string& simulation_extra = "") {
  return "format = 1\n" + table3_track_toml(sleepers, "elements_per_bay = 2\ntransition_sleepers = 8\n") +
         "[foundation]\nmodel = \"winkler\"\nk = 40e6\n" + power_car_toml("300") +
         "[simulation]\nintegrator = \"newmark\"\ndt = 2e-4\noutput_dt = 1e-3\n" + simulation_extra + irregularity +
         "[moving_load]\n" + moving_load;
}

CliResult moving_load(const ScratchDir& tmp, const fs::path& s, const std::string& out, const std::string& extra = "") {
  return run_cli("moving-load '" + s.string() + "' " + extra + " -o '" + (tmp.path / out).string() + "'", tmp);
}

}  // namespace

TEST_CASE("moving-load CLI with dynamic loads: the simulated contact forces act near the observation section only",
          "[fast][moving_load]") {
  ScratchDir tmp("moving_load_dynamic");
  // The same grid for both runs (the dynamic rule's), so the series compare
  // sample by sample.
  const std::string grid = "f_max = 40\nwindow = 240\nclearance = 100\nwavenumbers = 1024\n";
  const auto qs = moving_load(tmp, write_file(tmp, "q.toml", study(60, grid)), "q");
  const auto dyn = moving_load(tmp, write_file(tmp, "d.toml", study(60, grid + "dynamic = true\n")), "d");
  INFO(qs.out << qs.err << dyn.out << dyn.err);
  REQUIRE(qs.exit_code == 0);
  REQUIRE(dyn.exit_code == 0);
  const auto a = railvib::io::read_csv(tmp.path / "q" / "rail_displacement.csv");
  const auto b = railvib::io::read_csv(tmp.path / "d" / "rail_displacement.csv");
  const auto t = a.column("time_s");
  const auto uq = a.column("displacement_m"), ud = b.column("displacement_m");
  REQUIRE(uq.size() == ud.size());
  // The power car's wheelsets behind the leading one (bogies at ±7 m,
  // wheelsets at ±1.5 m) and the clearance: axle a at s = ξ_a − 100 + v t.
  const double xi[] = {0, -3, -14, -17}, v = 300 / 3.6;
  double peak = 0, far = 0, near = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    peak = std::max(peak, std::abs(uq[i]));
    double closest = 1e9;
    for (double x : xi) closest = std::min(closest, std::abs(x - 100 + v * t[i]));
    const double d = std::abs(ud[i] - uq[i]);
    // The stretch is at most the flexible track's half-length (18.3 m).
    // Past it, the loads' low pass (a cosine taper over [0.9, 1] f_max)
    // spreads a load that stops at the stretch's end over about
    // 1/(0.1 f_max) = 0.25 s (21 m) with a tail that falls like t^-2 or
    // faster; 60 m from the section (42 m past the stretch, twice that
    // spread) it is below 1e-4 of the peak (5e-5 measured; 3e-4 at 30 m,
    // 7e-3 at 10 m: the decay is the check).
    if (closest > 60) far = std::max(far, d);
    if (closest < 5) near = std::max(near, d);
  }
  INFO("peak " << peak << " far " << far << " near " << near);
  CHECK(far <= 1e-4 * peak);
  CHECK(near >= 1e-2 * peak);  // the dynamic loads are tens of percent of the static ones here
  CHECK_THAT(dyn.out, Contains("load harmonics"));
}

TEST_CASE("moving-load CLI with dynamic loads: guard rails name the key and write nothing", "[fast][moving_load]") {
  ScratchDir tmp("moving_load_dynamic_guard");
  write_file(tmp, "axle.csv", "wheelset,x_m,load_n\n0,0,100000\n");
  struct Case {
    const char* what;
    std::string text, extra;
    int code;
    const char* key;
  };
  const std::string dyn = "f_max = 20\ndynamic = true\n";
  const Case cases[] = {
      {"no irregularity", study(60, dyn, ""), "", 1, "moving_load.dynamic"},
      {"axles file", study(60, dyn + "axles = \"axle.csv\"\n"), "", 1, "moving_load.axles"},
      {"speed other than the vehicle's", study(60, dyn + "speed_kmh = 200\n"), "", 1, "moving_load.speed_kmh"},
      {"dynamic step < 0", study(60, dyn + "dynamic_step = -1\n"), "", 1, "moving_load.dynamic_step"},
      {"too few wavenumbers for dynamic loads", study(60, dyn + "window = 240\nwavenumbers = 200\n"), "", 1,
       "moving_load.wavenumbers"},
      {"a record shorter than the passage", study(60, dyn, kIrregularity, "duration = 0.3\n"), "", 1,
       "simulation.duration"},
      {"a run starting inside the stretch", study(60, dyn, kIrregularity, "start_x = 20.0\n"), "", 1,
       "simulation.start_x"},
      {"a track too short for a stretch", study(20, dyn), "", 1, "track.sleepers"},
      {"--speeds-kmh", study(60, dyn), "--speeds-kmh 100:200:2", 2, "--speeds-kmh"},
  };
  for (const auto& c : cases) {
    const auto s = write_file(tmp, "s.toml", c.text);
    const auto r = moving_load(tmp, s, "out", c.extra);
    INFO(c.what << ": " << r.err);
    CHECK(r.exit_code == c.code);
    CHECK_THAT(r.err, Contains(c.key));
    CHECK(!fs::exists(tmp.path / "out"));
    fs::remove_all(tmp.path / "out");
  }
}

TEST_CASE("dynamic loads: each wheelset's record starts where it enters the stretch, at its own place in the train",
          "[fast][moving_load]") {
  // Record time t puts axle a at s = ξ_a − c + v t (c the grid's
  // clearance, ξ_a ≤ 0 its place behind the leading axle); the record
  // starts at the first sample within the stretch |s| ≤ S. So s(t0) lies in
  // [−S, −S + v Δt] for every axle, up to round-off (1e-9 m); a record
  // timed by the wrong ξ_a would start 2|ξ_a| (up to 34 m) off.
  ScratchDir tmp("dynamic_axle_timing");
  const railvib::Study st = railvib::load_study(write_file(tmp, "d.toml", study(60, "f_max = 40\nwindow = 240\nclearance = 100\nwavenumbers = 1024\ndynamic = true\n")));
  const auto setup = railvib::propagation::moving_load_setup(st);
  const auto loads = railvib::propagation::simulated_axle_loads(st, setup);
  const auto grid = railvib::propagation::dynamic_wavenumber_grid(setup.model, setup.axles, setup.options);
  const double v = setup.options.speed_m_s, S = loads.stretch_half_m;
  REQUIRE(loads.histories.size() == setup.axles.size());
  REQUIRE(setup.axles.size() == 4);
  for (std::size_t a = 0; a < setup.axles.size(); ++a) {
    const auto& h = loads.histories[a];
    INFO("axle " << a << " at " << setup.axles[a].position_m << " m");
    const double s0 = setup.axles[a].position_m - grid.clearance_m + v * h.t0_s;
    CHECK(s0 >= -S - 1e-9);
    CHECK(s0 <= -S + v * h.dt_s + 1e-9);
    // And it covers the stretch: 2S / (v Δt) samples, give or take one.
    CHECK(std::abs(static_cast<double>(h.force_n.size()) - 2 * S / (v * h.dt_s)) <= 1.5);
    // Its ends fade in the cosine taper: within v Δt of |s| = S the taper is
    // at most (π v Δt / (2 taper))² of the record's largest value.
    double peak = 0;
    for (double f : h.force_n) peak = std::max(peak, std::abs(f));
    const double fade = std::pow(std::numbers::pi * v * h.dt_s / (2 * loads.taper_m), 2);
    CHECK(std::abs(h.force_n.front()) <= fade * peak);
    CHECK(std::abs(h.force_n.back()) <= fade * peak);
  }
}
