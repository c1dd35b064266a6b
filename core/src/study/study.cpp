#include <railvib/study/study.hpp>

#include <cmath>

#include <railvib/soil/host_parameters.hpp>
#include <railvib/core/checks.hpp>
#include <railvib/study/sections.hpp>

#include "validated.hpp"

namespace railvib {

std::vector<double> ReceptanceConfig::frequencies_hz() const {
  std::vector<double> f;
  const auto n = static_cast<long>(std::floor((f_max_hz - f_min_hz) / f_step_hz + 1e-9)) + 1;
  f.reserve(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) f.push_back(f_min_hz + static_cast<double>(i) * f_step_hz);
  return f;
}

void ReceptanceConfig::validate() const {
  checks::non_negative("ReceptanceConfig.f_min_hz", f_min_hz);
  checks::positive("ReceptanceConfig.f_max_hz", f_max_hz);
  checks::positive("ReceptanceConfig.f_step_hz", f_step_hz);
  if (!(f_max_hz > f_min_hz)) throw InputError("ReceptanceConfig.f_max_hz", "f_max must be greater than f_min");
  if ((f_max_hz - f_min_hz) / f_step_hz > 1e7) throw InputError("ReceptanceConfig.f_step_hz", "more than 10 million frequencies");
}

namespace {

const study::detail::FieldKeys kReceptanceKeys{
    "ReceptanceConfig", {{"f_min_hz", "f_min"}, {"f_max_hz", "f_max"}, {"f_step_hz", "f_step"}}};

ReceptanceConfig read_receptance(const study::Table& t) {
  ReceptanceConfig r;
  r.f_min_hz = t.number_or("f_min", r.f_min_hz);
  r.f_max_hz = t.number_or("f_max", r.f_max_hz);
  r.f_step_hz = t.number_or("f_step", r.f_step_hz);
  t.finish();
  study::detail::validated(t, {kReceptanceKeys}, [&] { r.validate(); });
  return r;
}

Study read(std::shared_ptr<study::Document> doc) {
  Study s;
  s.document = doc;
  const study::Table root = doc->root();
  const auto format = root.integer("format");
  if (format != 1) root.fail("format", "unsupported study format " + std::to_string(format) + " (this railvib reads format 1)");
  s.title = root.string_or("title", doc->file().stem().string());
  if (root.has("plugin_path")) {
    for (const auto& p : root.strings("plugin_path")) s.plugin_path.push_back(doc->resolve(p));
  }
  if (auto t = root.optional_table("track")) s.track = study::read_track(*t);
  if (auto t = root.optional_table("receptance")) s.receptance = read_receptance(*t);
  if (auto t = root.optional_table("vehicle")) s.vehicle = study::read_vehicle(*t, *doc);
  if (auto t = root.optional_table("soil")) s.soil = study::read_soil(*t);
  if (auto t = root.optional_table("irregularity")) s.irregularity = study::read_irregularity(*t, *doc);
  if (auto t = root.optional_table("simulation")) s.simulation = study::read_simulation(*t);
  if (auto t = root.optional_table("foundation")) {
    FoundationSpec f;
    f.model = t->string("model");
    f.where = t->where("model");
    f.parameters = t->parameters({"model"});
    soil::add_host_parameters(s.soil ? &*s.soil : nullptr, s.track ? &*s.track : nullptr, f.parameters);
    s.foundation_model = s.plugin_loader().make_foundation(f.model, f.parameters);
    s.foundation = std::move(f);
  }
  root.finish();
  return s;
}

}  // namespace

Study load_study(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  return read(study::Document::load(file, overrides));
}

Study parse_study(const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  return read(study::Document::parse(text, name, overrides));
}

const track::TrackConfig& Study::require_track() const {
  if (!track) throw InputError(document->root().where(), "track", "this command needs a [track] section");
  return *track;
}
const ReceptanceConfig& Study::require_receptance() const {
  if (!receptance) throw InputError(document->root().where(), "receptance", "this command needs a [receptance] section");
  return *receptance;
}
std::shared_ptr<const Foundation> Study::require_foundation() const {
  if (!foundation_model) throw InputError(document->root().where(), "foundation", "this command needs a [foundation] section");
  return foundation_model;
}

const vehicle::VehicleConfig& Study::require_vehicle() const {
  if (!vehicle) throw InputError(document->root().where(), "vehicle", "this command needs a [vehicle] section");
  return *vehicle;
}

}  // namespace railvib
