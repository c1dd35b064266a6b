#include <railvib/soil/layered_soil.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Dense>

#include <railvib/track/track_config.hpp>

namespace railvib::soil {

double Layer::shear_speed_m_s() const { return std::sqrt(shear_modulus_pa() / rho_kg_m3); }
double Layer::pressure_speed_m_s() const {
  return std::sqrt(2 * shear_modulus_pa() * (1 - nu) / (1 - 2 * nu) / rho_kg_m3);
}

namespace {

std::string layer_reason(const Layer& l, std::size_t i, std::size_t n) {
  std::ostringstream s;
  const bool last = i + 1 == n;
  const std::string name = last ? "the half-space (last layer)" : "layer " + std::to_string(i + 1);
  if (!(l.E_pa > 0) || !std::isfinite(l.E_pa)) s << name << ": E must be > 0 (got " << l.E_pa << ")";
  else if (!(l.nu > -1 && l.nu < 0.5)) s << name << ": nu must be in (-1, 0.5) (got " << l.nu << "; 0.5 is incompressible)";
  else if (!(l.rho_kg_m3 > 0) || !std::isfinite(l.rho_kg_m3)) s << name << ": rho must be > 0 (got " << l.rho_kg_m3 << ")";
  else if (!(l.damping >= 0 && l.damping < 0.5)) s << name << ": damping must be in [0, 0.5) (got " << l.damping << ")";
  else if (!last && !(l.thickness_m > 0 && std::isfinite(l.thickness_m)))
    s << name << ": thickness must be > 0 (got " << l.thickness_m << ")";
  return s.str();
}

std::vector<double> positive_list(const study::Table& t, const std::string& key, bool allow_zero) {
  std::vector<double> v;
  if (!t.has(key)) return v;
  v = t.numbers(key);
  for (double x : v) {
    if (!std::isfinite(x) || (allow_zero ? x < 0 : x <= 0)) {
      std::ostringstream s;
      s << "every value must be " << (allow_zero ? ">= 0" : "> 0") << " (got " << x << ")";
      t.fail(key, s.str());
    }
  }
  return v;
}

Complex branch_sqrt(Complex z) {
  Complex s = std::sqrt(z);
  if (s.real() < 0 || (s.real() == 0 && s.imag() < 0)) s = -s;
  return s;
}

using M2 = Eigen::Matrix2cd;
using M4 = Eigen::Matrix4cd;

}  // namespace

void check_layers(const std::vector<Layer>& layers, const SourceLocation& where, const std::string& key) {
  if (layers.empty()) throw InputError(where, key, "needs at least the half-space (one layer without thickness)");
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const std::string r = layer_reason(layers[i], i, layers.size());
    if (!r.empty()) throw InputError(where, key, r);
  }
}

SoilConfig read_soil_config(const study::Table& t) {
  SoilConfig c;
  c.where = t.where("layers");
  const auto layers = t.tables("layers");
  if (layers.empty()) t.fail("layers", "needs at least the half-space (one layer without thickness)");
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto& lt = layers[i];
    const bool last = i + 1 == layers.size();
    Layer l;
    if (last && lt.has("thickness")) {
      lt.fail("thickness", "the last layer is the half-space and has no thickness (add a layer below it)");
    }
    if (!last) {
      if (!lt.has("thickness")) {
        lt.fail("thickness", "missing: only the last layer (the half-space) has no thickness; a layer above it needs one");
      }
      l.thickness_m = lt.number("thickness");
    }
    l.E_pa = lt.number("E");
    l.nu = lt.number("nu");
    l.rho_kg_m3 = lt.number("rho");
    l.damping = lt.number_or("damping", 0.0);
    lt.finish();
    const std::string r = layer_reason(l, i, layers.size());
    if (!r.empty()) {
      std::string key = "thickness";
      if (r.find(": E ") != std::string::npos) key = "E";
      else if (r.find(": nu ") != std::string::npos) key = "nu";
      else if (r.find(": rho ") != std::string::npos) key = "rho";
      else if (r.find(": damping ") != std::string::npos) key = "damping";
      throw InputError(lt.where(key), lt.qualified(key), r);
    }
    c.layers.push_back(l);
  }
  c.receivers_m = positive_list(t, "receivers", false);
  c.greens_frequencies_hz = positive_list(t, "greens_frequencies", true);
  c.greens_distances_m = positive_list(t, "greens_distances", false);
  t.finish();
  return c;
}

void add_host_parameters(const SoilConfig* soil, const track::TrackConfig* track, Parameters& p) {
  std::vector<std::string> keys;
  if (soil != nullptr) {
    std::vector<double> h, E, nu, rho, beta;
    for (std::size_t i = 0; i < soil->layers.size(); ++i) {
      const auto& l = soil->layers[i];
      if (i + 1 < soil->layers.size()) h.push_back(l.thickness_m);
      E.push_back(l.E_pa);
      nu.push_back(l.nu);
      rho.push_back(l.rho_kg_m3);
      beta.push_back(l.damping);
    }
    for (auto& [k, v] : {std::pair<const char*, std::vector<double>*>{"soil.thickness", &h}, {"soil.E", &E},
                         {"soil.nu", &nu}, {"soil.rho", &rho}, {"soil.damping", &beta}}) {
      p.set(k, *v, soil->where);
      keys.emplace_back(k);
    }
  }
  if (track != nullptr) {
    p.set("track.spacing", track->spacing_m);
    p.set("track.sleeper_length", track->sleeper_length_m);
    p.set("track.sleeper_width", track->sleeper_width_m);
    p.set("track.sleepers", static_cast<double>(track->sleepers));
    for (const char* k : {"track.spacing", "track.sleeper_length", "track.sleeper_width", "track.sleepers"}) keys.emplace_back(k);
  }
  // Reading marks them used: plugins that do not need them are not refused.
  for (const auto& k : keys) {
    if (k.rfind("soil.", 0) == 0) (void)p.numbers(k);
    else (void)p.number(k);
  }
}

std::optional<std::vector<Layer>> layers_from_parameters(const Parameters& p) {
  if (!p.has("soil.E")) return std::nullopt;
  const auto h = p.numbers("soil.thickness");
  const auto E = p.numbers("soil.E");
  const auto nu = p.numbers("soil.nu");
  const auto rho = p.numbers("soil.rho");
  const auto beta = p.numbers("soil.damping");
  if (E.empty() || nu.size() != E.size() || rho.size() != E.size() || beta.size() != E.size() || h.size() + 1 != E.size()) {
    p.fail("soil.E", "inconsistent reserved soil.* keys (one thickness per finite layer, one E, nu, rho, damping per layer)");
  }
  std::vector<Layer> layers(E.size());
  for (std::size_t i = 0; i < E.size(); ++i) {
    layers[i] = Layer{i < h.size() ? h[i] : 0.0, E[i], nu[i], rho[i], beta[i]};
  }
  check_layers(layers, p.where("soil.E"), "soil.layers");
  return layers;
}

LayeredSoil::LayeredSoil(const std::vector<Layer>& layers, double omega) : omega_(omega) {
  if (layers.empty()) throw std::invalid_argument("LayeredSoil: no layers");
  if (!(omega > 0) || !std::isfinite(omega)) throw std::invalid_argument("LayeredSoil: omega must be > 0");
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const std::string r = layer_reason(layers[i], i, layers.size());
    if (!r.empty()) throw std::invalid_argument("LayeredSoil: " + r);
  }
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const Layer& l = layers[i];
    const double G = l.shear_modulus_pa();
    const double lambda = 2 * G * l.nu / (1 - 2 * l.nu);
    const Complex f(1.0, 2.0 * l.damping);
    const Complex mu = G * f;
    const Complex m = (lambda + 2 * G) * f;
    const double w2r = omega * omega * l.rho_kg_m3;
    mu_.push_back(mu);
    kp2_.push_back(w2r / m);
    ks2_.push_back(w2r / mu);
    h_.push_back(i + 1 < layers.size() ? l.thickness_m : 0.0);
    branch_.push_back(std::sqrt(kp2_.back()).real());
    branch_.push_back(std::sqrt(ks2_.back()).real());
    ks_max_ = std::max(ks_max_, branch_.back());
  }
  std::sort(branch_.begin(), branch_.end());
  h_top_ = layers.size() > 1 ? layers[0].thickness_m : 0.0;
  const double nu0 = layers[0].nu;
  zz_static_ = (1 - nu0) / mu_[0];
  rz_static_ = -(1 - 2 * nu0) / (2.0 * mu_[0]);
}

SurfaceKernel LayeredSoil::kernel(double k) const {
  const std::size_t n = mu_.size();
  // Per layer the four waves P↓, S↓, P↑, S↑: displacement (U, W) and
  // traction (τ, σ) columns; see the header for the algebra.
  auto waves = [&](std::size_t i, Complex& np, Complex& ns, Eigen::Matrix<Complex, 2, 4>& d,
                   Eigen::Matrix<Complex, 2, 4>& s) {
    np = branch_sqrt(k * k - kp2_[i]);
    ns = branch_sqrt(k * k - ks2_[i]);
    const Complex mu = mu_[i];
    const Complex two = 2 * k * k - ks2_[i];
    d << -k, ns, -k, -ns,  //
        -np, k, np, k;
    s << 2.0 * mu * k * np, -mu * two, -2.0 * mu * k * np, -mu * two,  //
        mu * two, -2.0 * mu * k * ns, mu * two, 2.0 * mu * k * ns;
  };
  Complex np, ns;
  Eigen::Matrix<Complex, 2, 4> d, s;
  waves(n - 1, np, ns, d, s);
  M2 K = -s.leftCols<2>() * d.leftCols<2>().inverse();
  for (std::size_t ii = n - 1; ii-- > 0;) {
    waves(ii, np, ns, d, s);
    const Complex ep = std::exp(-np * h_[ii]);
    const Complex es = std::exp(-ns * h_[ii]);
    M4 D, F;
    // Down-going waves normalised at the top, up-going at the bottom.
    D.topLeftCorner<2, 2>() = d.leftCols<2>();
    D.topRightCorner<2, 2>() << d(0, 2) * ep, d(0, 3) * es, d(1, 2) * ep, d(1, 3) * es;
    D.bottomLeftCorner<2, 2>() << d(0, 0) * ep, d(0, 1) * es, d(1, 0) * ep, d(1, 1) * es;
    D.bottomRightCorner<2, 2>() = d.rightCols<2>();
    F.topLeftCorner<2, 2>() = -s.leftCols<2>();
    F.topRightCorner<2, 2>() << -s(0, 2) * ep, -s(0, 3) * es, -s(1, 2) * ep, -s(1, 3) * es;
    F.bottomLeftCorner<2, 2>() << s(0, 0) * ep, s(0, 1) * es, s(1, 0) * ep, s(1, 1) * es;
    F.bottomRightCorner<2, 2>() = s.rightCols<2>();
    const M4 Kl = F * D.partialPivLu().inverse();
    const M2 A = Kl.topLeftCorner<2, 2>(), B = Kl.topRightCorner<2, 2>();
    const M2 C = Kl.bottomLeftCorner<2, 2>(), Dm = Kl.bottomRightCorner<2, 2>();
    K = A - B * (Dm + K).inverse() * C;
  }
  const M2 G = K.inverse();
  // Rows/columns: 0 = horizontal (U, radial), 1 = vertical (W).
  return SurfaceKernel{G(1, 1), G(0, 1), G(1, 0), G(0, 0)};
}

double rayleigh_wavenumber(const Layer& layer, double omega) {
  Layer l = layer;
  l.damping = 0;
  l.thickness_m = 0;
  const LayeredSoil soil({l}, omega);
  const double ks = omega / l.shear_speed_m_s();
  // Vertical flexibility of the half-space changes sign through its pole:
  // bracket it on (ks, 2 ks) and bisect on 1/G_zz, which crosses zero.
  auto g = [&](double k) { return 1.0 / soil.kernel(k).zz.real(); };
  double a = ks * (1 + 1e-9), b = 2 * ks;
  double ga = g(a), gb = g(b);
  if (ga * gb > 0) throw NumericalError("rayleigh_wavenumber: no sign change of the half-space kernel on (ks, 2ks)");
  for (int it = 0; it < 200 && (b - a) > 1e-15 * b; ++it) {
    const double m = 0.5 * (a + b);
    const double gm = g(m);
    if ((gm < 0) == (ga < 0)) {
      a = m;
      ga = gm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace railvib::soil
