// SPDX-License-Identifier: BSD-3-Clause
// --format npz (issue 23, docs/outputs.md): the time series as NumPy .npz
// hold the very doubles of the CSV, whatever reads them (io::read_table,
// `freefield --forces`, `analyze`); bad input is refused naming the option or
// the file, and leaves no output folder. That numpy itself reads the files
// is checked by tests/python/test_npz.py.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>

#include <railvib/core/error.hpp>
#include <railvib/io/run_output.hpp>

#include "support/cli_runner.hpp"

using namespace railvib;
using namespace railvib::testing;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// Equal as bit patterns (so -0.0 differs from 0.0 and a NaN matches itself).
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

void same_tables(const io::CsvTable& a, const io::CsvTable& b) {
  REQUIRE(a.names == b.names);
  for (std::size_t c = 0; c < a.names.size(); ++c) {
    INFO(a.names[c]);
    CHECK(same_bits(a.columns[c], b.columns[c]));
  }
}

}  // namespace

TEST_CASE("A table written as CSV and as npz reads back to the same bits", "[fast][io][npz]") {
  ScratchDir tmp("npz-round-trip");
  // Doubles that a careless text or binary path would change: the shortest
  // round-trip text must give them back exactly, the npz holds their bits.
  const double tiny = std::numeric_limits<double>::denorm_min(), huge = std::numeric_limits<double>::max();
  const std::vector<double> time{0.0, 1e-3, 2e-3, 3e-3, 4e-3, 5e-3};
  const std::vector<double> odd{-0.0, tiny, huge, -huge, M_PI, 0.1 + 0.2};
  const std::vector<double> ramp{1.0 / 3, -2.0 / 3, 1e-300, -1e300, 123456789.123456789, std::nextafter(1.0, 2.0)};
  const std::vector<std::string> names{"time_s", "sleeper_0", "sleeper_1"};
  io::write_table(tmp.path / "t.csv", names, {time, odd, ramp});
  io::write_table(tmp.path / "t.npz", names, {time, odd, ramp});
  const auto csv = io::read_table(tmp.path / "t.csv"), npz = io::read_table(tmp.path / "t.npz");
  same_tables(csv, npz);
  CHECK(same_bits(npz.columns[1], odd));
  CHECK(same_bits(npz.columns[2], ramp));
  // The same arrays give the same bytes (fixed member times): deterministic output.
  io::write_table(tmp.path / "again.npz", names, {time, odd, ramp});
  CHECK(slurp(tmp.path / "t.npz") == slurp(tmp.path / "again.npz"));
  // And the ground-force reader takes either.
  const auto f = io::read_ground_forces(tmp.path / "t.npz");
  CHECK(f.sleeper == std::vector<int>{0, 1});
  CHECK(same_bits(f.force_n[0], odd));
}

TEST_CASE("A truncated, corrupt or foreign npz is refused naming the file", "[fast][io][npz]") {
  ScratchDir tmp("npz-bad");
  std::vector<double> t(2000), x(2000);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = 1e-3 * static_cast<double>(i), x[i] = std::sin(0.01 * static_cast<double>(i));
  io::write_table(tmp.path / "good.npz", {"time_s", "x"}, {t, x});
  const std::string bytes = slurp(tmp.path / "good.npz");
  auto write = [&](const std::string& name, const std::string& b) {
    std::ofstream(tmp.path / name, std::ios::binary) << b;
    return tmp.path / name;
  };
  // Cut short: the zip's central directory (at its end) is gone.
  CHECK_THROWS_WITH(io::read_table(write("cut.npz", bytes.substr(0, bytes.size() / 2))), Contains("cut.npz") && Contains("truncated"));
  // Bytes flipped inside the first member's compressed data: inflate or the CRC fails.
  std::string flipped = bytes;
  for (std::size_t i = 200; i < 216; ++i) flipped[i] = static_cast<char>(~flipped[i]);
  CHECK_THROWS_AS(io::read_table(write("flipped.npz", flipped)), InputError);
  CHECK_THROWS_WITH(io::read_table(tmp.path / "flipped.npz"), Contains("flipped.npz"));
  // A CSV given the .npz extension.
  CHECK_THROWS_WITH(io::read_table(write("text.npz", "time_s,x\n0,1\n")), Contains("text.npz") && Contains("zip"));
  CHECK_THROWS_WITH(io::read_table(tmp.path / "missing.npz"), Contains("missing.npz"));
}

TEST_CASE("Every one-byte corruption and every truncation of an npz is read or refused naming the file", "[slow][io][npz]") {
  ScratchDir tmp("npz-sweep");
  io::write_table(tmp.path / "small.npz", {"time_s", "x"}, {{0.0, 0.5, 1.0}, {1.0, -2.0, 3.0}});
  const std::string bytes = slurp(tmp.path / "small.npz");
  const fs::path f = tmp.path / "bad.npz";
  std::size_t refused = 0, read = 0;
  auto attempt = [&](const std::string& b) {
    std::ofstream(f, std::ios::binary | std::ios::trunc) << b;
    try {
      const auto t = io::read_table(f);
      ++read;
      // A read that succeeds gives whole columns of one length (e.g. a flip in a zip field libzip ignores).
      for (const auto& c : t.columns) CHECK(c.size() == t.columns.front().size());
    } catch (const InputError& e) {
      ++refused;
      if (std::string(e.what()).find("bad.npz") == std::string::npos) FAIL("message without the file: " << e.what());
    }
  };
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) attempt(bytes.substr(0, cut));
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string b = bytes;
    b[i] = static_cast<char>(b[i] ^ 0x5a);
    attempt(b);
  }
  // Every truncation is refused; most flips are (the CRC covers each .npy, header and data).
  CHECK(refused >= bytes.size());
  CHECK(read + refused == 2 * bytes.size());
}

TEST_CASE("simulate, freefield and analyze give the same numbers from npz as from CSV", "[slow][cli][npz]") {
  ScratchDir s("npz-chain");
  const std::string study = "'" + example_study("thalys-mevergnies/A.toml") + "'";
  auto ok = [&](const std::string& args) {
    const auto r = run_cli(args, s);
    INFO(args << "\n" << r.err);
    REQUIRE(r.exit_code == 0);
  };
  const fs::path p = s.path;
  const std::string ff = " --f-max 40 --impulse-duration 0.5";
  for (const char* f : {"csv", "npz"}) {
    const std::string d = (p / f).string(), ext = std::string(".") + f;
    ok("simulate " + study + " -o '" + d + "/sim' --no-plot --set simulation.dt=1e-3 --format " + f);
    ok("freefield " + study + " --forces '" + d + "/sim/ground_forces" + ext + "' -o '" + d + "/ff'" + ff + " --format " + f);
    ok("analyze '" + d + "/ff/ground_velocity" + ext + "' --column receiver_9m --band-min 4 --band-max 40 -o '" + d + "/an' --no-plot");
  }
  for (const char* series : {"sim/ground_forces", "sim/contact_forces", "ff/ground_velocity"}) {
    INFO(series);
    same_tables(io::read_table(p / "csv" / (std::string(series) + ".csv")), io::read_table(p / "npz" / (std::string(series) + ".npz")));
  }
  // Everything derived from the series (written as CSV either way) is the same bytes.
  for (const char* file : {"ff/metrics.csv", "ff/attenuation.csv", "an/metrics.csv", "an/spectrum.csv", "an/third_octave.csv", "an/kb.csv"}) {
    INFO(file);
    CHECK(slurp(p / "csv" / file) == slurp(p / "npz" / file));
  }
  // An npz is smaller than its CSV (a double in 8 bytes against about 18 characters of text).
  CHECK(fs::file_size(p / "npz/sim/ground_forces.npz") < fs::file_size(p / "csv/sim/ground_forces.csv") / 2);
}

TEST_CASE("An unknown --format is a usage error naming the option, a bad npz an input error naming the file", "[fast][cli][npz]") {
  ScratchDir s("npz-usage");
  const std::string study = "'" + example_study("thalys-mevergnies/A.toml") + "'";
  const auto bad = run_cli("simulate " + study + " --format hdf5 -o '" + (s.path / "out").string() + "'", s);
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Contains("--format") && Contains("hdf5"));
  CHECK_FALSE(fs::exists(s.path / "out"));

  std::ofstream(s.path / "forces.npz", std::ios::binary) << std::string("PK\x03\x04 truncated", 15);
  const auto r = run_cli("freefield " + study + " --forces '" + (s.path / "forces.npz").string() + "' -o '" + (s.path / "ff").string() + "'", s);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Contains("forces.npz"));
  CHECK_FALSE(fs::exists(s.path / "ff"));
}
