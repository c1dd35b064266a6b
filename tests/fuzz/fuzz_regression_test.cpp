// SPDX-License-Identifier: BSD-3-Clause
// Replays the fuzzers' inputs through their entry points (fuzz/entries.hpp)
// in the ordinary build: the seeds (examples/ and fuzz/seeds/) and every
// input a fuzzer once crashed on (fuzz/regressions/<target>/, each kept with
// its fix; docs/fuzzing.md). The contract checked is the one of DESIGN §2 for
// bad input: the reader accepts the bytes or throws an InputError naming the
// file. Another exception fails the check; a message without the file name,
// a crash or a sanitizer report aborts the test program.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <railvib/irregularity/rail_profile.hpp>

#include "entries.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir)) {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.is_regular_file()) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The inputs of one target, as fuzz/make-corpus.sh gathers them (examples:
// a file with [[bogie_types]] is a composition, any other a study and a
// campaign).
std::vector<fs::path> inputs(const std::string& target) {
  const fs::path root = RAILVIB_SOURCE_DIR;
  std::vector<fs::path> all;
  if (target != "csv" && target != "npz") {
    for (const auto& dir : fs::directory_iterator(root / "examples")) {
      for (const auto& f : files_in(dir.path())) {
        if (f.extension() != ".toml") continue;
        const bool composition = slurp(f).find("\n[[bogie_types]]") != std::string::npos;
        if (composition == (target == "composition")) all.push_back(f);  // study and campaign alike
      }
    }
  }
  for (const char* sub : {"seeds", "regressions"}) {
    for (const auto& f : files_in(root / "fuzz" / sub / target)) all.push_back(f);
  }
  return all;
}

template <class Entry>
void replay(const std::string& target, Entry entry) {
  const auto files = inputs(target);
  REQUIRE_FALSE(files.empty());  // the seeds are in the tree: an empty list means a broken path
  for (const auto& f : files) {
    INFO(f.string());
    const std::string bytes = slurp(f);
    CHECK_NOTHROW(entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  }
}

}  // namespace

TEST_CASE("fuzz_study inputs: accepted, or refused with an InputError naming the file", "[fast][fuzz]") {
  replay("study", railvib::fuzz::study_entry);
}

TEST_CASE("fuzz_composition inputs: accepted, or refused with an InputError naming the file", "[fast][fuzz]") {
  replay("composition", railvib::fuzz::composition_entry);
}

TEST_CASE("fuzz_csv inputs: accepted, or refused with an InputError naming the file", "[fast][fuzz]") {
  replay("csv", railvib::fuzz::csv_entry);
}

TEST_CASE("fuzz_campaign inputs: accepted, or refused with an InputError naming the file or the --set option", "[fast][fuzz]") {
  replay("campaign", railvib::fuzz::campaign_entry);
}

TEST_CASE("fuzz_npz inputs: read as a table, or refused with an InputError naming the file", "[fast][fuzz]") {
  replay("npz", railvib::fuzz::npz_entry);
}

TEST_CASE("A measured profile whose smallest spacing would resample it far finer than its rows is refused", "[fast][fuzz]") {
  // fuzz_csv's timeout (fuzz/regressions/csv/profile-near-duplicate-spacing.csv):
  // 5 rows, x from 0 to 5e5 m, smallest spacing 0.04 m (row 5): the grid
  // would hold 5e5 / 0.04 + 1 = 12500001 samples, far above 16 per row.
  const fs::path file = fs::path(RAILVIB_SOURCE_DIR) / "fuzz/regressions/csv/profile-near-duplicate-spacing.csv";
  const std::string bytes = slurp(file);
  const fs::path csv = fs::temp_directory_path() / "railvib-fuzz-profile-spacing.csv";
  {
    std::ofstream out(csv, std::ios::binary);
    out << bytes.substr(1);  // less the selector byte
  }
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(railvib::irregularity::measured_profile(csv),
                    Contains(csv.string() + ":5:1: x_m: the smallest spacing, 0.04 m (row 5), would resample the profile to 1.25e+07 samples, more than 16 per row of the file (5 rows)"));
  fs::remove(csv);
}
