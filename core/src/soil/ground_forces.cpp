#include <railvib/soil/ground_forces.hpp>

#include <cmath>

#include <railvib/core/error.hpp>
#include <railvib/io/csv.hpp>

namespace railvib::soil {

GroundForces read_ground_forces(const std::filesystem::path& file) {
  const io::CsvTable t = io::read_csv(file);
  GroundForces f;
  f.time_s = t.column("time_s");
  const SourceLocation where{file.string(), 1, 1};
  if (f.time_s.size() < 2) throw InputError(where, "time_s", "needs at least two samples");
  // NaN passes every comparison below: refuse it first, at its row.
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    for (std::size_t i = 0; i < t.columns[c].size(); ++i) {
      if (!std::isfinite(t.columns[c][i])) {
        throw InputError({file.string(), static_cast<int>(i + 2), 1}, t.names[c], "not a finite number (row " + std::to_string(i + 2) + ")");
      }
    }
  }
  const double dt = f.time_s[1] - f.time_s[0];
  if (!(dt > 0)) throw InputError(where, "time_s", "must increase");
  for (std::size_t i = 1; i < f.time_s.size(); ++i) {
    if (std::abs(f.time_s[i] - f.time_s[i - 1] - dt) > 1e-6 * dt) {
      throw InputError({file.string(), static_cast<int>(i + 2), 1}, "time_s", "the time step must be uniform (row " + std::to_string(i + 2) + ")");
    }
  }
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    const auto& name = t.names[c];
    if (name == "time_s") continue;
    if (name.rfind("sleeper_", 0) != 0) throw InputError(where, name, "unexpected column (expected sleeper_<index>)");
    int index = -1;
    try {
      std::size_t used = 0;
      index = std::stoi(name.substr(8), &used);
      if (used != name.size() - 8) index = -1;
    } catch (const std::exception&) {
      index = -1;
    }
    if (index < 0) throw InputError(where, name, "bad sleeper index");
    f.sleeper.push_back(index);
    f.force_n.push_back(t.columns[c]);
  }
  if (f.sleeper.empty()) throw InputError(where, "sleeper_0", "no sleeper_<index> columns");
  return f;
}

void write_ground_forces(const GroundForces& f, const std::filesystem::path& file) {
  std::vector<std::string> header{"time_s"};
  for (int s : f.sleeper) header.push_back("sleeper_" + std::to_string(s));
  io::CsvWriter csv(file, header);
  std::vector<double> row(header.size());
  for (std::size_t i = 0; i < f.time_s.size(); ++i) {
    row[0] = f.time_s[i];
    for (std::size_t c = 0; c < f.sleeper.size(); ++c) row[c + 1] = f.force_n[c][i];
    csv.row(row);
  }
  csv.close();
}

}  // namespace railvib::soil
