// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/study/moving_load_config.hpp>

#include <cmath>

#include <railvib/core/checks.hpp>
#include <railvib/study/document.hpp>

#include "read_moving_load.hpp"
#include "validated.hpp"

namespace railvib::study {

void MovingLoadConfig::validate() const {
  if (!(speed_kmh >= 0 && speed_kmh <= 1500))
    throw InputError("MovingLoadConfig.speed_kmh", "must be > 0 and at most 1500 km/h (got " + checks::show(speed_kmh) + ")");
  checks::positive("MovingLoadConfig.f_max_hz", f_max_hz);
  checks::non_negative("MovingLoadConfig.window_m", window_m);
  checks::non_negative("MovingLoadConfig.clearance_m", clearance_m);
  if (wavenumbers % 2 != 0)
    throw InputError("MovingLoadConfig.wavenumbers", "must be even (got " + std::to_string(wavenumbers) + ")");
  if (strip != "mean" && strip != "centre")
    throw InputError("MovingLoadConfig.strip", "must be \"mean\" or \"centre\" (got \"" + strip + "\")");
  if (!(tolerance > 0 && tolerance < 0.1))
    throw InputError("MovingLoadConfig.tolerance", "must be in (0, 0.1) (got " + checks::show(tolerance) + ")");
  if (!(dynamic_step_hz >= 0) || !std::isfinite(dynamic_step_hz))
    throw InputError("MovingLoadConfig.dynamic_step_hz", "must be >= 0 Hz (got " + checks::show(dynamic_step_hz) + ")");
}

namespace {

const detail::FieldKeys kMovingLoadKeys{"MovingLoadConfig",
                                        {{"speed_kmh", "speed_kmh"},
                                         {"f_max_hz", "f_max"},
                                         {"wavenumbers", "wavenumbers"},
                                         {"window_m", "window"},
                                         {"clearance_m", "clearance"},
                                         {"strip", "strip"},
                                         {"tolerance", "tolerance"},
                                         {"axles_file", "axles"},
                                         {"dynamic", "dynamic"},
                                         {"dynamic_step_hz", "dynamic_step"}}};

}  // namespace

const KeySchema& moving_load_keys() {
  static const KeySchema k{
      {{"", {"speed_kmh", "f_max", "wavenumbers", "window", "clearance", "strip", "tolerance", "axles", "dynamic", "dynamic_step"}}}};
  return k;
}

MovingLoadConfig read_moving_load(const Table& t, const Document& doc) {
  t.check_keys(moving_load_keys());
  MovingLoadConfig c;
  c.where = t.where();
  if (t.has("speed_kmh")) {
    c.speed_kmh = t.number("speed_kmh");
    if (!(c.speed_kmh > 0)) t.fail("speed_kmh", "must be > 0 and at most 1500 km/h (got " + checks::show(c.speed_kmh) + ")");
  }
  c.f_max_hz = t.number_or("f_max", c.f_max_hz);
  if (t.has("wavenumbers")) {
    const auto n = t.integer("wavenumbers");
    if (n < 2 || n > (1LL << 24)) t.fail("wavenumbers", "must be between 2 and 2^24 (got " + std::to_string(n) + ")");
    c.wavenumbers = static_cast<std::size_t>(n);
  }
  c.window_m = t.number_or("window", c.window_m);
  c.clearance_m = t.number_or("clearance", c.clearance_m);
  c.strip = t.string_or("strip", c.strip);
  c.tolerance = t.number_or("tolerance", c.tolerance);
  if (t.has("axles")) c.axles_file = doc.resolve(t.string("axles"));
  c.dynamic = t.boolean_or("dynamic", false);
  c.dynamic_step_hz = t.number_or("dynamic_step", c.dynamic_step_hz);
  t.finish();
  detail::validated(t, {kMovingLoadKeys}, [&] { c.validate(); });
  return c;
}

}  // namespace railvib::study
