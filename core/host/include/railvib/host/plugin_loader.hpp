// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// PluginLoader: finds, checks and loads railvib plugins (DESIGN §2).
//
// Search order for a plugin named NAME (file railvib_plugin_NAME.so):
//   1. the folders of the RAILVIB_PLUGIN_PATH environment variable (':'-separated),
//   2. the study's `plugin_path` folders,
//   3. the built-in folder: <folder of librailvib_host>/railvib/plugins (the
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

/// A study file must not run code by surprise (docs/plugins.md): libraries
/// found in a study's plugin_path load only when the user allows it, with
/// `railvib --allow-study-plugins` or RAILVIB_ALLOW_STUDY_PLUGINS=1.
/// Either opt-in allows: set_study_plugins_allowed(true) in code (process-
/// wide), or the environment variable equal to "1".
[[nodiscard]] bool study_plugins_allowed();
void set_study_plugins_allowed(bool allowed);

class PluginLoader {
 public:
  /// `study_paths`: the study's plugin_path, already resolved. With
  /// `gate_study_paths` (what Study::plugin_loader() passes unless study
  /// plugins are allowed) a plugin found there is refused with PluginError,
  /// naming the library and how to allow it; list() then reports such files
  /// without loading them. Paths given in code are the caller's choice: no gate.
  explicit PluginLoader(std::vector<std::filesystem::path> study_paths = {}, bool gate_study_paths = false);

  /// True when `dir` (an entry of search_path()) is a gated study folder.
  [[nodiscard]] bool gated(std::size_t search_path_index) const;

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

  /// The same from the typed parameters of a built-in plugin
  /// (railvib/foundations/parameters.hpp, railvib/integrators/parameters.hpp):
  /// validate(), then the plugin Typed::plugin from Typed::parameters().
  template <class Typed>
    requires requires(const Typed& t) { Typed::plugin; t.parameters(); }
  [[nodiscard]] std::shared_ptr<Foundation> make_foundation(const Typed& typed, const PluginContext& context = {}) const {
    typed.validate();
    return make_foundation(Typed::plugin, typed.parameters(), context);
  }
  template <class Typed>
    requires requires(const Typed& t) { Typed::plugin; t.parameters(); }
  [[nodiscard]] std::shared_ptr<Integrator> make_integrator(const Typed& typed) const {
    typed.validate();
    return make_integrator(Typed::plugin, typed.parameters());
  }

  /// The built-in plugin folder next to the core library.
  [[nodiscard]] static std::filesystem::path builtin_dir();

  /// File name of the plugin called `name`.
  [[nodiscard]] static std::string file_name(const std::string& name);

 private:
  [[nodiscard]] std::shared_ptr<void> make(plugin::Kind kind, const std::string& name, const Parameters& parameters,
                                           const PluginContext& context, std::string& who) const;
  std::vector<std::filesystem::path> path_;
  std::size_t study_begin_ = 0, study_end_ = 0;  ///< the study's entries in path_
  bool gate_study_paths_ = false;
};

/// The context of a foundation under `track` on the soil `soil_layers`
/// (top to bottom, half-space last; empty: no soil known).
[[nodiscard]] PluginContext foundation_context(const track::TrackConfig& track,
                                               const std::vector<soil::Layer>& soil_layers = {});

}  // namespace railvib
