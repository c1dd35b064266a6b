#include <railvib/study/sections.hpp>

#include <cmath>

namespace railvib::study {

SimulationConfig read_simulation(const Table& t) {
  SimulationConfig c;
  c.integrator = t.string_or("integrator", c.integrator);
  c.where_integrator = t.where("integrator");
  c.dt_s = t.positive_or("dt", c.dt_s);
  c.output_dt_s = t.positive_or("output_dt", c.output_dt_s);
  const double ratio = c.output_dt_s / c.dt_s;
  if (ratio < 1 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6 * ratio) {
    t.fail("output_dt", "must be a whole multiple of dt (so that fixed-step schemes keep one step size)");
  }
  c.start_x_m = t.optional_number("start_x");
  if (t.has("duration")) c.duration_s = t.positive("duration");
  // The integrator's own table, e.g. [simulation.newmark]; absent: defaults.
  if (auto sub = t.optional_table(c.integrator)) {
    c.integrator_parameters = sub->parameters();
  } else {
    c.integrator_parameters = Parameters(t.qualified(c.integrator), t.where());
  }
  t.finish();
  return c;
}

}  // namespace railvib::study
