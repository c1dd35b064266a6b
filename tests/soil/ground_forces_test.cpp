// SPDX-License-Identifier: BSD-3-Clause
// Ground-force histories (soil/ground_forces.hpp): the synthetic quasi-static
// passage against static solves of the track done here, the CSV reader's
// refusals, the plain CSV and ABAQUS exports read back, and the axle list
// of `railvib vehicle`.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <Eigen/SparseLU>

#include <railvib/io/csv.hpp>
#include <railvib/soil/abaqus_loads.hpp>
#include <railvib/io/run_output.hpp>
#include <railvib/soil/ground_forces.hpp>
#include <railvib/track/quasi_static_passage.hpp>

#include "support/cli_runner.hpp"
#include "support/rail_load.hpp"
#include "support/track_fixtures.hpp"

using namespace railvib;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// Static ground forces (downward) under every sleeper for a downward load P
// on the rail at x: K u = P f(x), g_s = −k_b f_s (z_s − z_f) from the
// study's ballast and the documented transition scale.
std::vector<double> static_ground_forces(const track::TrackModel& m, double x, double P) {
  Eigen::SparseMatrix<double> K = m.K();
  K.makeCompressed();
  const Eigen::VectorXd u = Eigen::SparseLU<Eigen::SparseMatrix<double>>(K).solve(P * testing::unit_downward_load(m, x));
  std::vector<double> g;
  for (int s = 0; s < m.sleepers(); ++s) {
    const double kb = m.config().ballast.k_n_m * track::transition_scale(s, m.sleepers(), m.config().transition_sleepers);
    g.push_back(-kb * (u[m.sleeper_dof(s)] - u[m.foundation_dof(s, 0)]));
  }
  return g;
}

}  // namespace

TEST_CASE("Synthetic ground forces are the track's static response to the moving axles", "[fast][soil][ground-forces]") {
  // 60 sleepers, 5-sleeper zones, CLM. One axle of 100 kN at 36 km/h
  // (10 m/s), sampled every 15 ms: it moves one element (0.3 m) per two
  // samples and starts on a node (x = −9.9 m = −0.6 − 31·0.3), so every
  // other sample puts it on a rail node, where the synthetic passage is
  // exact away from the transitions (it shifts the influence line of a load
  // at the central sleeper, docs/soil.md).
  track::TrackConfig c = testing::mevergnies_track();
  c.sleepers = 60;
  c.transition_sleepers = 5;
  const track::TrackModel m(c, testing::make_foundation("clm", testing::mevergnies_clm()));
  const double v = 10, dt = 0.015, lead_in = 9.9, P = 1e5;
  const auto f = track::synthetic_ground_forces(m, {{0.0, P}}, v, dt, 6.0, lead_in);
  REQUIRE(f.time_s.size() == 401);
  REQUIRE(f.sleeper.size() == 60);
  CHECK(f.time_s[7] == Approx(7 * dt).epsilon(1e-15));
  for (int s = 0; s < 60; ++s) CHECK(f.sleeper[static_cast<std::size_t>(s)] == s);
  // x(t) = −lead_in + v t.
  for (double x : {12.0, 15.3, 18.0, 21.3}) {
    const double t = (x + lead_in) / v;
    const auto k = static_cast<std::size_t>(std::lround(t / dt));
    REQUIRE(f.time_s[k] == Approx(t).epsilon(1e-12));
    const auto g = static_ground_forces(m, x, P);
    double sum = 0;
    for (int s = 0; s < 60; ++s) sum += f.force_n[static_cast<std::size_t>(s)][k];
    // Equilibrium: the foundation carries the whole load (the clamped rail
    // ends 12 m away take e^{−12β} ≈ 1e-6 of it; the CLM spreads it by 2 %).
    CHECK(sum == Approx(P).epsilon(1e-4));
    for (int s = 10; s < 50; ++s) {
      INFO("axle at x = " << x << " m, sleeper " << s);
      // 1e-6 of the load: the influence line is solved for a load over the
      // central sleeper and shifted by up to 15 sleepers; what the shift
      // misses is how the ends, ≥ 8 m from the load, change its static field
      // (2e-8 measured); a load placed one node off changes it by percents.
      CHECK(std::abs(f.force_n[static_cast<std::size_t>(s)][k] - g[static_cast<std::size_t>(s)]) <= 1e-6 * P);
    }
  }
  // Before the axle reaches the flexible track nothing is loaded.
  for (const auto& column : f.force_n) CHECK(column[0] == 0.0);
}

TEST_CASE("ground_forces.csv: what is written reads back, and bad files are refused by name", "[fast][soil][ground-forces]") {
  testing::ScratchDir tmp("ground-forces");
  soil::GroundForces g;
  g.time_s = {0.0, 0.001, 0.002, 0.003, 0.004, 0.005, 0.006};
  g.sleeper = {3, 17};
  g.force_n = {{1.0, 2.5, -3.25, 1e5, 0.1, 1.0 / 3, 7.0}, {0.0, 1e-12, 2.0, -7.5, 1e300, 42.0, -0.0}};
  const auto file = tmp.path / "ground_forces.csv";
  io::write_ground_forces(g, file);
  const auto back = io::read_ground_forces(file);
  CHECK(back.time_s == g.time_s);
  CHECK(back.sleeper == g.sleeper);
  CHECK(back.force_n == g.force_n);  // shortest round-trip numbers: the same doubles
  CHECK(back.dt_s() == Approx(1e-3).epsilon(1e-12));

  auto error = [&](const std::string& text) {
    const auto p = tmp.path / "bad.csv";
    { std::ofstream(p) << text; }
    try {
      (void)io::read_ground_forces(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string name = (tmp.path / "bad.csv").string();
  CHECK_THAT(error("time_s,sleeper_0\n0,1\n0.001,2\n0.0025,3\n"), Contains(name + ":4:") && Contains("uniform"));
  CHECK_THAT(error("time_s,sleeper_0\n0,1\n"), Contains(name) && Contains("at least two samples"));
  CHECK_THAT(error("time_s,sleeper_0\n0.001,1\n0.0,2\n"), Contains(name) && Contains("must increase"));
  CHECK_THAT(error("time_s,force_0\n0,1\n0.001,2\n"), Contains(name) && Contains("force_0") && Contains("unexpected column"));
  for (const char* bad : {"sleeper_x", "sleeper_-1", "sleeper_3a", "sleeper_"})
    CHECK_THAT(error(std::string("time_s,") + bad + "\n0,1\n0.001,2\n"), Contains(name) && Contains(bad) && Contains("bad sleeper index"));
  CHECK_THAT(error("time_s\n0\n0.001\n"), Contains(name) && Contains("no sleeper_<index> columns"));
  CHECK_THAT(error("sleeper_0\n1\n2\n"), Contains(name) && Contains("time_s"));
  CHECK_THROWS_WITH(io::read_ground_forces(tmp.path / "missing.csv"), Contains("missing.csv"));
}

TEST_CASE("The ABAQUS export holds one amplitude and one load per sleeper, with the very same numbers", "[fast][soil][ground-forces]") {
  testing::ScratchDir tmp("abaqus");
  soil::GroundForces g;
  for (int i = 0; i < 7; ++i) g.time_s.push_back(i * 2e-3);  // 7 samples: the last line of a table is partial
  g.sleeper = {0, 12, 159};
  g.force_n = {{1, 2, 3, 4, 5, 6, 7}, {-1.5, 1e-9, 2.0 / 3, 4e5, 0, 0, 9}, {1e5, 1e5 + 1, 1e5 + 2, 3, 2, 1, 0}};
  const auto file = tmp.path / "loads.inp";
  soil::write_abaqus_loads(g, file, "SLEEPER_");
  // Parse it back as ABAQUS reads it: keyword lines start with '*', "**"
  // lines are comments, data lines are comma-separated.
  std::ifstream in(file);
  std::string line, current;
  std::map<std::string, std::vector<double>> amplitude;
  std::vector<std::tuple<std::string, std::string, int, double>> cloads;
  std::string cload_amplitude;
  while (std::getline(in, line)) {
    if (line.rfind("**", 0) == 0) continue;
    if (line.rfind("*", 0) == 0) {
      current.clear();
      cload_amplitude.clear();
      std::smatch m;
      if (std::regex_match(line, m, std::regex(R"(\*AMPLITUDE, NAME=(\w+), DEFINITION=TABULAR)"))) current = m[1];
      else if (std::regex_match(line, m, std::regex(R"(\*CLOAD, AMPLITUDE=(\w+))"))) cload_amplitude = m[1];
      else FAIL("unexpected keyword line: " << line);
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (!current.empty()) {
      for (const auto& cell : cells) amplitude[current].push_back(std::stod(cell));
    } else {
      REQUIRE(!cload_amplitude.empty());
      REQUIRE(cells.size() == 3);
      cloads.emplace_back(cload_amplitude, cells[0], std::stoi(cells[1]), std::stod(cells[2]));
    }
  }
  REQUIRE(amplitude.size() == 3);
  REQUIRE(cloads.size() == 3);
  for (std::size_t c = 0; c < g.sleeper.size(); ++c) {
    const std::string name = "SLEEPER_" + std::to_string(g.sleeper[c]);
    const auto& pairs = amplitude[name];
    REQUIRE(pairs.size() == 2 * g.time_s.size());
    for (std::size_t i = 0; i < g.time_s.size(); ++i) {
      CHECK(pairs[2 * i] == g.time_s[i]);
      CHECK(pairs[2 * i + 1] == g.force_n[c][i]);
    }
    // The load on the sleeper's node set follows its amplitude, on DOF 3
    // (z, upward) with magnitude −1: the forces are positive downward.
    const auto& [amp, set, dof, magnitude] = cloads[c];
    CHECK(amp == name);
    CHECK(set == name);
    CHECK(dof == 3);
    CHECK(magnitude == -1.0);
  }
}

TEST_CASE("read_axles takes static_loads.csv of railvib vehicle, leading axle first at x = 0", "[fast][soil][ground-forces]") {
  testing::ScratchDir tmp("axles");
  // The vehicle CLI's own file for the example's composition.
  const auto r = testing::run_cli("vehicle '" + testing::example_study("thalys-vehicle/thalys.toml") + "' -o '" +
                                      (tmp.path / "vehicle").string() + "'",
                                  tmp);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto file = tmp.path / "vehicle" / "static_loads.csv";
  const auto table = io::read_csv(file);
  const auto axles = track::read_axles(file);
  const auto& x = table.column("x_m");
  const auto& load = table.column("load_n");
  REQUIRE(axles.size() == x.size());
  const double lead = *std::max_element(x.begin(), x.end());
  for (std::size_t i = 0; i < axles.size(); ++i) {
    CHECK(axles[i].x0_m == Approx(x[i] - lead).margin(1e-12));
    CHECK(axles[i].load_n == load[i]);
    CHECK(axles[i].x0_m <= 0.0);
  }
  CHECK(std::count_if(axles.begin(), axles.end(), [](const track::Axle& a) { return a.x0_m == 0.0; }) == 1);
  // Refusals name the file.
  const auto bad = tmp.path / "bad.csv";
  { std::ofstream(bad) << "wheelset,x_m\n0,1.5\n"; }
  CHECK_THROWS_WITH(track::read_axles(bad), Contains(bad.string()) && Contains("load_n"));
  { std::ofstream(bad) << "wheelset,x_m,load_n\n"; }
  CHECK_THROWS_WITH(track::read_axles(bad), Contains(bad.string()) && Contains("no axles"));
}
