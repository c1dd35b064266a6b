// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The decoupling hypothesis, checked (issue 21 item 4; Kouroussis et al. 2013
// §7.2.3: track and soil may be solved apart "when the soil is sufficiently
// rigid with respect to the ballast"). For one study, on the infinite track
// of the 2.5-D model (propagation/moving_load.hpp) under the quasi-static
// axle loads at the study's speed, the peak ground velocity at the [soil]
// receivers by two routes on the same wavenumber grid and low-pass:
//   coupled:   the track on the soil, U_j = H_j(k, kv) · F_c(k, kv) · P̃(k)
//   decoupled: the track's quasi-static ground force on a rigid subgrade
//              applied to the soil, U_j = H_j(k, kv) · F_r(k, 0) · P̃(k)
// (H_j the soil's line flexibility at receiver j, F the force per unit
// length into the ground per N of rail load). Only the coupling differs:
// not the finite track of `freefield --synthetic --rigid-subgrade`, whose
// axles stepping onto its first sleeper radiate more than the passage
// itself at Mévergnies (docs/moving-load.md).
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <railvib/campaign/plan.hpp>
#include <railvib/study/study.hpp>

namespace railvib::campaign {

struct HypothesisOptions {
  double f_max_hz = 80;           ///< both routes' low-pass (quasi-static field; keeps the check cheap)
  double threshold_percent = 10;  ///< a larger PPV difference warns
  int threads = 0;                ///< ≤ 0: hardware concurrency
  /// A folder where each check is kept (decoupling-<hash>.txt, its inputs
  /// written out in full at its head) and read back when the same inputs
  /// come again, to the bit; empty: always computed. `railvib study` uses
  /// the soil cache (default_cache_dir; --no-cache: none).
  std::filesystem::path cache_dir{};
};

struct HypothesisCheck {
  double speed_m_s = 0;
  double rayleigh_speed_m_s = 0;  ///< of the top layer's own half-space
  std::vector<double> receivers_m;
  std::vector<double> ppv_coupled_m_s, ppv_decoupled_m_s;
  double max_difference_percent = 0;  ///< max over receivers of |coupled − decoupled| / decoupled
  double seconds = 0;                 ///< wall time of the check
  bool from_cache = false;            ///< read from HypothesisOptions::cache_dir
  [[nodiscard]] double speed_ratio() const { return speed_m_s / rayleigh_speed_m_s; }
};

/// Throws InputError (through propagation::moving_load_setup) when the study
/// cannot take the moving-load model, and for a study without [soil]
/// receivers (soil.receivers).
[[nodiscard]] HypothesisCheck check_decoupling(const Study& study, const HypothesisOptions& options = {});

/// One findings-table row per configuration with a [soil] (`studies`: by
/// configuration index of `plan`), with a warning in the row and through
/// `warn` when the difference passes the threshold; a study that cannot be
/// checked (any railvib::Error of check_decoupling) gets a row saying why.
void decoupling_rows(std::ostream& md, const Plan& plan, const std::map<std::size_t, Study>& studies,
                     const std::function<void(const std::string&)>& warn, const HypothesisOptions& options = {});

}  // namespace railvib::campaign
