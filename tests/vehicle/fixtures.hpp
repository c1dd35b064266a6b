// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared inputs for the vehicle tests: a small articulated composition (two
// carbodies on three bogies, the middle one shared) as study-file text, and
// helpers to edit it into bad inputs.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "support/vehicle_toml.hpp"

namespace railvib::test {

/// Two carbodies on three bogies of one type, the middle bogie shared (Jacobs).
inline vehicle::Composition two_car_composition() {
  vehicle::Composition c;
  c.bogie_types.push_back({"T", 3000, 2500, 2000, {1.25, -1.25}, {2e6, 30e3}, {1e6, 20e3}, {}});
  c.carbodies.push_back({"car-1", 30000, 1.2e6, 0, {}});
  c.carbodies.push_back({"car-2", 25000, 0.9e6, -18, {}});
  c.bogies.push_back({"b1", 0, 8, {0}, {}});
  c.bogies.push_back({"b2", 0, -9, {0, 1}, {}});
  c.bogies.push_back({"b3", 0, -27, {1}, {}});
  return c;
}

/// two_car_composition() as a study file (its first bogie type's mass on line 7).
inline const std::string kTwoCarStudy =
    "format = 1\n[vehicle]\nmodel = \"C\"\nhertz_constant = 1.0e11\n" + testing::composition_toml(two_car_composition());

/// `text` with the first occurrence of `from` replaced by `to` (which must exist).
inline std::string edit(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("fixture edit: '" + from + "' not found");
  return text.replace(at, from.size(), to);
}

/// A fresh folder under the system temp folder, removed on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("railvib-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::ofstream(p) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace railvib::test
