// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/io/gnuplot.hpp>

#include <railvib/core/error.hpp>

#include <spawn.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace railvib::io {
namespace fs = std::filesystem;

namespace {
fs::path find_gnuplot() {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / "gnuplot";
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return {};
}
}  // namespace

bool gnuplot_available() { return !find_gnuplot().empty(); }

std::string gnuplot_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

bool run_gnuplot(const fs::path& script, const fs::path& working_dir, std::string& why) {
  const fs::path exe = find_gnuplot();
  if (exe.empty()) {
    why = "gnuplot not found on PATH (install gnuplot-nox); the plot script is left in the output";
    return false;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  const std::string wd = working_dir.string();
  const std::string scr = fs::absolute(script).string();
  std::vector<std::string> args = {exe.string(), "-e", "cd " + gnuplot_quote(wd), scr};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    why = "cannot start gnuplot";
    return false;
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    why = "gnuplot failed on " + script.string();
    return false;
  }
  return true;
}

std::string png_terminal(int width_px, int height_px, int font_pt) {
  return "set terminal pngcairo size " + std::to_string(width_px) + "," + std::to_string(height_px) + " noenhanced font '," +
         std::to_string(font_pt) + "'\n";
}

fs::path write_gnuplot_script(const fs::path& dir, const std::string& name, const std::string& script) {
  const fs::path file = dir / (name + ".gp");
  std::ofstream gp(file);
  gp << script;
  gp.close();
  if (!gp) throw InputError({file.string(), 0, 0}, "", "cannot write this file");
  return file;
}

bool plot_figure(const fs::path& dir, const std::string& name, const std::string& script, std::string& why) {
  return run_gnuplot(write_gnuplot_script(dir, name, script), dir, why);
}

}  // namespace railvib::io
