// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Runs the railvib program as a user would and captures what it says.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace railvib::testing {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A fresh scratch folder, removed at the end of the scope.
struct ScratchDir {
  std::filesystem::path path;
  explicit ScratchDir(const std::string& tag)
      : path(std::filesystem::temp_directory_path() / ("railvib-" + tag + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() { std::filesystem::remove_all(path); }
};

/// Runs `railvib ARGS` (ARGS already shell-quoted where needed).
inline CliResult run_cli(const std::string& args, const ScratchDir& scratch) {
  const auto out = scratch.path / "stdout.txt";
  const auto err = scratch.path / "stderr.txt";
  const std::string cmd = std::string("'") + RAILVIB_CLI + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// Writes `text` into the scratch folder as `name`; returns its path.
inline std::filesystem::path write_file(const ScratchDir& scratch, const std::string& name, const std::string& text) {
  const auto p = scratch.path / name;
  std::ofstream(p) << text;
  return p;
}

inline std::string example_study(const std::string& rel) { return std::string(RAILVIB_SOURCE_DIR) + "/examples/" + rel; }

}  // namespace railvib::testing
