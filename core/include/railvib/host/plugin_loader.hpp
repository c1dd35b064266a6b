#pragma once
// PluginLoader: finds, checks and loads railvib plugins (DESIGN §2).
//
// Search order for a plugin named NAME (file railvib_plugin_NAME.so):
//   1. the folders of the RAILVIB_PLUGIN_PATH environment variable (':'-separated),
//   2. the study's `plugin_path` folders,
//   3. the built-in folder: <folder of librailvib_core>/railvib/plugins (the
//      build tree mirrors the install tree, so this holds in both).
// The first file found wins. The loader checks the ABI version, the kind and
// the name in the descriptor; every object it makes keeps its library loaded.
// Failures throw PluginError with every path tried and the names available.
// Every object returned is wrapped in the host's contract checks
// (src/host/checked_plugins.hpp, docs/plugins.md): a foundation's triplets
// in range, finite and symmetric, site.dof range-checked, an integrator's
// state finite after each step; a breach throws PluginError naming the
// plugin's name and path.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <railvib/core/parameters.hpp>
#include <railvib/plugin/context.hpp>
#include <railvib/plugin/foundation.hpp>
#include <railvib/plugin/integrator.hpp>
#include <railvib/track/track_config.hpp>

namespace railvib {

struct PluginInfo {
  std::string kind;
  std::string name;
  std::string version;
  std::string summary;
  std::filesystem::path path;
};

class PluginLoader {
 public:
  /// `study_paths`: the study's plugin_path, already resolved.
  explicit PluginLoader(std::vector<std::filesystem::path> study_paths = {});

  [[nodiscard]] const std::vector<std::filesystem::path>& search_path() const noexcept { return path_; }

  /// Every loadable plugin on the search path (first of each name). Files that
  /// look like plugins but fail to load are described in `problems`.
  [[nodiscard]] std::vector<PluginInfo> list(std::vector<std::string>* problems = nullptr) const;

  /// Makes a foundation / integrator from its study-file section (and what
  /// is known of the site, for a foundation). Parameter errors come back as
  /// InputError; load errors and broken plugins as PluginError.
  [[nodiscard]] std::shared_ptr<Foundation> make_foundation(const std::string& name, const Parameters& parameters,
                                                            const PluginContext& context = {}) const;
  [[nodiscard]] std::shared_ptr<Integrator> make_integrator(const std::string& name,
                                                            const Parameters& parameters) const;

  /// The built-in plugin folder next to the core library.
  [[nodiscard]] static std::filesystem::path builtin_dir();

  /// File name of the plugin called `name`.
  [[nodiscard]] static std::string file_name(const std::string& name);

 private:
  [[nodiscard]] std::shared_ptr<void> make(plugin::Kind kind, const std::string& name, const Parameters& parameters,
                                           const PluginContext& context, std::string& who) const;
  std::vector<std::filesystem::path> path_;
};

/// The context of a foundation under `track` on the soil `soil_layers`
/// (top to bottom, half-space last; empty: no soil known).
[[nodiscard]] PluginContext foundation_context(const track::TrackConfig& track,
                                               const std::vector<soil::Layer>& soil_layers = {});

}  // namespace railvib
