// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/study/moving_load_study.hpp>

#include <algorithm>

#include <railvib/track/quasi_static_passage.hpp>
#include <railvib/vehicle/rigid_track.hpp>
#include <railvib/vehicle/vehicle_model.hpp>

namespace railvib::propagation {

soil::TrackLine smeared_track(const track::TrackConfig& t) {
  soil::TrackLine l;
  const double d = t.spacing_m;
  l.bending_stiffness_nm2 = 2 * t.rail.E_pa * t.rail.I_m4;
  l.rail_mass_kg_m = 2 * t.rail.rho_kg_m3 * t.rail.A_m2;
  l.pad_stiffness_n_m2 = 2 * t.railpad.k_n_m / d;
  l.pad_damping_ns_m2 = 2 * t.railpad.c_ns_m / d;
  l.sleeper_mass_kg_m = t.sleeper_mass_kg / d;
  l.ballast_stiffness_n_m2 = t.ballast.k_n_m / d;
  l.ballast_damping_ns_m2 = t.ballast.c_ns_m / d;
  return l;
}

std::vector<AxleLoad> vehicle_axles(const Study& study) {
  const vehicle::VehicleConfig& cfg = study.require_vehicle();
  vehicle::VehicleModelOptions opt;
  opt.speed_m_s = cfg.speed_m_s;
  opt.rigid_rail_hertz_n_m1_5 = cfg.hertz_constant_n_m1_5;
  const auto vm = vehicle::build_vehicle_model(cfg.composition, cfg.model, opt);
  const auto eq = vehicle::static_equilibrium(vm);
  std::vector<AxleLoad> a;
  double lead = -1e300;
  for (const auto& w : vm.wheelsets) lead = std::max(lead, w.x_m);
  for (std::size_t i = 0; i < vm.wheelsets.size(); ++i) a.push_back({vm.wheelsets[i].x_m - lead, eq.wheel_load_n[i]});
  return a;
}

MovingLoadSetup moving_load_setup(const Study& study) {
  const track::TrackConfig& tc = study.require_track();
  const study::MovingLoadConfig ml = study.moving_load.value_or(study::MovingLoadConfig{});
  MovingLoadSetup s;
  s.model.track = smeared_track(tc);
  s.model.strip = ml.strip == "centre" ? soil::StripCondition::centre : soil::StripCondition::mean;
  s.model.tolerance = ml.tolerance;
  if (study.soil) {
    s.model.soil = study.soil->layers;
    if (!(tc.sleeper_length_m > 0))
      throw InputError(study.document->root().locate("track.sleeper"), "track.sleeper.length",
                       "the moving-load model loads the soil through a strip the sleeper length wide: give it (m)");
    s.model.strip_width_m = tc.sleeper_length_m;
    s.options.receivers_m = study.soil->receivers_m;
    s.rayleigh_speed_m_s = soil::rayleigh_speed_m_s(study.soil->layers.front());
  } else {
    const std::string taken = "the moving-load model takes a [soil] (the track on the layered soil, whatever "
                              "[foundation] says) or, without [soil], model = \"winkler\" (with or without k)";
    if (!study.foundation)
      throw InputError(study.document->root().where(), "foundation.model", "missing: " + taken);
    const FoundationSpec& f = *study.foundation;
    if (f.model != "winkler")
      throw InputError(f.where, "foundation.model", "\"" + f.model + "\" cannot carry the moving-load model: " + taken);
    // The plugin checks its own keys; made here, it reports them at their lines.
    (void)study.require_foundation();
    const Parameters& p = f.parameters;
    const double d = tc.spacing_m;
    s.model.bed.rigid = !p.has("k");
    if (!s.model.bed.rigid) {
      s.model.bed.stiffness_n_m2 = p.number("k") / d;
      s.model.bed.damping_ns_m2 = p.number_or("c", 0.0) / d;
      s.model.bed.mass_kg_m2 = p.number_or("mass", 0.0) / d;
    }
  }
  double speed_kmh = ml.speed_kmh;
  if (!(speed_kmh > 0) && study.vehicle && study.vehicle->speed_m_s > 0) speed_kmh = study.vehicle->speed_m_s * 3.6;
  if (!(speed_kmh > 0)) speed_kmh = 300;
  s.options.speed_m_s = speed_kmh / 3.6;
  s.options.f_max_hz = ml.f_max_hz;
  s.options.wavenumbers = ml.wavenumbers;
  s.options.window_m = ml.window_m;
  s.options.clearance_m = ml.clearance_m;
  if (!ml.axles_file.empty()) {
    for (const auto& a : track::read_axles(ml.axles_file)) s.axles.push_back({a.x0_m, a.load_n});
    s.axle_source = ml.axles_file.string();
  } else if (study.vehicle) {
    s.axles = vehicle_axles(study);
    s.axle_source = "the [vehicle]'s static wheelset loads";
  } else {
    for (const auto& a : track::thalys_like_axles()) s.axles.push_back({a.x0_m, a.load_n});
    s.axle_source = "a Thalys-like axle list (no [vehicle], no moving_load.axles)";
  }
  if (!s.axles.empty()) {
    double lead = s.axles.front().position_m;
    for (const auto& a : s.axles) lead = std::max(lead, a.position_m);
    for (auto& a : s.axles) a.position_m -= lead;
  }
  s.dynamic = ml.dynamic;
  s.dynamic_options.table_step_hz = ml.dynamic_step_hz;
  s.model.validate();
  // The study's keys for the options wavenumber_grid checks.
  const SourceLocation at = study.moving_load ? study.moving_load->where : study.document->root().where();
  try {
    (void)(s.dynamic ? dynamic_wavenumber_grid(s.model, s.axles, s.options) : wavenumber_grid(s.model, s.axles, s.options));
  } catch (const InputError& e) {
    if (!e.where().empty()) throw;
    const std::string& k = e.key();
    std::string key = k;
    if (k == "MovingLoadOptions.wavenumbers") key = "moving_load.wavenumbers";
    else if (k == "MovingLoadOptions.window_m") key = "moving_load.window";
    else if (k == "MovingLoadOptions.clearance_m") key = "moving_load.clearance";
    else if (k == "MovingLoadOptions.speed_m_s") key = "moving_load.speed_kmh";
    else if (k == "MovingLoadOptions.receivers_m") {
      throw InputError(study.document->root().locate("soil.receivers"), "soil.receivers", e.reason());
    }
    throw InputError(at, key, e.reason());
  }
  return s;
}

}  // namespace railvib::propagation
