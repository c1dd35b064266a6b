// SPDX-License-Identifier: BSD-3-Clause
// The coupled vehicle/track simulation against statics, quasi-statics and
// its own contracts (determinism, loss of contact, clear refusals).
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>

#include <railvib/coupled/simulation.hpp>
#include <railvib/study/study.hpp>
#include <railvib/io/csv.hpp>
#include <railvib/vehicle/rigid_track.hpp>

#include "support/cli_runner.hpp"
#include "support/coupled_fixtures.hpp"
#include "support/power_car.hpp"
#include "support/track_fixtures.hpp"

using namespace railvib;
using Catch::Matchers::Contains;

namespace {

// One carriage (power-car data of the paper's Table 1) on a 60-sleeper
// Mévergnies track on the CLM foundation.
std::string study_text(const std::string& extra = "") {
  return "format = 1\ntitle = \"one carriage\"\n" + testing::mevergnies_track_toml(60, 8, false) + testing::mevergnies_clm_toml() +
         testing::power_car_toml("18") + R"([simulation]
integrator = "newmark"
dt = 1e-3
output_dt = 1e-2
)" + extra;
}

// The case's models (support/power_car.hpp), built as coupled::simulate builds them.
testing::CoupledCase build(const std::vector<std::string>& overrides = {}) { return testing::build_case(study_text(), overrides); }

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

Eigen::VectorXd static_state(const testing::CoupledCase& b, coupled::CoupledSystem& sys, double t) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sys.size());
  q.head(sys.vehicle_dofs()) = vehicle::static_equilibrium(b.on_rigid_rail).q;
  coupled::solve_static_equilibrium(sys, t, q);
  return q;
}

}  // namespace

TEST_CASE("At rest on the track the ballast carries the vehicle's weight", "[fast][coupled]") {
  // Statics: the extra ballast force under a vehicle standing mid-track is
  // its weight; the clamped rail ends, 27 m away, take e^{-βx} ≈ 1e-13 of it.
  const testing::CoupledCase b = build({"track.sleepers=120"});  // 72 m: the car stands 27 m from either end
  const double weight = b.vehicle->total_mass_kg * vehicle::kGravity_m_s2;
  const double middle = 0.5 * (b.track->flexible_begin_x() + b.track->flexible_end_x());
  coupled::CoupledSystem on(b.vehicle, b.track, {}, b.study.vehicle->hertz_constant_n_m1_5, 0.0, middle + 8.5);
  coupled::CoupledSystem off(b.vehicle, b.track, {}, b.study.vehicle->hertz_constant_n_m1_5, 0.0, -100.0);
  const Eigen::VectorXd q_on = static_state(b, on, 0), q_off = static_state(b, off, 0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(on.size());
  std::vector<double> f_on, f_off;
  on.ground_forces(q_on, zero, f_on);
  off.ground_forces(q_off, zero, f_off);
  CHECK(sum(f_on) - sum(f_off) == Approx(weight).epsilon(1e-6));
  double contact = 0;
  for (int w = 0; w < on.wheelsets(); ++w) contact += on.contact_force(w, 0, q_on);
  CHECK(contact == Approx(weight).epsilon(1e-9));  // Newton to 1e-9 of the load scale
  // Every sleeper under its own track weight alone when the train is away:
  // rail (2ρA·d) + sleeper, within the flexible part's interior.
  const double own = (2 * 7850 * 63.9e-4 * 0.6 + 150) * vehicle::kGravity_m_s2;
  CHECK(f_off[60] == Approx(own).epsilon(1e-3));  // the CLM coupling shares < 0.1 % at mid-track
}

TEST_CASE("A slow vehicle loads the track quasi-statically", "[fast][coupled]") {
  // At 5 m/s the track (first resonance ~50 Hz) and the suspension (~1 Hz,
  // barely excited by the gentle transition) respond quasi-statically: the
  // ground force under the central sleeper follows the static solution for
  // the vehicle at the same place. 2 %: the dynamic part left at this speed.
  const testing::CoupledCase b = build({"simulation.start_x=5.0", "simulation.duration=4.0"});
  const auto r = coupled::simulate(b.study);
  REQUIRE(r.time_s.size() == 401);
  coupled::CoupledSystem sys(b.vehicle, b.track, {}, b.study.vehicle->hertz_constant_n_m1_5, 5.0, 5.0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sys.size());
  const int central = b.track->central_sleeper();
  double peak = 0;
  for (double f : [&] { std::vector<double> v; for (const auto& g : r.ground_force_n) v.push_back(g[central]); return v; }())
    peak = std::max(peak, f);
  for (std::size_t k : {100u, 150u, 200u, 250u, 300u, 350u}) {
    const double t = r.time_s[k];
    const Eigen::VectorXd q = static_state(b, sys, t);
    std::vector<double> f;
    sys.ground_forces(q, zero, f);
    INFO("t = " << t << " s");
    CHECK(std::abs(r.ground_force_n[k][central] - f[central]) <= 0.02 * peak);
  }
}

TEST_CASE("The same study and seed give the same numbers", "[fast][coupled]") {
  const std::vector<std::string> o = {"simulation.start_x=10.0", "simulation.duration=0.3", "vehicle.speed_kmh=300",
                                      "simulation.dt=2e-4", "simulation.output_dt=2e-3", "irregularity.kind=fra", "irregularity.fra_class=6",
                                      "irregularity.seed=4"};
  auto text = study_text("[irregularity]\nkind = \"none\"\n");
  const auto a = coupled::simulate(parse_study(text, "s.toml", o));
  const auto b = coupled::simulate(parse_study(text, "s.toml", o));
  REQUIRE(a.ground_force_n.size() == b.ground_force_n.size());
  for (std::size_t k = 0; k < a.ground_force_n.size(); ++k) REQUIRE(a.ground_force_n[k] == b.ground_force_n[k]);
  auto o2 = o;
  o2.back() = "irregularity.seed=5";
  const auto c = coupled::simulate(parse_study(text, "s.toml", o2));
  CHECK(c.contact_force_n.back() != a.contact_force_n.back());
}

TEST_CASE("A deep dip makes the wheel lose contact, and contact comes back", "[fast][coupled]") {
  // A 3 mm, 0.4 m cosine dip at 300 km/h is crossed in 5 ms; in that time
  // the wheelset can fall only ~½(g + N/m)t² ≈ 0.7 mm, so it leaves the rail:
  // the contact force drops to exactly zero, then recovers.
  auto text = study_text("[irregularity]\nkind = \"none\"\ndefects = [{ x = 20.0, length = 0.4, amplitude = -3e-3 }]\n");
  const auto r = coupled::simulate(parse_study(text, "s.toml",
                                               {"simulation.start_x=15.0", "simulation.duration=0.2", "vehicle.speed_kmh=300",
                                                "simulation.dt=5e-5", "simulation.output_dt=5e-4"}));
  bool lost = false, back = false;
  for (const auto& c : r.contact_force_n) {
    if (c[0] == 0.0) lost = true;
    if (lost && c[0] > 50e3) back = true;
  }
  CHECK(lost);
  CHECK(back);
}

TEST_CASE("Simulations refuse what they cannot do, naming the key", "[fast][coupled]") {
  auto err = [](const std::string& text, const std::vector<std::string>& o) {
    try {
      (void)coupled::simulate(parse_study(text, "s.toml", o));
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  CHECK_THAT(err(study_text(), {"simulation.output_dt=1.5e-3"}), Contains("simulation.output_dt: must be a whole multiple of dt"));
  CHECK_THAT(err(study_text(), {"foundation.model=winkler", "foundation.mass=0", "foundation.k_coupling=0"}),
             Contains("`c_coupling` is not a key of [foundation]"));
  const std::string massless = study_text();
  auto winkler = massless;
  const auto b = winkler.find("[foundation]"), e = winkler.find("[vehicle]");
  winkler.replace(b, e - b, "[foundation]\nmodel = \"winkler\"\nk = 40e6\nc = 426e3\n");
  CHECK_THAT(err(winkler, {"simulation.integrator=rk4"}), Contains("explicit") && Contains("singular"));
  CHECK_THAT(err(study_text(), {"simulation.integrator=leapfrog"}), Contains("no integrator plugin named 'leapfrog'"));
  CHECK_THAT(err(study_text(), {"vehicle.speed_kmh=0"}), Contains("speed"));
  CHECK_THAT(err(study_text(), {"simulation.dt=0.02", "simulation.output_dt=0.02", "simulation.integrator=rk4",
                                "simulation.duration=2"}),
             Contains("stability limit"));
}

TEST_CASE("railvib simulate writes the contract CSVs", "[fast][coupled][cli]") {
  testing::ScratchDir tmp("simulate");
  const auto study = tmp.path / "one-car.toml";
  { std::ofstream(study) << study_text(); }
  const auto out = tmp.path / "out";
  const auto r = testing::run_cli("simulate '" + study.string() + "' -o '" + out.string() +
                                      "' --set simulation.start_x=-1 --set simulation.duration=0.1 --no-plot",
                                  tmp);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto g = io::read_csv(out / "ground_forces.csv");
  CHECK(g.names.front() == "time_s");
  CHECK(g.names[1] == "sleeper_0");
  CHECK(g.names.back() == "sleeper_59");
  CHECK(g.rows() == 11);
  const auto c = io::read_csv(out / "contact_forces.csv");
  CHECK(c.names == std::vector<std::string>{"time_s", "wheelset_0", "wheelset_1", "wheelset_2", "wheelset_3"});
}
