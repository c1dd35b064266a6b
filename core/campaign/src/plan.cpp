// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/campaign/plan.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

#include <railvib/campaign/case_record.hpp>
#include <railvib/io/csv.hpp>

namespace railvib::campaign {

namespace fs = std::filesystem;

namespace {

// The table holding the leaf of a dotted path below `t`, and the leaf's name.
std::pair<study::Table, std::string> leaf(const study::Table& t, const std::string& path) {
  const auto dot = path.find('.');
  if (dot == std::string::npos) return {t, path};
  return leaf(t.table(path.substr(0, dot)), path.substr(dot + 1));
}

std::string slug(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return out;
}

Sweep read_sweep(const study::Table& sweep, const std::string& path) {
  Sweep s;
  s.key = path;
  s.where = sweep.locate(path);
  const auto [table, name] = leaf(sweep, path);
  try {
    s.numbers = table.numbers(name);
    for (double v : s.numbers) s.values.push_back(io::format_number(v));
  } catch (const InputError&) {
    std::vector<std::string> words;
    try {
      words = table.strings(name);
    } catch (const InputError&) {
      throw InputError(s.where, "sweep." + path, "must be an array of numbers or an array of strings");
    }
    for (const auto& w : words) s.values.push_back(study::toml_string(w));
  }
  if (s.values.empty()) throw InputError(s.where, "sweep." + path, "empty: give at least one value");
  return s;
}

// The seed of the first sample and whether the study has a random profile.
bool random_rail(const Study& s) {
  return s.irregularity && s.irregularity->kind == irregularity::IrregularityConfig::Kind::fra;
}

}  // namespace

std::string Plan::point_folder(std::size_t configuration, std::size_t point) const {
  std::string f = configurations[configuration].name;
  for (std::size_t k = 0; k < sweeps.size(); ++k) {
    const auto& key = sweeps[k].key;
    f += "-" + slug(key.substr(key.rfind('.') + 1)) + "_" + slug(sweeps[k].values[points[point][k]]);
  }
  return f;
}

std::vector<std::string> Plan::point_overrides(std::size_t ci, std::size_t pi) const {
  std::vector<std::string> set = configurations[ci].overrides;
  set.insert(set.end(), overrides.begin(), overrides.end());
  for (std::size_t k = 0; k < sweeps.size(); ++k) set.push_back(sweeps[k].key + "=" + sweeps[k].values[points[pi][k]]);
  return set;
}

Study Plan::point_study(std::size_t ci, std::size_t pi) const { return load_study(configurations[ci].file, point_overrides(ci, pi)); }

void Plan::apply_sample(std::size_t i, Study& st) const {
  const Sample& s = cases[i].sample;
  if (s.smooth) st.irregularity.reset();
  else if (random_rail(st)) st.irregularity->seed = s.seed;
}

Study Plan::case_study(std::size_t i) const {
  Study st = point_study(cases[i].configuration, cases[i].point);
  apply_sample(i, st);
  return st;
}

double estimate_run_cost(const Study& st) {
  if (!st.simulation || !st.track || !st.vehicle || !(st.vehicle->speed_m_s > 0)) return 0;
  const auto& t = *st.track;
  const auto& c = st.vehicle->composition;
  const auto& o = st.simulation->options;
  // The wheels' span: the train length of coupled::passage().
  double front = -HUGE_VAL, back = HUGE_VAL;
  for (const auto& b : c.bogies)
    for (double x : c.bogie_types[static_cast<std::size_t>(b.type)].wheelset_offsets_m) front = std::max(front, b.x_m + x), back = std::min(back, b.x_m + x);
  const double train_m = front > back ? front - back : 0.0;
  // passage(): from 10 m before the flexible track until the last wheelset is 10 m past it.
  const double flexible_m = (t.sleepers + 1) * t.spacing_m;
  const double duration_s = o.duration_s.value_or((flexible_m + 20.0 + train_m) / st.vehicle->speed_m_s);
  const double rail = 2.0 * ((t.sleepers + 1) * t.elements_per_bay - 1), sleepers = t.sleepers;
  // Model A: a bouncing mass per bogie (its share of the carbody included);
  // model C: carbodies and bogies bounce and pitch. Wheelsets bounce in both.
  const double vehicle = st.vehicle->model == vehicle::ModelKind::A ? static_cast<double>(c.bogies.size())
                                                                   : 2.0 * static_cast<double>(c.carbodies.size() + c.bogies.size());
  return duration_s / o.dt_s * (rail + sleepers + vehicle + c.wheelset_count());
}

std::vector<std::size_t> Plan::run_order(std::vector<std::size_t> todo) const {
  auto cost = [&](std::size_t i) { return run_costs[cases[i].configuration * points.size() + cases[i].point]; };
  std::stable_sort(todo.begin(), todo.end(), [&](std::size_t a, std::size_t b) { return cost(a) > cost(b); });
  return todo;
}

std::string Plan::point_label(std::size_t point) const {
  std::string s;
  for (std::size_t k = 0; k < sweeps.size(); ++k) {
    if (k) s += ", ";
    s += sweeps[k].key + " = " + sweeps[k].values[points[point][k]];
  }
  return s;
}

Plan read_plan(const fs::path& file, const std::vector<std::string>& overrides, int seeds_override) {
  const auto doc = study::Document::load(file);
  const study::Table root = doc->root();
  Plan plan;
  plan.file = file;
  const bool campaign = root.has("configuration");
  if (!campaign) {
    // A plain study file: one configuration, itself.
    Configuration c;
    c.name = file.stem().string();
    c.label = c.name;
    c.file = fs::absolute(file);
    c.where = root.where();
    plan.configurations.push_back(c);
    plan.title = c.name;
  } else {
    const auto format = root.integer("format");
    if (format != 1) root.fail("format", "unsupported campaign format " + std::to_string(format) + " (this railvib reads format 1)");
    plan.title = root.string_or("title", file.stem().string());
    const auto seeds = root.integer_or("seeds", 1);
    if (seeds < 1 || seeds > 100000) root.fail("seeds", "must be 1 to 100000 irregularity samples (got " + std::to_string(seeds) + ")");
    plan.seeds = static_cast<int>(seeds);
    plan.smooth = root.boolean_or("smooth", true);
    plan.fitted_reference = root.boolean_or("fitted_reference", true);
    plan.soil_reference = root.boolean_or("soil_reference", false);
    const auto tables = root.tables("configuration");
    if (tables.empty()) root.fail("configuration", "empty: list at least one [[configuration]]");
    std::set<std::string> names;
    for (std::size_t i = 0; i < tables.size(); ++i) {
      const auto& t = tables[i];
      Configuration c;
      c.where = t.where();
      c.name = t.string("name");
      if (c.name.empty() || c.name.find_first_of("/\\ .") != std::string::npos) {
        t.fail("name", "must be a non-empty folder name without '/', '\\', '.' or spaces");
      }
      if (!names.insert(c.name).second) t.fail("name", "configuration \"" + c.name + "\" is listed twice");
      c.label = t.string_or("label", c.name);
      c.file = doc->resolve(t.string("file"));
      if (!fs::is_regular_file(c.file)) t.fail("file", "no such study file: " + c.file.string());
      if (t.has("set")) c.overrides = t.strings("set");
      t.finish();
      plan.configurations.push_back(c);
    }
    plan.reference = 0;
    if (root.has("reference")) {
      const auto ref = root.string("reference");
      std::size_t i = 0;
      while (i < plan.configurations.size() && plan.configurations[i].name != ref) ++i;
      if (i == plan.configurations.size()) root.fail("reference", "names no configuration (\"" + ref + "\")");
      plan.reference = i;
    }
    if (root.has("sweep")) {
      const study::Table sweep = root.table("sweep");
      for (const auto& path : sweep.leaf_paths()) plan.sweeps.push_back(read_sweep(sweep, path));
      if (plan.sweeps.empty()) root.fail("sweep", "empty: give a study key and its values, e.g. vehicle.speed_kmh = [250, 300]");
    }
    root.finish();
  }

  if (seeds_override > 0) plan.seeds = seeds_override;
  plan.points = {{}};
  for (const auto& s : plan.sweeps) {
    std::vector<std::vector<std::size_t>> next;
    for (const auto& p : plan.points)
      for (std::size_t v = 0; v < s.values.size(); ++v) {
        next.push_back(p);
        next.back().push_back(v);
      }
    plan.points = std::move(next);
  }

  plan.overrides = overrides;
  for (std::size_t ci = 0; ci < plan.configurations.size(); ++ci) {
    const auto& c = plan.configurations[ci];
    for (std::size_t pi = 0; pi < plan.points.size(); ++pi) {
      Study base;
      try {
        base = plan.point_study(ci, pi);
        if (base.soil && !base.soil->receivers_m.empty()) (void)base.free_field_footprint();  // refuse before running
      } catch (const InputError& e) {
        // The campaign key that brought the bad value in, the study's own words after it.
        const std::string& key = e.where().file;
        for (std::size_t k = 0; k < plan.sweeps.size(); ++k) {
          if (key == "--set " + plan.sweeps[k].key) {
            throw InputError(plan.sweeps[k].where, "sweep." + plan.sweeps[k].key,
                             "value " + plan.sweeps[k].values[plan.points[pi][k]] + " for configuration \"" + c.name +
                                 "\" (" + c.file.filename().string() + "): " + e.reason());
          }
        }
        if (!campaign) throw;
        throw InputError(c.where, "configuration." + c.name, std::string(e.what()));
      }
      plan.study_digests.push_back(study_digest(base));
      plan.run_costs.push_back(estimate_run_cost(base));
      const std::string folder = plan.point_folder(ci, pi);
      auto add = [&](Sample s, std::string sub) { plan.cases.push_back({ci, pi, s, sub.empty() ? folder : folder + "/" + sub}); };
      if (random_rail(base)) {
        const auto first = base.irregularity->seed;
        for (int k = 0; k < plan.seeds; ++k) add({false, first + static_cast<unsigned long long>(k)}, k == 0 ? "" : "seed_" + std::to_string(first + k));
        if (plan.smooth) add({true, 0}, "smooth");
      } else {
        add({!base.irregularity || base.irregularity->kind == irregularity::IrregularityConfig::Kind::none, 0}, "");
      }
    }
  }
  return plan;
}

}  // namespace railvib::campaign
