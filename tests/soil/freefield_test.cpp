// End-to-end free-field chain (`railvib freefield`): ground_forces.csv in,
// ground_velocity.csv out, checked against the point-load Green's function
// computed directly by the library, and for wrap-around.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <railvib/io/csv.hpp>
#include <railvib/soil/greens.hpp>

namespace fs = std::filesystem;
using railvib::soil::Complex;
constexpr double kPi = std::numbers::pi;

namespace {

// Point loads (no sleeper footprint), a homogeneous damped half-space.
const char* kStudy = R"(format = 1
[track]
sleepers = 21
spacing = 0.6
[track.rail]
E = 210e9
I = 3055e-8
rho = 7850
A = 63.9e-4
[track.railpad]
k = 120e6
c = 4e3
[track.sleeper]
mass = 150
[track.ballast]
k = 47e6
c = 72e3
[soil]
layers = [ { E = 100e6, nu = 0.3, rho = 1800, damping = 0.025 } ]
receivers = [10.0]
)";

struct Run {
  fs::path dir;
  explicit Run(const std::string& name) : dir(fs::temp_directory_path() / ("railvib-soil-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "study.toml") << kStudy;
  }
  ~Run() { fs::remove_all(dir); }
  // Forces on the central sleeper (10) only.
  void forces(double dt, std::size_t n, double (*f)(double)) {
    std::ofstream out(dir / "ground_forces.csv");
    out << "time_s,sleeper_9,sleeper_10\n";
    out.precision(17);
    for (std::size_t i = 0; i < n; ++i) out << static_cast<double>(i) * dt << ",0," << f(static_cast<double>(i) * dt) << "\n";
  }
  std::vector<double> velocity() {
    const std::string cmd = std::string(RAILVIB_CLI) + " freefield " + (dir / "study.toml").string() + " --forces " +
                            (dir / "ground_forces.csv").string() + " --f-max 60 -o " + (dir / "out").string() + " > " +
                            (dir / "log.txt").string() + " 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    return railvib::io::read_csv(dir / "out" / "ground_velocity.csv").column("receiver_10m");
  }
};

constexpr double kF0 = 20, kDt = 2e-3, kT = 3.0;

double tone(double t) {
  // cos(ω0 t) with 0.4 s raised-cosine ramps: a narrow line at 20 Hz.
  const double ramp = 0.4;
  double w = 1;
  if (t < ramp) w = 0.5 * (1 - std::cos(kPi * t / ramp));
  if (t > kT - ramp) w = 0.5 * (1 - std::cos(kPi * (kT - t) / ramp));
  return 1e3 * w * std::cos(2 * kPi * kF0 * t);
}

double pulse(double t) {
  // A 20 ms Hann pulse 50 ms before the end of the record.
  const double t0 = kT - 0.07, len = 0.02;
  if (t < t0 || t > t0 + len) return 0;
  return 1e4 * std::pow(std::sin(kPi * (t - t0) / len), 2);
}

}  // namespace

TEST_CASE("free field of a harmonic point force equals the Green's function") {
  Run run("tone");
  const auto n = static_cast<std::size_t>(kT / kDt) + 1;
  run.forces(kDt, n, tone);
  const auto v = run.velocity();
  REQUIRE(v.size() == n);
  // Least-squares complex amplitude over the steady middle [1, 2] s.
  double cc = 0, ss = 0, cs = 0, vc = 0, vs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * kDt;
    if (t < 1.0 || t > 2.0) continue;
    const double c = std::cos(2 * kPi * kF0 * t), s = std::sin(2 * kPi * kF0 * t);
    cc += c * c, ss += s * s, cs += c * s, vc += v[i] * c, vs += v[i] * s;
  }
  const double det = cc * ss - cs * cs;
  const double a = (vc * ss - vs * cs) / det, b = (vs * cc - vc * cs) / det;
  const Complex measured(a, -b);  // v = Re(A e^{iωt}) = a cos − (−b) sin
  const railvib::soil::LayeredSoil soil({{0, 100e6, 0.3, 1800, 0.025}}, 2 * kPi * kF0);
  const Complex g = railvib::soil::surface_response(soil, {}, {10.0}).uz[0];
  // Upward velocity of a downward force: −iω g F0.
  const Complex expected = Complex(0, -2 * kPi * kF0) * g * 1e3;
  // 1 %: the ramps leak a little energy into the middle window and the
  // transfer function is interpolated between 0.5 Hz soil frequencies.
  CHECK(std::abs(measured) == Approx(std::abs(expected)).epsilon(0.01));
  CHECK(std::abs(std::arg(measured / expected)) * 180 / kPi < 1.0);
}

TEST_CASE("free field: a force at the end of the record does not wrap onto its start") {
  Run run("wrap");
  const auto n = static_cast<std::size_t>(kT / kDt) + 1;
  run.forces(kDt, n, pulse);
  const auto v = run.velocity();
  double peak = 0, early = 0;
  for (std::size_t i = 0; i < n; ++i) {
    peak = std::max(peak, std::abs(v[i]));
    if (static_cast<double>(i) * kDt < 0.5) early = std::max(early, std::abs(v[i]));
  }
  REQUIRE(peak > 0);
  // The response arrives at 10 m just before the record ends; without
  // padding its tail would reappear over the first tenths of a second with
  // a large part of the peak. What is left there is the band-limit ripple of
  // the 60 Hz cut and the non-causal precursor of hysteretic damping.
  CHECK(early < 1e-3 * peak);
}
