// SPDX-License-Identifier: BSD-3-Clause
// study::problem_of / site_of (issue 22 step 4) against the derivations the
// CLI, the campaign, Python and the benchmarks each wrote out before: the
// track on its foundation, the vehicle built at the study's speed, the Hertz
// constant, the taper and wheel flats of [irregularity] (their radius the
// vehicle's), the profile over the passage ± 1 m, and the free-field site.
// A second derivation of the same objects, so every comparison is exact
// (the same arithmetic in the same order): a field dropped or taken from the
// wrong section fails it.
#include <catch2/catch.hpp>

#include <railvib/coupled/simulation.hpp>
#include <railvib/irregularity/irregularity_config.hpp>
#include <railvib/study/study.hpp>

#include "study_campaign/short_study.hpp"

using namespace railvib;

namespace {

// The former derivation of study/simulation.cpp (and benchmarks/simulate_bench.cpp).
coupled::Problem former_problem(const Study& study) {
  const auto& vc = study.require_vehicle();
  coupled::Problem p;
  p.track = std::make_shared<const track::TrackModel>(study.require_track(), study.require_foundation());
  p.vehicle = std::make_shared<const vehicle::VehicleModel>(build_vehicle_model(vc.composition, vc.model, {.speed_m_s = vc.speed_m_s}));
  p.hertz_constant_n_m1_5 = vc.hertz_constant_n_m1_5;
  if (study.irregularity) {
    p.taper_irregularity = study.irregularity->taper;
    p.wheel_flats = study.irregularity->wheel_flats;
    for (auto& f : p.wheel_flats) f.wheel_radius_m = vc.wheel_radius_m;
    const coupled::Passage pass = coupled::passage(p, study.require_simulation().options);
    p.profile = irregularity::make_rail_profile(*study.irregularity, pass.x_begin_m - 1.0, pass.x_end_m + 1.0);
  }
  return p;
}

bool same_matrix(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && Eigen::MatrixXd(a) == Eigen::MatrixXd(b);
}

const std::string kFlats = "irregularity.wheel_flats=[{ wheelset = 1, length = 0.04 }]";

}  // namespace

TEST_CASE("problem_of builds the problem of the former derivation, field by field", "[fast][study]") {
  const Study study = parse_study(testing::short_study_toml(testing::kClm, "C"), "short.toml", {kFlats, "irregularity.taper=false"});
  const coupled::Problem p = study::problem_of(study), q = former_problem(study);
  CHECK(same_matrix(p.track->K(), q.track->K()));
  CHECK(same_matrix(p.track->C(), q.track->C()));
  CHECK(same_matrix(p.track->M(), q.track->M()));
  CHECK(p.vehicle->mb.dofs() == q.vehicle->mb.dofs());
  CHECK(p.speed_m_s() == q.speed_m_s());
  CHECK(p.speed_m_s() == 60.0);  // speed_kmh = 216 in the file
  CHECK(p.hertz_constant_n_m1_5 == q.hertz_constant_n_m1_5);
  CHECK_FALSE(p.taper_irregularity);
  REQUIRE(p.wheel_flats.size() == 1);
  CHECK(p.wheel_flats[0].wheel_radius_m == 0.46);  // [vehicle] wheel_radius, not the flat's own default
  CHECK(p.wheel_flats[0].wheelset == q.wheel_flats[0].wheelset);
  // The profile over the same range from the same seed: equal everywhere the
  // wheels go, and beyond (both zero outside their samples).
  const coupled::ProfileRange r = coupled::profile_range(p, study.require_simulation().options);
  const coupled::Passage pass = coupled::passage(p, study.require_simulation().options);
  CHECK(r.x_begin_m == pass.x_begin_m - 1.0);
  CHECK(r.x_end_m == pass.x_end_m + 1.0);
  double rms = 0;
  for (double x = r.x_begin_m - 5; x <= r.x_end_m + 5; x += 0.037) {
    CHECK(p.profile.height(x) == q.profile.height(x));
    rms += p.profile.height(x) * p.profile.height(x);
  }
  CHECK(rms > 0);  // a rough rail, not two empty profiles
}

TEST_CASE("problem_of without [irregularity] is a smooth rail, and its errors are at the study's keys", "[fast][study]") {
  const Study smooth = parse_study(testing::short_study_toml(testing::kWinkler), "short.toml", {"irregularity.kind=\"none\""});
  CHECK(study::problem_of(smooth).profile.height(10.0) == 0.0);
  // A flat on a wheelset the vehicle lacks (4 bogies × 2 wheelsets): named at the study key.
  const Study bad = parse_study(testing::short_study_toml(testing::kWinkler), "short.toml",
                                {"irregularity.wheel_flats=[{ wheelset = 8, length = 0.04 }]"});
  CHECK_THROWS_WITH(study::problem_of(bad), Catch::Contains("irregularity.wheel_flats[0].wheelset"));
  // 60 m/s × 0.02 s = 1.2 m per step, two rail elements (0.6 m): refused at the step.
  const Study fast = parse_study(testing::short_study_toml(testing::kWinkler), "short.toml", {"simulation.dt=0.02", "simulation.output_dt=0.02"});
  CHECK_THROWS_WITH(study::problem_of(fast), Catch::Contains("simulation.dt"));
}

TEST_CASE("a CoupledSystem made from a problem takes its speed from the vehicle and its surface from contact_surface", "[fast][study]") {
  const Study study = parse_study(testing::short_study_toml(testing::kClm), "short.toml", {kFlats});
  const coupled::Problem p = study::problem_of(study);
  coupled::CoupledSystem a(p, 3.0);
  coupled::CoupledSystem b(p.vehicle, p.track, p.profile, p.hertz_constant_n_m1_5, p.vehicle->speed_m_s, 3.0, coupled::contact_surface(p));
  // A state with every wheel in contact, the train 0.4 s on: the residuals
  // carry the wheel positions (speed), the profile and the flat.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(a.size()), v = q, acc = q, ra(a.size()), rb(b.size());
  for (int w = 0; w < a.wheelsets(); ++w) q[a.wheel_dof(w)] = a.surface_height(w, 0.4) - 1e-5;
  a.residual(0.4, q, v, acc, ra);
  b.residual(0.4, q, v, acc, rb);
  CHECK(ra == rb);
  for (int w = 0; w < a.wheelsets(); ++w) CHECK(a.wheel_x(w, 0.4) == b.wheel_x(w, 0.4));
  CHECK(a.wheel_x(0, 0.4) == Approx(3.0 + 60.0 * 0.4).epsilon(1e-15));  // x = x_shift + v t at 216 km/h
}

TEST_CASE("site_of is the site the free field was given by the CLI, Python and the campaign", "[fast][study]") {
  const Study study = parse_study(testing::short_study_toml(testing::kWinkler), "short.toml");
  const propagation::Site s = study::site_of(study);
  const auto& tc = study.require_track();
  const auto& sc = study.require_soil();
  const propagation::Site former{sc.layers, study.free_field_footprint(), tc.spacing_m, tc.sleepers / 2, sc.receivers_m};
  REQUIRE(s.layers.size() == former.layers.size());
  CHECK(s.layers[0].E_pa == former.layers[0].E_pa);
  CHECK(s.layers[0].damping == former.layers[0].damping);
  CHECK(s.footprint.length_m == former.footprint.length_m);
  CHECK(s.footprint.width_m == former.footprint.width_m);
  CHECK(s.spacing_m == former.spacing_m);
  CHECK(s.central_sleeper == 30);  // 60 sleepers
  CHECK(s.receivers_m == std::vector<double>{8.0, 16.0, 32.0});
  const Study none = parse_study(testing::short_study_toml(testing::kWinkler), "short.toml", {"soil.receivers=[]"});
  CHECK_THROWS_WITH(study::site_of(none), Catch::Contains("soil.receivers"));
}
