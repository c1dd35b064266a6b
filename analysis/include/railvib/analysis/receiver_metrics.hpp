// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The receiver metrics of a run (paper §7.3, Figs. 17-18): PPV and KB_Fmax of
// the ground velocity at each receiver (vibration_metrics.hpp) and their
// attenuation with distance, y = A d^-n (attenuation.hpp), as `railvib
// freefield`, `moving-load` and every run of `railvib study` compute and
// write them: metrics.csv (receiver_m, ppv_m_s, kb_fmax) and attenuation.csv
// (quantity, A, n, r2). The time series beside them: io/run_output.hpp.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <railvib/analysis/attenuation.hpp>

namespace railvib::analysis {

struct ReceiverMetrics {
  std::vector<double> ppv_m_s;   ///< per receiver
  std::vector<double> kb_fmax;   ///< per receiver, dimensionless
  /// The fits over the receivers (given 3 or more); a fit that cannot be
  /// made (e.g. a silent receiver) is empty and its reason kept.
  std::optional<PowerLawFit> ppv_fit, kb_fit;
  std::string ppv_fit_error, kb_fit_error;
};

/// Of velocity_m_s[receiver][sample] (m/s) sampled at dt_s; fits the power
/// law when `fit` and there are at least 3 receivers.
[[nodiscard]] ReceiverMetrics receiver_metrics(const std::vector<double>& receivers_m,
                                               const std::vector<std::vector<double>>& velocity_m_s, double dt_s, bool fit = true);

/// metrics.csv.
void write_receiver_metrics(const std::filesystem::path& file, const std::vector<double>& receivers_m,
                            const std::vector<double>& ppv_m_s, const std::vector<double>& kb_fmax);

/// attenuation.csv with the fits given (a missing one is left out).
void write_attenuation(const std::filesystem::path& file, const std::optional<PowerLawFit>& ppv,
                       const std::optional<PowerLawFit>& kb);

}  // namespace railvib::analysis
