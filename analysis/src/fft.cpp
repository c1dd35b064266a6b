#include <railvib/analysis/fft.hpp>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include <fftw3.h>

namespace railvib::analysis {

std::mutex& fftw_planner_mutex() {
  static std::mutex m;
  return m;
}

std::size_t next_fast_size(std::size_t n) {
  if (n <= 1) return 1;
  for (std::size_t m = n;; ++m) {
    std::size_t r = m;
    for (std::size_t p : {2u, 3u, 5u, 7u}) {
      while (r % p == 0) r /= p;
    }
    if (r == 1) return m;
  }
}

struct RealFft::Impl {
  std::size_t n = 0;
  double* real = nullptr;
  fftw_complex* cplx = nullptr;
  fftw_plan r2c = nullptr;
  fftw_plan c2r = nullptr;

  explicit Impl(std::size_t size) : n(size) {
    const std::size_t bins = n / 2 + 1;
    real = fftw_alloc_real(n);
    cplx = fftw_alloc_complex(bins);
    if (real == nullptr || cplx == nullptr) {
      release();
      throw std::runtime_error("FFTW: cannot allocate buffers for length " + std::to_string(n));
    }
    std::fill(real, real + n, 0.0);
    std::fill(&cplx[0][0], &cplx[0][0] + 2 * bins, 0.0);
    {
      // FFTW_ESTIMATE: deterministic plan choice and it leaves the buffers alone.
      std::lock_guard<std::mutex> lock(fftw_planner_mutex());
      const int len = static_cast<int>(n);
      r2c = fftw_plan_dft_r2c_1d(len, real, cplx, FFTW_ESTIMATE);
      c2r = fftw_plan_dft_c2r_1d(len, cplx, real, FFTW_ESTIMATE);
    }
    if (r2c == nullptr || c2r == nullptr) {
      release();
      throw std::runtime_error("FFTW: cannot plan a real transform of length " + std::to_string(n));
    }
  }
  ~Impl() { release(); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void release() noexcept {
    {
      std::lock_guard<std::mutex> lock(fftw_planner_mutex());
      if (r2c != nullptr) fftw_destroy_plan(r2c);
      if (c2r != nullptr) fftw_destroy_plan(c2r);
    }
    r2c = c2r = nullptr;
    fftw_free(real);
    fftw_free(cplx);
    real = nullptr;
    cplx = nullptr;
  }
};

RealFft::RealFft(std::size_t n) {
  if (n == 0) throw std::invalid_argument("RealFft: length must be >= 1");
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::invalid_argument("RealFft: length " + std::to_string(n) + " too large for FFTW's int interface");
  }
  impl_ = std::make_unique<Impl>(n);
}
RealFft::~RealFft() = default;
RealFft::RealFft(RealFft&&) noexcept = default;
RealFft& RealFft::operator=(RealFft&&) noexcept = default;

std::size_t RealFft::size() const noexcept { return impl_->n; }
std::size_t RealFft::bins() const noexcept { return impl_->n / 2 + 1; }

std::span<double> RealFft::real_buffer() noexcept { return {impl_->real, impl_->n}; }
std::span<std::complex<double>> RealFft::complex_buffer() noexcept {
  // fftw_complex is double[2], layout-compatible with std::complex<double> (FFTW manual §4.1.1).
  return {reinterpret_cast<std::complex<double>*>(impl_->cplx), bins()};
}

void RealFft::forward() { fftw_execute(impl_->r2c); }
void RealFft::inverse() { fftw_execute(impl_->c2r); }

void RealFft::forward(std::span<const double> x, std::span<std::complex<double>> X) {
  if (x.size() > size()) throw std::invalid_argument("RealFft::forward: input longer than the transform length");
  if (X.size() != bins()) throw std::invalid_argument("RealFft::forward: output must have n/2+1 bins");
  auto r = real_buffer();
  std::copy(x.begin(), x.end(), r.begin());
  std::fill(r.begin() + static_cast<std::ptrdiff_t>(x.size()), r.end(), 0.0);
  forward();
  auto c = complex_buffer();
  std::copy(c.begin(), c.end(), X.begin());
}

std::vector<std::complex<double>> RealFft::forward(std::span<const double> x) {
  std::vector<std::complex<double>> X(bins());
  forward(x, X);
  return X;
}

void RealFft::inverse(std::span<const std::complex<double>> X, std::span<double> x) {
  if (X.size() != bins()) throw std::invalid_argument("RealFft::inverse: input must have n/2+1 bins");
  if (x.size() != size()) throw std::invalid_argument("RealFft::inverse: output must have n values");
  auto c = complex_buffer();
  std::copy(X.begin(), X.end(), c.begin());
  inverse();
  auto r = real_buffer();
  std::copy(r.begin(), r.end(), x.begin());
}

std::vector<double> RealFft::inverse(std::span<const std::complex<double>> X) {
  std::vector<double> x(size());
  inverse(X, x);
  return x;
}

FourierTransform fourier_transform(std::span<const double> x, double dt_s, std::size_t n_fft) {
  if (x.empty()) throw std::invalid_argument("fourier_transform: empty signal");
  if (!(dt_s > 0)) throw std::invalid_argument("fourier_transform: time step must be > 0");
  if (n_fft == 0) n_fft = x.size();
  if (n_fft < x.size()) throw std::invalid_argument("fourier_transform: n_fft shorter than the signal");
  RealFft fft(n_fft);
  FourierTransform out;
  out.n_fft = n_fft;
  out.df_hz = 1.0 / (static_cast<double>(n_fft) * dt_s);
  out.values = fft.forward(x);
  for (auto& v : out.values) v *= dt_s;
  return out;
}

std::vector<double> inverse_fourier_transform(const FourierTransform& X) {
  if (X.n_fft == 0 || X.values.size() != X.n_fft / 2 + 1) {
    throw std::invalid_argument("inverse_fourier_transform: values must hold n_fft/2+1 bins");
  }
  RealFft fft(X.n_fft);
  std::vector<double> x = fft.inverse(X.values);
  for (double& v : x) v *= X.df_hz;
  return x;
}

}  // namespace railvib::analysis
