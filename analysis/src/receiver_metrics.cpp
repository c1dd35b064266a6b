// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/analysis/receiver_metrics.hpp>

#include <railvib/analysis/vibration_metrics.hpp>
#include <railvib/io/csv.hpp>

namespace railvib::analysis {

ReceiverMetrics receiver_metrics(const std::vector<double>& receivers_m, const std::vector<std::vector<double>>& velocity_m_s,
                                 double dt_s, bool fit) {
  ReceiverMetrics m;
  for (const auto& v : velocity_m_s) {
    const auto vm = vibration_metrics(v, dt_s, 1e3);
    m.ppv_m_s.push_back(vm.ppv);
    m.kb_fmax.push_back(vm.kb_fmax);
  }
  if (!fit || receivers_m.size() < 3) return m;
  auto one = [&](const std::vector<double>& y, std::optional<PowerLawFit>& out, std::string& why) {
    try {
      out = fit_power_law(receivers_m, y);
    } catch (const InputError& e) {
      why = e.what();
    }
  };
  one(m.ppv_m_s, m.ppv_fit, m.ppv_fit_error);
  one(m.kb_fmax, m.kb_fit, m.kb_fit_error);
  return m;
}

void write_receiver_metrics(const std::filesystem::path& file, const std::vector<double>& receivers,
                            const std::vector<double>& ppv, const std::vector<double>& kb) {
  io::CsvWriter csv(file, {"receiver_m", "ppv_m_s", "kb_fmax"});
  for (std::size_t j = 0; j < receivers.size(); ++j) csv.row({receivers[j], ppv[j], kb[j]});
  csv.close();
}

void write_attenuation(const std::filesystem::path& file, const std::optional<PowerLawFit>& ppv,
                       const std::optional<PowerLawFit>& kb) {
  io::CsvWriter csv(file, {"quantity", "A", "n", "r2"});
  if (ppv) csv.row("ppv_m_s", {ppv->A, ppv->n, ppv->r2});
  if (kb) csv.row("kb_fmax", {kb->A, kb->n, kb->r2});
  csv.close();
}

}  // namespace railvib::analysis
