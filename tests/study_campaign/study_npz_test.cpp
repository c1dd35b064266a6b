// SPDX-License-Identifier: BSD-3-Clause
// `railvib study --format npz` (docs/outputs.md, docs/study.md): every run's
// time series as .npz holding the CSV run's doubles bit for bit, and the
// campaign's own tables (statistics, summary, metrics, fits), computed from
// the runs and not from the files, the same bytes.
#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>

#include <railvib/io/run_output.hpp>

#include "study_campaign/short_study.hpp"
#include "support/cli_runner.hpp"

using namespace railvib;
using namespace railvib::testing;
namespace fs = std::filesystem;

TEST_CASE("study --format npz writes the CSV run's series as npz and the same tables", "[slow][study_campaign][npz]") {
  ScratchDir dir("study-npz");
  const auto study = write_short_campaign(dir.path);
  for (const char* f : {"csv", "npz"}) {
    const auto r = run_cli("study '" + study.string() + "' -o '" + (dir.path / f).string() + "' --no-plot --threads 2 --format " + f +
                               kShortOptions, dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
  }
  std::size_t series = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir.path / "csv")) {
    const fs::path rel = fs::relative(e.path(), dir.path / "csv");
    INFO(rel.string());
    const std::string stem = rel.stem().string();
    const bool is_series = stem == "ground_forces" || stem == "central_force" || stem == "contact_forces" || stem == "ground_velocity";
    if (e.path().extension() != ".csv") continue;
    if (!is_series) {
      // Tables: the same bytes (run.json and report.md carry times; case.done too).
      CHECK(slurp(e.path()) == slurp(dir.path / "npz" / rel));
      continue;
    }
    fs::path npz = dir.path / "npz" / rel;
    npz.replace_extension(".npz");
    CHECK_FALSE(fs::exists(dir.path / "npz" / rel));
    const auto a = io::read_table(e.path()), b = io::read_table(npz);
    REQUIRE(a.names == b.names);
    for (std::size_t c = 0; c < a.names.size(); ++c) {
      REQUIRE(a.columns[c].size() == b.columns[c].size());
      for (std::size_t i = 0; i < a.columns[c].size(); ++i)
        if (std::bit_cast<std::uint64_t>(a.columns[c][i]) != std::bit_cast<std::uint64_t>(b.columns[c][i])) FAIL(a.names[c] << " sample " << i);
    }
    ++series;
  }
  // 2 configurations x (2 seeds + smooth): ground or central force, contact forces, ground velocity each.
  CHECK(series == 2 * 3 * 3);
}
