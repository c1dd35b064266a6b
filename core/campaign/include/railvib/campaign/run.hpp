// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Running a campaign plan (plan.hpp): for each configuration (at each sweep
// point) its receptance; for each case the coupled simulation (paper §5),
// the free field at the receivers (§6) and the analysis (§7: peaks, spectra,
// PPV, KB_Fmax, attenuation fits). Everything runs in memory through the
// library; each case's files (the CSV contracts of `railvib receptance`,
// `simulate` and `freefield`, DESIGN §6) are written into `folder`.
//
// First the receptances (one per configuration and sweep point), then the
// cases, each whole (simulation, free field, analysis, its files and its
// completion marker, case_record.hpp) on one worker: the cases are shared
// among `threads` workers of this process, or among MPI ranks by a
// CaseDistributor (docs/mpi.md). The process that gathers streams each
// record to disk (a failed case's into its folder's case.failed, the others
// are in their completion markers) and keeps none: memory per process does
// not grow with the campaign. A case's numbers depend on nothing but the
// case, so they are the same, bit for bit, for any thread or rank count and
// any completion order. The soil transfer functions (the free field's costly
// part) are built once per distinct site and record shape in each process
// and shared by every case of it there; likewise each configuration × sweep
// point's study is parsed and its models (track on its foundation, vehicle,
// site; study/builders.hpp) are built once per process, each case adding
// only its rail sample, with the same numbers as a case built alone. Each
// point's folder gets the configuration's effective study.toml and a
// run.json (issue 23).
//
// A case that throws railvib::Error is recorded as failed with its reason
// (CaseResult::ok, error) and the others go on.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <railvib/analysis/attenuation.hpp>
#include <railvib/campaign/plan.hpp>
#include <railvib/campaign/train_geometry.hpp>
#include <railvib/io/run_output.hpp>
#include <railvib/irregularity/irregularity_config.hpp>
#include <railvib/soil/free_field.hpp>
#include <railvib/track/receptance.hpp>

namespace railvib::campaign {

/// Called as stages and cases advance: (stage, fraction done 0..1).
using ProgressFn = std::function<void(const std::string& stage, double fraction)>;
/// Called as one case advances: (its folder, fraction done 0..1; 1 when it is finished).
using CaseProgressFn = std::function<void(const std::string& folder, double fraction)>;

/// Shares the cases of a plan among processes (docs/mpi.md). run_plan() uses
/// the local one (this process, `threads` workers) unless given another
/// (campaign/mpi.hpp makes the MPI one).
class CaseDistributor {
 public:
  virtual ~CaseDistributor() = default;
  /// This process gathers the results and writes the report.
  [[nodiscard]] virtual bool root() const = 0;
  /// Number of processes.
  [[nodiscard]] virtual int size() const = 0;
  /// On the root, `first()` runs first on the root's compute side; then
  /// every case of `todo` (root's list; other processes pass anything) is run
  /// exactly once by `work(i)` in some process, which returns its record
  /// (case_record.hpp); the root calls `gather(i, record)` for each, one at a
  /// time. Returns when every case is done (on every process).
  virtual void run(const std::vector<std::size_t>& todo, const std::function<void()>& first,
                   const std::function<std::string(std::size_t)>& work,
                   const std::function<void(std::size_t, std::string&&)>& gather) = 0;
  /// Waits for every process.
  virtual void barrier() = 0;
};

struct RunOptions {
  int threads = 0;  ///< workers for the cases of a stage (≤ 0: the hardware's)
  propagation::FreeFieldOptions free_field{};
  /// Where soil transfer functions are kept between runs (empty: not kept);
  /// see propagation::FreeFieldModel.
  std::filesystem::path cache_dir{};
  ProgressFn progress{};
  CaseProgressFn case_progress{};
  /// Skip the cases whose folder under `folder` holds a completion marker
  /// with the case's parameter hash (case_record.hpp); their records are read
  /// back from it.
  bool resume = false;
  /// Shares the cases among processes (nullptr: all in this one).
  CaseDistributor* distributor = nullptr;
  /// File format of each run's time series (ground_forces, central_force,
  /// contact_forces, ground_velocity); `railvib study --format`.
  io::SeriesFormat series_format = io::SeriesFormat::csv;
  /// Reads a measured rail profile (irregularity kind "profile"); each file
  /// is read once per process and shared by its cases. Empty:
  /// irregularity::measured_profile().
  irregularity::MeasuredProfileReader read_measured_profile{};
};

/// The per-case numbers the statistics and the report use.
struct CaseResult {
  bool ok = true;     ///< false: the case threw railvib::Error, `error` says why, the numbers are unset
  std::string error;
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
  bool free_field_built = false;       ///< this case built its soil transfer functions (the first of its site in its process)
  bool free_field_from_cache = false;  ///< … and read them from the cache
};

struct ConfigurationReceptance {
  std::vector<double> frequency_hz;
  track::Receptance receptance;
  std::string label;  ///< for a reference: its legend
};

/// What a run keeps in memory: the receptances the report draws, counts and
/// timings. The cases' records are on disk, in their folders' markers
/// (case_record.hpp: read_case_record), written as each case finished.
struct CampaignResult {
  std::vector<ConfigurationReceptance> receptance;  ///< [configuration], at the first sweep point (the others: files only)
  /// The reference configuration's track on the CLM fitted to its soil and,
  /// when the plan asks, on the exact layered soil (paper Fig. 9).
  std::vector<ConfigurationReceptance> reference_receptance;
  struct Stage {
    std::string name;
    double seconds = 0;
  };
  std::vector<Stage> stages;
  std::size_t free_field_models = 0;  ///< soil transfer-function sets built or read (each process its own)
  std::size_t free_field_cached = 0;  ///< of which read from the cache
  std::size_t resumed = 0;            ///< cases read back from their completion marker
  std::size_t failed = 0;             ///< cases that failed (CaseResult::ok false)
};

/// Whether the report draws this case's time series (the first run of each
/// configuration at the first sweep point, its first irregular and its
/// smooth run); the others keep their scalars only (report.hpp).
[[nodiscard]] bool shows_series(const Plan& plan, std::size_t i);

/// The nominal part of a track: sleepers [2·n_t, n − 1 − 2·n_t], n_t the
/// transition sleepers at each end (one transition length clear of the
/// stiffening zone, where the wheels' response has settled); the whole
/// track when that leaves fewer than 3.
[[nodiscard]] std::pair<int, int> nominal_sleepers(const track::TrackConfig& t);

/// Runs every case of `plan`, writing its files and its marker under
/// `folder`. On the root (and without a distributor) the result holds the
/// counts and the receptances; elsewhere only the stages.
[[nodiscard]] CampaignResult run_plan(const Plan& plan, const std::filesystem::path& folder, const RunOptions& options = {});

}  // namespace railvib::campaign
