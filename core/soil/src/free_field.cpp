// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/soil/free_field.hpp>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>
#include <numbers>

#include <railvib/analysis/fft.hpp>
#include <railvib/core/checks.hpp>
#include <railvib/core/parallel.hpp>
#include <railvib/soil/greens.hpp>
#include <railvib/version.hpp>

namespace railvib::propagation {

namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;

std::size_t even_fast_size(std::size_t n) {
  std::size_t m = analysis::next_fast_size(n);
  while (m % 2 != 0) m = analysis::next_fast_size(m + 1);
  return m;
}

}  // namespace

void Site::validate() const {
  if (layers.empty()) throw InputError("Site.layers", "no soil layers");
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto r = soil::layer_problem(layers[i], i, layers.size());
    if (!r.field.empty()) throw InputError("Site.layers[" + std::to_string(i) + "]." + r.field, r.reason);
  }
  if (!footprint.is_point()) {
    checks::positive("Site.footprint.length_m", footprint.length_m);
    checks::positive("Site.footprint.width_m", footprint.width_m);
  }
  checks::positive("Site.spacing_m", spacing_m);
  if (receivers_m.empty()) throw InputError("Site.receivers_m", "no receivers");
  for (double r : receivers_m) checks::positive("Site.receivers_m", r);
}

void FreeFieldOptions::validate() const {
  checks::positive("FreeFieldOptions.f_max_hz", f_max_hz);
  checks::positive("FreeFieldOptions.impulse_s", impulse_s);
  if (!(tolerance > 0 && tolerance < 0.1)) throw InputError("FreeFieldOptions.tolerance", "must be in (0, 0.1)");
}

FreeFieldModel::FreeFieldModel(Site site, std::vector<int> sleepers, std::size_t samples, double dt_s,
                               FreeFieldOptions options)
    : site_(std::move(site)), sleepers_(std::move(sleepers)), samples_(samples), dt_(dt_s), options_(options) {
  size_grids();
  compute_transfer_functions();
}

FreeFieldModel::FreeFieldModel(Site site, std::vector<int> sleepers, std::size_t samples, double dt_s,
                               FreeFieldOptions options, const std::filesystem::path& cache_dir)
    : site_(std::move(site)), sleepers_(std::move(sleepers)), samples_(samples), dt_(dt_s), options_(options) {
  size_grids();
  const std::string key = cache_key();
  char name[40];
  std::snprintf(name, sizeof name, "freefield-%016zx.bin", std::hash<std::string>{}(key));
  const auto file = cache_dir / name;
  if (read_cache(file)) return;
  compute_transfer_functions();
  write_cache(file);
}

void FreeFieldModel::size_grids() {
  site_.validate();
  options_.validate();
  if (samples_ < 2 || !(dt_ > 0) || !std::isfinite(dt_)) {
    throw InputError("FreeFieldModel", "needs at least two uniform samples (a time step > 0)");
  }
  if (sleepers_.empty()) throw InputError("FreeFieldModel.sleepers", "no sleepers");
  check_window_holds_arrival();
  const std::size_t N = samples_;
  const double dt = dt_;
  f_max_ = std::min(options_.f_max_hz, 0.5 / dt);
  n_fft_ = even_fast_size(N + static_cast<std::size_t>(std::ceil(options_.impulse_s / dt)));
  df_ = 1.0 / (static_cast<double>(n_fft_) * dt);
  q_ = static_cast<std::size_t>(std::max(1.0, std::floor(static_cast<double>(n_fft_) * dt / options_.impulse_s)));
  dfc_ = static_cast<double>(q_) * df_;
  M_ = static_cast<std::size_t>(std::ceil(1.05 * f_max_ / dfc_));
  Lc_ = even_fast_size(2 * (M_ + 1));
  Lf_ = q_ * Lc_;
  K_ = static_cast<std::size_t>(std::floor(f_max_ / df_));
}

void FreeFieldModel::check_window_holds_arrival() const {
  // The slowest wave the soil carries is the Rayleigh wave of its softest
  // layer (non-dispersive in a half-space of it; 10 Hz stands for any ω).
  double c_r = std::numeric_limits<double>::infinity();
  for (const auto& l : site_.layers) c_r = std::min(c_r, 2 * kPi * 10.0 / soil::rayleigh_wavenumber(l, 2 * kPi * 10.0));
  const double r = *std::max_element(site_.receivers_m.begin(), site_.receivers_m.end());
  const double arrival = r / c_r;
  if (arrival > options_.impulse_s) {
    std::ostringstream m;
    m.precision(3);
    m << "the impulse-response window T_h = " << options_.impulse_s << " s (--impulse-duration) ends before the Rayleigh wave of the "
      << "slowest layer (c_R = " << c_r << " m/s) reaches the receiver at " << r << " m (" << arrival
      << " s): its response would fold onto the record's start. Give at least twice the arrival, " << 2 * arrival << " s";
    throw InputError("FreeFieldOptions.impulse_s", m.str());
  }
}

void FreeFieldModel::compute_transfer_functions() {
  const std::size_t S = sleepers_.size(), R = site_.receivers_m.size();
  std::vector<std::array<double, 2>> points;
  points.reserve(S * R);
  const double xc = site_.central_sleeper * site_.spacing_m;
  for (std::size_t s = 0; s < S; ++s)
    for (std::size_t j = 0; j < R; ++j) points.push_back({xc - sleepers_[s] * site_.spacing_m, site_.receivers_m[j]});

  // 2. Coarse transfer functions, Hc[pair][m].
  Hc_.assign(S * R, std::vector<Complex>(M_ + 1));
  parallel_for(M_ + 1, worker_count(options_.threads, M_ + 1), Schedule::interleaved, [&](std::size_t m, int) {
    const double f = soil::evaluated_frequency_hz(static_cast<double>(m) * dfc_);
    const soil::LayeredSoil ls(site_.layers, 2 * kPi * f);
    const auto h = soil::footprint_to_points_table(ls, site_.footprint, points, options_.tolerance);
    for (std::size_t p = 0; p < h.size(); ++p) Hc_[p][m] = h[p];
  });
}

std::string FreeFieldModel::cache_key() const {
  std::ostringstream k;
  k.precision(17);
  k << "railvib " << kVersion << " free-field transfer functions, format 1, soil numerics " << soil::kSoilNumericsRevision << "\nlayers";
  for (const auto& l : site_.layers) k << ' ' << l.thickness_m << ' ' << l.E_pa << ' ' << l.nu << ' ' << l.rho_kg_m3 << ' ' << l.damping;
  k << "\nfootprint " << site_.footprint.length_m << ' ' << site_.footprint.width_m << "\nspacing " << site_.spacing_m
    << "\ncentral " << site_.central_sleeper << "\nreceivers";
  for (double r : site_.receivers_m) k << ' ' << r;
  k << "\nsleepers";
  for (int s : sleepers_) k << ' ' << s;
  k << "\ngrid " << dfc_ << ' ' << M_ << "\ntolerance " << options_.tolerance << "\n";
  return k.str();
}

bool FreeFieldModel::read_cache(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  const std::string key = cache_key();
  std::string stored(key.size(), '\0');
  in.read(stored.data(), static_cast<std::streamsize>(stored.size()));
  if (!in || stored != key) return false;
  const std::size_t P = sleepers_.size() * site_.receivers_m.size();
  std::vector<std::vector<Complex>> h(P, std::vector<Complex>(M_ + 1));
  for (auto& row : h) in.read(reinterpret_cast<char*>(row.data()), static_cast<std::streamsize>(row.size() * sizeof(Complex)));
  if (!in || in.peek() != std::char_traits<char>::eof()) return false;
  Hc_ = std::move(h);
  from_cache_ = true;
  return true;
}

void FreeFieldModel::write_cache(const std::filesystem::path& file) const {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  auto tmp = file;
  tmp += ".partial-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    const std::string key = cache_key();
    out.write(key.data(), static_cast<std::streamsize>(key.size()));
    for (const auto& row : Hc_) out.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size() * sizeof(Complex)));
    if (!out) {
      std::filesystem::remove(tmp, ec);
      return;
    }
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) std::filesystem::remove(tmp, ec);
}

bool FreeFieldModel::fits(const soil::GroundForces& forces) const {
  return forces.sleeper == sleepers_ && forces.time_s.size() == samples_ && forces.force_n.size() == sleepers_.size() &&
         std::abs(forces.dt_s() - dt_) <= 1e-9 * dt_;
}

FreeFieldResult FreeFieldModel::velocity(const soil::GroundForces& forces) const { return velocity(forces, options_.threads); }

FreeFieldResult FreeFieldModel::velocity(const soil::GroundForces& forces, int threads) const {
  if (!fits(forces)) {
    throw InputError("FreeFieldModel", "the forces do not fit this model (other sleepers, length or time step)");
  }
  const std::size_t N = samples_, S = sleepers_.size(), R = site_.receivers_m.size(), M = M_, K = K_;
  const std::size_t Lc = Lc_, Lf = Lf_;
  const double dt = dt_, df = df_;

  // 1. Force spectra (continuous-transform estimate, N·s).
  std::vector<std::vector<Complex>> F(S);
  for (std::size_t s = 0; s < S; ++s) {
    std::vector<double> x(forces.force_n[s]);
    const double x0 = x.front();
    for (double& v : x) v -= x0;
    F[s] = analysis::fourier_transform(x, dt, n_fft_).values;
  }

  // 3. Interpolate each pair onto the fine grid and superpose. A receiver's
  // sum runs over the sleepers in order on one worker, so the result does
  // not depend on the number of workers.
  const int workers = worker_count(threads, R);
  std::vector<std::vector<Complex>> U(R, std::vector<Complex>(K + 1, 0.0));
  parallel_for(R, workers, Schedule::interleaved, [&](std::size_t j, int) {
    analysis::RealFft small(Lc), big(Lf);
    for (std::size_t s = 0; s < S; ++s) {
      const std::size_t p = s * R + j;
      auto cb = small.complex_buffer();
      std::fill(cb.begin(), cb.end(), Complex(0));
      for (std::size_t m = 0; m <= M; ++m) cb[m] = Hc_[p][m];
      small.inverse();
      const auto h = small.real_buffer();
      auto rb = big.real_buffer();
      std::fill(rb.begin(), rb.end(), 0.0);
      const double scale = 1.0 / static_cast<double>(Lc);
      for (std::size_t i = 0; i < Lc / 2; ++i) rb[i] = h[i] * scale;
      for (std::size_t i = Lc / 2; i < Lc; ++i) rb[Lf - Lc + i] = h[i] * scale;
      big.forward();
      const auto Hf = big.complex_buffer();
      for (std::size_t k = 0; k <= K; ++k) U[j][k] += Hf[k] * F[s][k];
    }
  });

  FreeFieldResult out;
  out.n_fft = n_fft_;
  out.coarse_df_hz = dfc_;
  out.coarse_frequencies = M + 1;
  out.time_s = forces.time_s;
  out.velocity_m_s.resize(R);
  const double f_max = f_max_;
  for (std::size_t j = 0; j < R; ++j) {
    analysis::FourierTransform V;
    V.df_hz = df;
    V.n_fft = n_fft_;
    V.values.assign(n_fft_ / 2 + 1, 0.0);
    for (std::size_t k = 1; k <= K; ++k) {
      const Complex u = U[j][k];
      const double f = static_cast<double>(k) * df;
      const double w = f <= 0.9 * f_max ? 1.0 : 0.5 * (1 + std::cos(kPi * (f - 0.9 * f_max) / (0.1 * f_max)));
      V.values[k] = Complex(0, -2 * kPi * f) * u * w;
    }
    auto v = analysis::inverse_fourier_transform(V);
    v.resize(N);
    out.velocity_m_s[j] = std::move(v);
  }
  return out;
}

FreeFieldResult free_field_velocity(const soil::GroundForces& forces, const Site& site, const FreeFieldOptions& options) {
  return FreeFieldModel(site, forces.sleeper, forces.time_s.size(), forces.dt_s(), options).velocity(forces);
}

}  // namespace railvib::propagation
