#pragma once
// The coupled lumped mass foundation (CLM; Kouroussis et al. 2011; paper
// §4.3, Fig. 8b) as an infinite chain: per sleeper s = k_f + iωd_f − ω²m_f
// to the bedrock and t = k_c + iωd_c to each neighbour. Its flexibility
// between sleepers n apart is F_n = z^{|n|} / √(s (s + 4t)), z the root of
// t z² − (s + 2t) z + t = 0 with |z| < 1.
#include <algorithm>
#include <complex>

namespace railvib::soil {

struct ClmParameters {
  double mass_kg = 0;
  double k_n_m = 0;
  double c_ns_m = 0;
  double k_coupling_n_m = 0;
  double c_coupling_ns_m = 0;
  [[nodiscard]] bool passive() const {
    return mass_kg >= 0 && k_n_m > 0 && c_ns_m >= 0 && c_ns_m + 4 * std::min(c_coupling_ns_m, 0.0) >= 0 &&
           k_n_m + 4 * std::min(k_coupling_n_m, 0.0) >= 0;
  }
};

/// Flexibility F_n of the infinite CLM chain [m/N] at ω (e^{+iωt}).
[[nodiscard]] std::complex<double> clm_chain_flexibility(const ClmParameters& p, double omega_rad_s, int n);

}  // namespace railvib::soil
