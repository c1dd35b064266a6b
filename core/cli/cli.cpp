// SPDX-License-Identifier: BSD-3-Clause
#include "cli.hpp"

#include <fstream>
#include <iostream>

#include <railvib/core/error.hpp>
#include <railvib/io/gnuplot.hpp>
#include <railvib/io/provenance.hpp>

namespace railvib::cli {

void add_study_options(po::options_description& options, po::positional_options_description& positional,
                       StudyArgs& args, const char* default_output) {
  options.add_options()
    ("study", po::value<std::filesystem::path>(&args.study)->required(), "study file (TOML, format 1)")
    ("output,o", po::value<std::filesystem::path>(&args.output)->default_value(default_output),
     "output folder; written only when the command succeeds")
    ("set", po::value<std::vector<std::string>>(&args.overrides)->composing(),
     "override a study key, e.g. --set track.sleepers=80 (repeatable)");
  positional.add("study", 1);
}

StudyCommand::StudyCommand(const char* default_output) { add_study_options(options, positional, args, default_output); }

bool StudyCommand::parse(int argc, char** argv, const std::string& usage, const std::string& description) {
  return cli::parse(argc, argv, usage, description, options, positional);
}

Study StudyCommand::load() const { return load_study(args.study, args.overrides); }

void add_format_option(po::options_description& options, io::SeriesFormat& format) {
  options.add_options()("format", po::value<std::string>()->default_value("csv")->notifier([&format](const std::string& v) {
    const auto f = io::parse_series_format(v);
    if (!f) throw po::error("--format: unknown format '" + v + "' (expected csv or npz)");
    format = *f;
  }), "file format of the time series: csv (text, the default) or npz (NumPy's zip of float64 arrays, as numpy.savez; "
      "numpy.load reads it; docs/outputs.md)");
}

bool parse(int argc, char** argv, const std::string& usage, const std::string& description,
           po::options_description& options, const po::positional_options_description& positional) {
  options.add_options()("help,h", "show this help");
  po::variables_map vm;
  po::store(po::command_line_parser(argc, argv).options(options).positional(positional).run(), vm);
  if (vm.count("help")) {
    std::cout << "usage: " << usage << "\n\n" << description << "\n\n" << options << "\n";
    return false;
  }
  po::notify(vm);
  int threads = 0;
  if (vm.count("threads")) {
    threads = vm["threads"].as<int>();
    if (threads < 0) throw po::error("--threads must be >= 0 (0: all cores), got " + std::to_string(threads));
  }
  io::set_run_options(vm.count("set") ? vm["set"].as<std::vector<std::string>>() : std::vector<std::string>{}, threads);
  return true;
}

void plot(io::OutputDir& out, const std::string& command, const std::string& name, const std::string& script) {
  (void)out.file(name + ".gp");
  std::string why;
  if (!io::plot_figure(out.staging(), name, script, why)) {
    std::cerr << "railvib " << command << ": warning: " << name << ".png not made: " << why << "\n";
  } else {
    (void)out.file(name + ".png");
  }
}

}  // namespace railvib::cli
