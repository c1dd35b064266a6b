// SPDX-License-Identifier: BSD-3-Clause
#include "entries.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <railvib/analysis/time_series.hpp>
#include <railvib/campaign/plan.hpp>
#include <railvib/irregularity/rail_profile.hpp>
#include <railvib/io/run_output.hpp>
#include <railvib/soil/ground_forces.hpp>
#include <railvib/study/sections.hpp>
#include <railvib/study/study.hpp>

namespace railvib::fuzz {

namespace {

// A folder that does not exist: a relative path written in a fuzzed study
// (composition_file, irregularity file) resolves to nothing, so runs do not
// depend on the working directory.
constexpr const char* kStudyName = "/nonexistent-railvib-fuzz/study.toml";
constexpr const char* kCompositionName = "/nonexistent-railvib-fuzz/composition.toml";

// Every InputError about an input file must say which file (DESIGN §2); a
// bad --set value names its option instead (`--set key: …`).
void expect_names_file(const InputError& e, const std::string& file, bool overrides = false) {
  const std::string what = e.what();
  if (overrides && what.rfind("--set ", 0) == 0) return;
  if (what.find(file) == std::string::npos) {
    std::fprintf(stderr, "railvib fuzz: InputError does not name the file %s: %s\n", file.c_str(), e.what());
    std::abort();
  }
}

// The CSV readers take a path: one file per process, rewritten per input.
const std::filesystem::path& fuzz_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("railvib-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

const std::filesystem::path& csv_file() {
  static const std::filesystem::path file = fuzz_dir() / "input.csv";
  return file;
}

void write_input(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << bytes;
  if (!out) std::abort();  // the harness, not the reader, failed
}

// The value columns `railvib analyze --columns` would name: every header cell
// but time_s (a user names existing columns; a missing one is its own test).
std::vector<std::string> header_columns(const std::string& text) {
  std::vector<std::string> names;
  const std::string header = text.substr(0, text.find('\n'));
  std::size_t begin = 0;
  while (begin <= header.size()) {
    std::size_t end = header.find(',', begin);
    if (end == std::string::npos) end = header.size();
    std::string cell = header.substr(begin, end - begin);
    const auto first = cell.find_first_not_of(" \t\r"), last = cell.find_last_not_of(" \t\r");
    cell = first == std::string::npos ? "" : cell.substr(first, last - first + 1);
    if (!cell.empty() && cell != "time_s") names.push_back(cell);
    begin = end + 1;
  }
  if (names.empty()) names.push_back("v");
  return names;
}

// A private folder per process: one subfolder per example, its files linked,
// and the fuzzed campaign written into thalys-mevergnies/ (the folder of the
// paper's A, B and C studies).
const std::filesystem::path& campaign_file() {
  static const std::filesystem::path file = [] {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("railvib-fuzz-campaign-" + std::to_string(::getpid()));
    for (const auto& example : fs::directory_iterator(RAILVIB_FUZZ_EXAMPLES_DIR)) {
      if (!example.is_directory()) continue;
      const fs::path sub = dir / example.path().filename();
      fs::create_directories(sub);
      for (const auto& f : fs::directory_iterator(example.path())) {
        std::error_code ec;  // already linked by an earlier run of this process id
        fs::create_symlink(f.path(), sub / f.path().filename(), ec);
      }
    }
    return dir / "thalys-mevergnies" / "fuzz-campaign.toml";
  }();
  return file;
}

}  // namespace

int campaign_entry(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  constexpr std::string_view kSet = "--set ";
  while (text.compare(0, kSet.size(), kSet) == 0) {
    const auto end = text.find('\n');
    overrides.push_back(text.substr(kSet.size(), end == std::string::npos ? std::string::npos : end - kSet.size()));
    text.erase(0, end == std::string::npos ? text.size() : end + 1);
  }
  const auto& file = campaign_file();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) std::abort();  // the harness, not the reader, failed
  }
  try {
    (void)campaign::read_plan(file, overrides);
  } catch (const InputError& e) {
    expect_names_file(e, file.string(), true);
  }
  return 0;
}

int study_entry(const std::uint8_t* data, std::size_t size) {
  try {
    (void)parse_study(std::string(reinterpret_cast<const char*>(data), size), kStudyName);
  } catch (const InputError& e) {
    expect_names_file(e, kStudyName);
  }
  return 0;
}

int composition_entry(const std::uint8_t* data, std::size_t size) {
  try {
    const auto doc = study::Document::parse(std::string(reinterpret_cast<const char*>(data), size), kCompositionName);
    (void)study::read_composition(doc->root(), 0.46);  // the Thalys wheel radius (DESIGN §4)
  } catch (const InputError& e) {
    expect_names_file(e, kCompositionName);
  }
  return 0;
}

int csv_entry(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto reader = static_cast<CsvReader>(data[0] % 3);
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  const auto& file = csv_file();
  write_input(file, text);
  try {
    switch (reader) {
      case CsvReader::analyze: (void)analysis::read_time_series(file, header_columns(text)); break;
      case CsvReader::ground_forces: (void)io::read_ground_forces(file); break;
      case CsvReader::profile: (void)irregularity::measured_profile(file); break;
    }
  } catch (const InputError& e) {
    expect_names_file(e, file.string());
  }
  return 0;
}

int npz_entry(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = fuzz_dir() / "input.npz";
  write_input(file, std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    const io::CsvTable t = io::read_table(file);
    // What is read is a table: columns of one length.
    for (const auto& c : t.columns)
      if (c.size() != t.columns.front().size()) std::abort();
  } catch (const InputError& e) {
    expect_names_file(e, file.string());
  }
  return 0;
}

}  // namespace railvib::fuzz
