// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared pieces of the `railvib` commands: option parsing with --help, the
// study/-o/--set options, and the exit-code policy (0 success, 1 failure with
// a message, 2 usage error).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include <railvib/io/output_dir.hpp>
#include <railvib/io/run_output.hpp>
#include <railvib/study/study.hpp>

namespace railvib::cli {

namespace po = boost::program_options;

/// A sub-command: `railvib NAME …`. `run` gets argv with argv[0] = NAME.
struct Command {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv);
};

/// The options every study command shares.
struct StudyArgs {
  std::filesystem::path study;
  std::filesystem::path output;
  std::vector<std::string> overrides;
};

/// Adds STUDY (positional), -o/--output and --set to `options`.
void add_study_options(po::options_description& options, po::positional_options_description& positional,
                       StudyArgs& args, const char* default_output);

/// A command that reads one study file: STUDY, -o/--output and --set
/// (add_study_options) first, then the command's own options, added to
/// `options` before parse().
struct StudyCommand {
  explicit StudyCommand(const char* default_output);
  po::options_description options{"options"};
  po::positional_options_description positional;
  StudyArgs args;
  /// As cli::parse: false after printing help; throws po::error on a usage error.
  bool parse(int argc, char** argv, const std::string& usage, const std::string& description);
  /// The study with its --set overrides.
  [[nodiscard]] Study load() const;
};

/// Adds --format csv|npz: the file format of the time series a command
/// writes (docs/outputs.md); `format` is set to the choice, csv by default.
void add_format_option(po::options_description& options, io::SeriesFormat& format);

/// Parses argv; returns false after printing help when --help was given.
/// Throws po::error on a usage error.
bool parse(int argc, char** argv, const std::string& usage, const std::string& description,
           po::options_description& options, const po::positional_options_description& positional);

/// A figure: writes `script` as NAME.gp into the output, runs gnuplot there
/// and keeps NAME.png. Without gnuplot, or when it fails, the script stays
/// and a warning names the figure on stderr ("railvib COMMAND: warning: …").
void plot(io::OutputDir& out, const std::string& command, const std::string& name, const std::string& script);

}  // namespace railvib::cli
