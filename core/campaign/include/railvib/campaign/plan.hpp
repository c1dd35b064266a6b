// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A study campaign (docs/study.md): the paper's §7 as one file. It names
// configurations (a study file each, plus overrides), the number of rail
// irregularity samples, whether to add a smooth-rail run, and optional sweeps
// over any study key. read_plan() expands it into cases and loads and checks
// every configuration's study at every sweep point up front, so that a bad
// file fails before anything runs or is written, at the campaign file's key;
// it keeps none of them (run_plan parses a point's study again once, when
// its first case runs), so a plan's memory is a few dozen bytes per case.
//
//   format = 1
//   title = "…"
//   seeds = 10                    irregularity samples per configuration
//   smooth = true                 also a run of each configuration on a smooth rail
//   reference = "A"               configuration the differences are taken against
//   fitted_reference = true       Fig. 9 adds its track on the CLM fitted to its soil
//   soil_reference = false        … and on the exact layered soil (costly)
//   [[configuration]]
//   name = "A"                    folder name and legend key
//   label = "model A, Winkler"    legend text
//   file = "A.toml"               a study file, relative to this file
//   set = ["vehicle.model=A"]     overrides (the syntax of --set)
//   [sweep]
//   vehicle.speed_kmh = [200, 250, 300]   any study key, crossed with the seeds
#include <filesystem>
#include <cstdint>
#include <string>
#include <vector>

#include <railvib/study/study.hpp>

namespace railvib::campaign {

/// One configuration of the campaign file.
struct Configuration {
  std::string name;
  std::string label;
  std::filesystem::path file;
  std::vector<std::string> overrides;
  SourceLocation where;  ///< of its table in the campaign file
};

/// One swept study key and its values (as --set values, TOML syntax).
struct Sweep {
  std::string key;              ///< dotted study key, e.g. "vehicle.speed_kmh"
  std::vector<std::string> values;  ///< e.g. "250", "\"clm\""
  std::vector<double> numbers;  ///< the values when they are numbers (for plots), else empty
  SourceLocation where;
};

/// What a case varies: the irregularity sample (seed), or the smooth rail.
struct Sample {
  bool smooth = false;
  unsigned long long seed = 0;  ///< irregularity seed (unused when smooth)
};

/// One run: a configuration at one sweep point on one sample.
struct Case {
  std::size_t configuration = 0;  ///< index into Plan::configurations
  std::size_t point = 0;          ///< index of the sweep point (0 without a sweep)
  Sample sample;
  std::string folder;             ///< relative output folder, e.g. "A", "A/seed_2", "A-speed_kmh_250/smooth"
};

struct Plan {
  std::filesystem::path file;
  std::string title;
  int seeds = 1;
  bool smooth = true;
  std::size_t reference = 0;
  bool fitted_reference = true;  ///< Fig. 9: the reference track on the CLM fitted to its [soil]
  bool soil_reference = false;   ///< Fig. 9: … and on the exact layered soil (costly: ~30 s CPU for Table 3)
  std::vector<Configuration> configurations;
  std::vector<Sweep> sweeps;
  /// Sweep points: the cartesian product of the sweeps' values, the first
  /// sweep varying slowest; one empty point without a sweep.
  std::vector<std::vector<std::size_t>> points;
  std::vector<Case> cases;  ///< configuration-major, then point, then samples (smooth last)
  std::vector<std::string> overrides;  ///< --set, applied to every configuration's study
  /// Per configuration and point [configuration · points + point]: a digest
  /// of its checked study as TOML (case_record.hpp, the case hash).
  std::vector<std::uint64_t> study_digests;
  /// Per configuration and point, as study_digests: an estimate of one run's
  /// cost (time steps × unknowns, estimate_run_cost()), for the run order.
  std::vector<double> run_costs;

  /// Folder of a configuration at a sweep point ("A", "A-speed_kmh_250").
  [[nodiscard]] std::string point_folder(std::size_t configuration, std::size_t point) const;
  /// "speed_kmh = 250, …" for a point ("" without a sweep).
  [[nodiscard]] std::string point_label(std::size_t point) const;
  /// The --set list of a configuration at a point: its own, the plan's, the sweep values.
  [[nodiscard]] std::vector<std::string> point_overrides(std::size_t configuration, std::size_t point) const;
  /// The study of a configuration at a point, loaded again (read_plan checked it).
  [[nodiscard]] Study point_study(std::size_t configuration, std::size_t point) const;
  /// The study of case `i`: its point's study with its sample applied.
  [[nodiscard]] Study case_study(std::size_t i) const;
  /// `study` (a point's) with the sample of case `i` applied.
  void apply_sample(std::size_t i, Study& study) const;
  /// Cases `todo` (indices into `cases`) in the order they are handed out:
  /// the costliest points first (run_costs), each point's cases together and
  /// in plan order. Longest-first keeps the last cases short, so ranks or
  /// threads finish close together; results do not depend on the order.
  [[nodiscard]] std::vector<std::size_t> run_order(std::vector<std::size_t> todo) const;
};

/// A rough cost of one run of `study` (0 when it has no simulation): its
/// time steps (the passage's duration over dt, the duration as
/// coupled::passage() takes it by default) times its unknowns (the track's
/// rail, sleeper and foundation DOFs, estimated from the track, and the
/// vehicle's bodies). Only the ratios between runs matter.
[[nodiscard]] double estimate_run_cost(const Study& study);

/// Reads a campaign file (or a plain study file: one configuration, named by
/// its stem) and loads every case's study. Throws InputError naming the
/// campaign file and key (a study's own error is carried in the message).
/// `seeds` > 0 replaces the file's `seeds`.
[[nodiscard]] Plan read_plan(const std::filesystem::path& file, const std::vector<std::string>& overrides = {}, int seeds = 0);

}  // namespace railvib::campaign
