// railvib plugins: lists the plugins the host can load.
#include <iostream>

#include <railvib/host/plugin_loader.hpp>
#include <railvib/study/study.hpp>

#include "cli.hpp"

namespace railvib::cli {

int run_plugins(int argc, char** argv) {
  po::options_description options("options");
  std::string study;
  bool verbose = false;
  options.add_options()
    ("study", po::value<std::string>(&study), "also search the plugin_path of this study")
    ("verbose,v", po::bool_switch(&verbose), "also print each plugin's summary and the search path");
  po::positional_options_description positional;
  positional.add("study", 1);
  if (!parse(argc, argv, "railvib plugins [STUDY] [-v]",
             "Lists every loadable plugin, one line each: kind name version path.\n"
             "Search order: RAILVIB_PLUGIN_PATH, the study's plugin_path, the built-in folder.",
             options, positional)) {
    return 0;
  }
  std::vector<std::filesystem::path> extra;
  if (!study.empty()) extra = load_study(study).plugin_path;
  PluginLoader loader(extra);
  std::vector<std::string> problems;
  for (const auto& p : loader.list(&problems)) {
    std::cout << p.kind << ' ' << p.name << ' ' << p.version << ' ' << p.path.string() << '\n';
    if (verbose) std::cout << "    " << p.summary << '\n';
  }
  if (verbose) {
    std::cerr << "search path:\n";
    for (const auto& d : loader.search_path()) std::cerr << "  " << d.string() << '\n';
  }
  for (const auto& pr : problems) std::cerr << "warning: " << pr << '\n';
  return 0;
}

}  // namespace railvib::cli
