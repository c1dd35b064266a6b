#pragma once
// Running a campaign plan (plan.hpp): for each configuration (at each sweep
// point) its receptance; for each case the coupled simulation (paper §5),
// the free field at the receivers (§6) and the analysis (§7: peaks, spectra,
// PPV, KB_Fmax, attenuation fits). Everything runs in memory through the
// library; each case's files (the CSV contracts of `railvib receptance`,
// `simulate` and `freefield`, DESIGN §6) are written into `folder`.
//
// Stages run one after the other, the cases of a stage in parallel
// (parallel_for, cases interleaved over `threads` workers, each case on one
// thread): so a case's numbers do not depend on the thread count, bit for
// bit. The soil transfer functions (the free field's costly part) are built
// once per distinct site and record shape and shared by every case of it.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <railvib/analysis/attenuation.hpp>
#include <railvib/campaign/plan.hpp>
#include <railvib/campaign/train_geometry.hpp>
#include <railvib/propagation/free_field.hpp>
#include <railvib/track/receptance.hpp>

namespace railvib::campaign {

/// Called as stages and cases advance: (stage, fraction done 0..1).
using ProgressFn = std::function<void(const std::string& stage, double fraction)>;

struct RunOptions {
  int threads = 0;  ///< workers for the cases of a stage (≤ 0: the hardware's)
  propagation::FreeFieldOptions free_field{};
  /// Where soil transfer functions are kept between runs (empty: not kept);
  /// see propagation::FreeFieldModel.
  std::filesystem::path cache_dir{};
  ProgressFn progress{};
};

/// The per-case numbers the statistics and the report use.
struct CaseResult {
  double dt_s = 0;
  std::vector<double> time_s;
  int central_sleeper = 0;
  int nominal_first = 0, nominal_last = 0;  ///< nominal sleepers (inclusive), see nominal_sleepers()
  std::vector<double> central_force_n;      ///< ground force under the central sleeper (positive downward)
  std::vector<double> sleeper_peak_n;       ///< per sleeper, max over time
  std::vector<double> distribution_n;       ///< per sleeper, at the instant of the central peak
  double central_peak_n = 0;
  double nominal_peak_n = 0;                ///< max over time and nominal sleepers
  TrainGeometry train;
  double carriage_peak_hz = 0, axle_peak_hz = 0;  ///< refined spectral peaks near f_c and f_a
  double suppression = 0;  ///< amplitude at f_a/2 over the largest f_c-harmonic amplitude below f_a
  std::vector<double> receivers_m;
  std::vector<std::vector<double>> velocity_m_s;  ///< [receiver][sample]
  std::vector<double> ppv_m_s, kb_fmax;
  double velocity_peak_hz = 0;  ///< spectral peak of the nearest receiver's velocity, 2..100 Hz
  bool has_fits = false;
  analysis::PowerLawFit ppv_fit, kb_fit;
  double simulate_s = 0, free_field_s = 0;
};

struct ConfigurationReceptance {
  std::vector<double> frequency_hz;
  track::Receptance receptance;
  std::string label;  ///< for a reference: its legend
};

struct CampaignResult {
  std::vector<CaseResult> cases;                   ///< as plan.cases
  std::vector<ConfigurationReceptance> receptance;  ///< [configuration · points + point]
  /// The reference configuration's track on the CLM fitted to its soil and,
  /// when the plan asks, on the exact layered soil (paper Fig. 9).
  std::vector<ConfigurationReceptance> reference_receptance;
  struct Stage {
    std::string name;
    double seconds = 0;
  };
  std::vector<Stage> stages;
  std::size_t free_field_models = 0;  ///< distinct soil transfer-function sets used
  std::size_t free_field_cached = 0;  ///< of which read from the cache
};

/// The nominal part of a track: sleepers [2·n_t, n − 1 − 2·n_t], n_t the
/// transition sleepers at each end (one transition length clear of the
/// stiffening zone, where the wheels' response has settled); the whole
/// track when that leaves fewer than 3.
[[nodiscard]] std::pair<int, int> nominal_sleepers(const track::TrackConfig& t);

/// Runs every case of `plan`, writing its files under `folder`.
[[nodiscard]] CampaignResult run_plan(const Plan& plan, const std::filesystem::path& folder, const RunOptions& options = {});

}  // namespace railvib::campaign
