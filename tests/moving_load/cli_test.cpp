// SPDX-License-Identifier: BSD-3-Clause
// `railvib moving-load` end to end: a Winkler study's rail deflection under
// one slow axle against Frýba's P β/(2k) (the study's per-sleeper values
// smeared over the spacing), and every guard rail: exit code 1 (input) or 2
// (usage), a message naming the key, and no output folder.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include <railvib/io/csv.hpp>

#include "support/cli_runner.hpp"
#include "support/track_toml.hpp"

using namespace railvib::testing;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const std::string kSoil =
    "[soil]\nlayers = [ { E = 100e6, nu = 0.3, rho = 1800, damping = 0.025 } ]\nreceivers = [9.0]\n";

std::string study(const std::string& rest) { return "format = 1\n" + table3_track_toml(41, "", true) + rest; }

CliResult moving_load(const ScratchDir& tmp, const fs::path& s, const std::string& extra = "") {
  return run_cli("moving-load '" + s.string() + "' " + extra + " -o '" + (tmp.path / "out").string() + "'", tmp);
}

}  // namespace

TEST_CASE("moving-load CLI: one slow axle on a Winkler study gives Fryba's static deflection", "[fast][moving_load]") {
  ScratchDir tmp("moving_load_cli");
  write_file(tmp, "axle.csv", "wheelset,x_m,load_n\n0,0,100000\n");
  const auto s = write_file(tmp, "w.toml", study("[foundation]\nmodel = \"winkler\"\nk = 40e6\n"
                                            "[moving_load]\nspeed_kmh = 3.6\nf_max = 5\naxles = \"axle.csv\"\n"));
  const auto r = moving_load(tmp, s);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const auto t = railvib::io::read_csv(tmp.path / "out" / "rail_displacement.csv");
  double w = 0;
  for (double u : t.column("displacement_m")) w = std::max(w, u);
  // Per unit length: pads 2·120e6, ballast 47e6, bed 40e6 per sleeper in
  // series, over 0.6 m; EI of two UIC60 rails.
  const double k = 1 / (0.6 / (2 * 120e6) + 0.6 / 47e6 + 0.6 / 40e6), EI = 2 * 210e9 * 3055e-8;
  const double beta = std::pow(k / (4 * EI), 0.25);
  // 0.5 % as in winkler_beam_test.cpp (grid sampling of the peak; the
  // sleeper mass does not enter a static deflection).
  CHECK(w == Approx(100e3 * beta / (2 * k)).epsilon(5e-3));
  CHECK(!fs::exists(tmp.path / "out" / "ground_velocity.csv"));  // no [soil], no receivers
}

TEST_CASE("moving-load CLI: guard rails name the key, exit 1 or 2 and write nothing", "[fast][moving_load]") {
  ScratchDir tmp("moving_load_guard");
  write_file(tmp, "axle.csv", "wheelset,x_m,load_n\n0,0,100000\n");
  struct Case {
    const char* what;
    std::string text, extra;
    int code;
    const char* key;
  };
  const std::string soil_ml = kSoil + "[moving_load]\naxles = \"axle.csv\"\n";
  const Case cases[] = {
      {"too few wavenumbers for f_max", study(soil_ml + "wavenumbers = 256\n"), "", 1, "moving_load.wavenumbers"},
      {"receiver beyond L/2", study(kSoil + "[moving_load]\naxles = \"axle.csv\"\nwindow = 12\nclearance = 5\n"), "", 1,
       "soil.receivers"},
      {"speed 0", study(soil_ml + "speed_kmh = 0\n"), "", 1, "moving_load.speed_kmh"},
      {"speed above 1500 km/h", study(soil_ml + "speed_kmh = 1600\n"), "", 1, "moving_load.speed_kmh"},
      {"foundation the model cannot take", study("[foundation]\nmodel = \"clm\"\nmass = 460\nk = 40e6\nc = 426e3\n"), "", 1,
       "foundation.model"},
      {"no soil and no foundation", study(""), "", 1, "foundation.model"},
      {"dynamic loads", study(soil_ml + "dynamic = true\n"), "", 1, "moving_load.dynamic"},
      {"unknown strip", study(soil_ml + "strip = \"rigid\"\n"), "", 1, "moving_load.strip"},
      {"--speeds-kmh above the limit", study(soil_ml), "--speeds-kmh 100:1600:3", 2, "--speeds-kmh"},
      {"--speeds-kmh malformed", study(soil_ml), "--speeds-kmh 100-200", 2, "--speeds-kmh"},
  };
  for (const auto& c : cases) {
    const auto s = write_file(tmp, "s.toml", c.text);
    const auto r = moving_load(tmp, s, c.extra);
    INFO(c.what << ": " << r.err);
    CHECK(r.exit_code == c.code);
    CHECK_THAT(r.err, Contains(c.key));
    CHECK(!fs::exists(tmp.path / "out"));
    fs::remove_all(tmp.path / "out");  // a failed case must not hide the next
  }
  // The foundation message says what the model takes.
  const auto r = moving_load(tmp, write_file(tmp, "c.toml", study("[foundation]\nmodel = \"clm\"\nmass = 460\nk = 40e6\nc = 426e3\n")));
  CHECK_THAT(r.err, Contains("winkler") && Contains("[soil]"));
}

TEST_CASE("moving-load CLI --forces: a sleeper's force on every sleeper, and its guard rails", "[fast][moving_load]") {
  ScratchDir tmp("moving_load_forces_cli");
  // A 100 kN half-sine of 0.05 s on sleeper 1 (the central column), 1 kHz.
  std::string csv = "time_s,sleeper_0,sleeper_1,sleeper_2\n";
  for (int i = 0; i <= 400; ++i) {
    const double t = i * 1e-3, f = (t > 0.1 && t < 0.15) ? 1e5 * std::sin(3.141592653589793 * (t - 0.1) / 0.05) : 0.0;
    csv += std::to_string(t) + ",0," + std::to_string(f) + ",0\n";
  }
  const auto forces = write_file(tmp, "ground_forces.csv", csv);
  const auto s = write_file(tmp, "s.toml", study(kSoil + "[moving_load]\nspeed_kmh = 300\nf_max = 60\n"));
  SECTION("writes the ground velocity and its metrics") {
    const auto r = moving_load(tmp, s, "--forces '" + forces.string() + "'");
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("sleeper 1 of"));
    const auto m = railvib::io::read_csv(tmp.path / "out" / "metrics.csv");
    const double ppv = m.column("ppv_m_s").at(0);
    CHECK(std::isfinite(ppv));
    CHECK(ppv > 0);
    CHECK(fs::exists(tmp.path / "out" / "ground_velocity.csv"));
  }
  SECTION("a missing sleeper column is an input error naming it") {
    const auto r = moving_load(tmp, s, "--forces '" + forces.string() + "' --sleeper 7");
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Contains("sleeper_7"));
    CHECK(!fs::exists(tmp.path / "out"));
  }
  SECTION("--forces with --speeds-kmh is a usage error") {
    const auto r = moving_load(tmp, s, "--forces '" + forces.string() + "' --speeds-kmh 100:200:2");
    CHECK(r.exit_code == 2);
    CHECK(!fs::exists(tmp.path / "out"));
  }
}
