#pragma once
// Free-field vertical velocity from per-sleeper ground forces: the paper's
// second step (§6), done in the frequency domain (hybrid frequency–time):
//   1. the forces (less their value at t = 0, the static preload, which
//      gives no velocity but would make a step at the padding) are
//      zero-padded to N_fft ≥ N + T_h/Δt samples, so that the response to
//      the last forces (impulse response up to T_h long, both sides: the
//      hysteretic soil is slightly non-causal) lands in the padding instead
//      of wrapping onto the start of the record;
//   2. the soil transfer functions from each sleeper footprint to each
//      receiver (soil/footprint.hpp) are computed on a coarse grid
//      Δf_c = q·Δf ≤ 1/T_h, then interpolated exactly for impulse responses
//      shorter than 1/Δf_c onto the fine grid Δf = 1/(N_fft Δt) by zero
//      padding their inverse FFT (band-limited interpolation);
//   3. U_j(f) = Σ_s H_sj(f) F_s(f), v_j = −iω U_j (upward; the forces are
//      downward), a cosine taper over the top 10 % of [0, f_max], inverse
//      FFT, and the first N samples are kept.
// FFTs through railvib::analysis (FFTW). Coarse frequencies and the
// sleeper–receiver pairs are shared among threads.
#include <vector>

#include <railvib/soil/footprint.hpp>
#include <railvib/soil/ground_forces.hpp>

namespace railvib::cli {

struct FreeFieldOptions {
  double f_max_hz = 250;
  double impulse_s = 2.0;   ///< T_h: assumed length of the soil's impulse response
  double tolerance = 1e-4;  ///< wavenumber-integration tolerance
  int threads = 0;          ///< ≤ 0: hardware concurrency
};

struct FreeFieldResult {
  std::vector<double> time_s;
  std::vector<std::vector<double>> velocity_m_s;  ///< [receiver][sample], upward
  std::size_t n_fft = 0;
  double coarse_df_hz = 0;
  std::size_t coarse_frequencies = 0;
};

/// Receivers at distances `receivers_m` from the track centre line (y),
/// abreast of sleeper `central_sleeper` (x = central·spacing); sleeper s at
/// x = s·spacing.
[[nodiscard]] FreeFieldResult free_field_velocity(const soil::GroundForces& forces,
                                                  const std::vector<soil::Layer>& layers,
                                                  const soil::Footprint& footprint, double spacing_m,
                                                  int central_sleeper, const std::vector<double>& receivers_m,
                                                  const FreeFieldOptions& options = {});

}  // namespace railvib::cli
