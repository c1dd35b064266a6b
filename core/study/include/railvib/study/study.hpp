// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Study: a whole study file (format 1, DESIGN §5) read and checked at once.
// Every section present is parsed and validated when the study is loaded,
// so a typo anywhere fails every command, at its own file:line:column. A
// module that adds a section adds one optional member and one reader call.
// Plugins are made only when a command needs them: [foundation] and
// [simulation.<integrator>] are checked by their plugin when it is made
// (loading a study with model = "impedance-fitted" runs no fit).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <railvib/host/plugin_loader.hpp>
#include <railvib/irregularity/irregularity_config.hpp>
#include <railvib/soil/footprint.hpp>
#include <railvib/soil/soil_config.hpp>
#include <railvib/study/document.hpp>
#include <railvib/study/moving_load_config.hpp>
#include <railvib/study/simulation_config.hpp>
#include <railvib/track/track_config.hpp>
#include <railvib/vehicle/vehicle_config.hpp>

namespace railvib {

/// [foundation]: the plugin name and its own parameters.
struct FoundationSpec {
  std::string model;
  SourceLocation where;
  Parameters parameters;
};

/// [receptance]: the frequency grid, f_min..f_max in steps of f_step (Hz).
struct ReceptanceConfig {
  double f_min_hz = 1.0;
  double f_max_hz = 200.0;
  double f_step_hz = 0.5;
  [[nodiscard]] std::vector<double> frequencies_hz() const;
  /// Throws InputError naming the field: 0 ≤ f_min < f_max, f_step > 0, at
  /// most 10⁷ frequencies.
  void validate() const;
};

struct Study {
  std::shared_ptr<study::Document> document;
  std::string title;
  std::vector<std::filesystem::path> plugin_path;  ///< resolved against the study's folder
  std::optional<track::TrackConfig> track;
  std::optional<FoundationSpec> foundation;
  std::optional<ReceptanceConfig> receptance;
  std::optional<vehicle::VehicleConfig> vehicle;  ///< [vehicle] (docs/vehicle.md)
  std::optional<soil::SoilConfig> soil;  ///< [soil]; its layers also reach the [foundation] plugin (plugin_context)
  std::optional<irregularity::IrregularityConfig> irregularity;  ///< [irregularity]
  std::optional<SimulationConfig> simulation;  ///< [simulation]
  std::optional<study::MovingLoadConfig> moving_load;  ///< [moving_load] (docs/moving-load.md)

  [[nodiscard]] const std::filesystem::path& file() const { return document->file(); }
  /// The plugin host with this study's plugin_path, gated unless study
  /// plugins are allowed (study_plugins_allowed(), docs/plugins.md).
  [[nodiscard]] PluginLoader plugin_loader() const;
  /// What a foundation plugin is told of the site: the [soil] layers and the
  /// [track] geometry, where the study has them.
  [[nodiscard]] PluginContext plugin_context() const;

  /// The section, or an InputError naming the study file and the section.
  [[nodiscard]] const track::TrackConfig& require_track() const;
  [[nodiscard]] const ReceptanceConfig& require_receptance() const;
  [[nodiscard]] const vehicle::VehicleConfig& require_vehicle() const;
  [[nodiscard]] const soil::SoilConfig& require_soil() const;
  [[nodiscard]] const SimulationConfig& require_simulation() const;
  /// The sleeper footprint the free field loads the soil with: length × width
  /// of [track.sleeper], or a point when the file says footprint = "point".
  /// Neither: InputError at [track.sleeper] (no silent fallback: point loads
  /// raise PPV by ~50 % at 9–15 m on the Thalys example, docs/study-file.md).
  [[nodiscard]] soil::Footprint free_field_footprint() const;
  /// Makes the [foundation] plugin with the plugin context (a new object each
  /// call); InputError when the study has no [foundation].
  [[nodiscard]] std::shared_ptr<const Foundation> require_foundation() const;
};

/// Loads and validates a study; `overrides` are "dotted.key=value" strings.
[[nodiscard]] Study load_study(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
/// Same from TOML text (tests); `name` stands for the file name.
[[nodiscard]] Study parse_study(const std::string& text, const std::string& name,
                                const std::vector<std::string>& overrides = {});

}  // namespace railvib

// What a study runs (the adapters over the library), for the callers of
// load_study that go on to run it.
#include <railvib/study/builders.hpp>
#include <railvib/study/simulation.hpp>
