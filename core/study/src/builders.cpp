// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/study/builders.hpp>

#include <railvib/study/study.hpp>

#include "run_keys.hpp"

namespace railvib::study {

coupled::Problem problem_models_of(const Study& study) {
  const auto& tc = study.require_track();
  const auto foundation = study.require_foundation();
  const auto& vc = study.require_vehicle();
  const SimulationConfig& sc = study.require_simulation();
  coupled::Problem problem;
  problem.track = std::make_shared<const track::TrackModel>(tc, foundation);
  problem.vehicle = std::make_shared<const vehicle::VehicleModel>(
      build_vehicle_model(vc.composition, vc.model, {.speed_m_s = vc.speed_m_s}));
  problem.hertz_constant_n_m1_5 = vc.hertz_constant_n_m1_5;
  if (study.irregularity) {
    problem.taper_irregularity = study.irregularity->taper;
    problem.wheel_flats = study.irregularity->wheel_flats;
    for (auto& f : problem.wheel_flats) f.wheel_radius_m = vc.wheel_radius_m;
  }
  detail::validated(study.document->root(), detail::run_keys(), [&] {
    problem.validate();
    sc.options.validate(problem);
  });
  return problem;
}

irregularity::RailProfile rail_profile_of(const coupled::Problem& problem, const irregularity::IrregularityConfig* irregularity,
                                          const coupled::Options& options,
                                          const irregularity::MeasuredProfileReader& read_measured) {
  if (!irregularity) return {};
  const coupled::ProfileRange r = coupled::profile_range(problem, options);
  if (!read_measured) return irregularity::make_rail_profile(*irregularity, r.x_begin_m, r.x_end_m);
  return irregularity::make_rail_profile(*irregularity, r.x_begin_m, r.x_end_m, read_measured);
}

coupled::Problem problem_of(const Study& study) {
  coupled::Problem problem = problem_models_of(study);
  problem.profile = rail_profile_of(problem, study.irregularity ? &*study.irregularity : nullptr, study.simulation->options);
  return problem;
}

propagation::Site site_of(const Study& study) {
  const auto& tc = study.require_track();
  const auto& sc = study.require_soil();
  if (sc.receivers_m.empty()) throw InputError(sc.where, "soil.receivers", "missing: the free field needs receiver distances");
  return {sc.layers, study.free_field_footprint(), tc.spacing_m, tc.sleepers / 2, sc.receivers_m};
}

}  // namespace railvib::study
