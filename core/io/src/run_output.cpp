// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/io/run_output.hpp>

#include <charconv>
#include <cmath>
#include <map>

#include <railvib/core/error.hpp>
#include <railvib/io/npz.hpp>

namespace railvib::io {

std::optional<SeriesFormat> parse_series_format(std::string_view name) {
  if (name == "csv") return SeriesFormat::csv;
  if (name == "npz") return SeriesFormat::npz;
  return std::nullopt;
}

const char* format_name(SeriesFormat f) { return f == SeriesFormat::npz ? "npz" : "csv"; }

std::string series_file(const std::string& stem, SeriesFormat f) { return stem + "." + format_name(f); }

bool is_npz(const std::filesystem::path& file) { return file.extension() == ".npz"; }

void write_table(const std::filesystem::path& file, const std::vector<std::string>& names,
                 const std::vector<std::vector<double>>& columns) {
  if (is_npz(file)) {
    write_npz(file, names, columns);
    return;
  }
  CsvWriter csv(file, names);
  const std::size_t n = columns.empty() ? 0 : columns.front().size();
  std::vector<double> row(columns.size());
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t c = 0; c < columns.size(); ++c) row[c] = columns[c][k];
    csv.row(row);
  }
  csv.close();
}

CsvTable read_table(const std::filesystem::path& file) { return is_npz(file) ? read_npz(file) : read_csv(file); }

void write_time_table(const std::filesystem::path& file, const std::string& prefix, const std::vector<double>& time,
                      const std::vector<std::vector<double>>& by_sample) {
  std::vector<std::string> names{"time_s"};
  const std::size_t n = by_sample.empty() ? 0 : by_sample.front().size();
  for (std::size_t i = 0; i < n; ++i) names.push_back(prefix + std::to_string(i));
  std::vector<std::vector<double>> columns(n + 1, std::vector<double>(time.size()));
  columns[0] = time;
  for (std::size_t k = 0; k < time.size(); ++k)
    for (std::size_t i = 0; i < n; ++i) columns[i + 1][k] = by_sample[k][i];
  write_table(file, names, columns);
}

void write_receptance(const std::filesystem::path& file, const std::vector<double>& f, const track::Receptance& r) {
  CsvWriter csv(file, {"frequency_hz", "direct_re", "direct_im", "cross_re", "cross_im"});
  for (std::size_t i = 0; i < f.size(); ++i) {
    const auto d = r.direct_m_per_n[i], c = r.cross_m_per_n[i];
    if (!std::isfinite(d.real()) || !std::isfinite(c.real())) {
      throw NumericalError("receptance is not finite at " + format_number(f[i]) + " Hz");
    }
    csv.row({f[i], d.real(), d.imag(), c.real(), c.imag()});
  }
  csv.close();
}

std::string receiver_column(double d) { return "receiver_" + format_number(d) + "m"; }

void write_ground_velocity(const std::filesystem::path& file, const std::vector<double>& time,
                           const std::vector<double>& receivers, const std::vector<std::vector<double>>& velocity) {
  std::vector<std::string> names{"time_s"};
  for (double d : receivers) names.push_back(receiver_column(d));
  std::vector<std::vector<double>> columns{time};
  columns.insert(columns.end(), velocity.begin(), velocity.end());
  write_table(file, names, columns);
}

void write_ground_forces(const soil::GroundForces& f, const std::filesystem::path& file) {
  std::vector<std::string> names{"time_s"};
  for (int s : f.sleeper) names.push_back("sleeper_" + std::to_string(s));
  std::vector<std::vector<double>> columns{f.time_s};
  columns.insert(columns.end(), f.force_n.begin(), f.force_n.end());
  write_table(file, names, columns);
}

soil::GroundForces read_ground_forces(const std::filesystem::path& file) {
  const CsvTable t = read_table(file);
  // Where sample i is: its CSV line (one header line), or its index in an .npz array.
  const bool npz = is_npz(file);
  auto at = [&](std::size_t i) { return SourceLocation{file.string(), npz ? 0 : static_cast<int>(i + 2), npz ? 0 : 1}; };
  auto which = [&](std::size_t i) { return npz ? "(sample " + std::to_string(i) + ")" : "(row " + std::to_string(i + 2) + ")"; };
  soil::GroundForces f;
  f.time_s = t.column("time_s");
  const SourceLocation where{file.string(), npz ? 0 : 1, npz ? 0 : 1};
  if (f.time_s.size() < 2) throw InputError(where, "time_s", "needs at least two samples");
  // NaN passes every comparison below: refuse it first, at its row.
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    for (std::size_t i = 0; i < t.columns[c].size(); ++i) {
      if (!std::isfinite(t.columns[c][i])) throw InputError(at(i), t.names[c], "not a finite number " + which(i));
    }
  }
  const double dt = f.time_s[1] - f.time_s[0];
  if (!(dt > 0)) throw InputError(where, "time_s", "must increase");
  for (std::size_t i = 1; i < f.time_s.size(); ++i) {
    if (std::abs(f.time_s[i] - f.time_s[i - 1] - dt) > 1e-6 * dt) {
      throw InputError(at(i), "time_s", "the time step must be uniform " + which(i));
    }
  }
  std::map<int, std::string> seen;  // sleeper index -> the column that gave it
  bool time_seen = false;
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    const auto& name = t.names[c];
    if (name == "time_s") {
      if (time_seen) throw InputError(where, name, "a second time_s column");
      time_seen = true;
      continue;
    }
    if (name.rfind("sleeper_", 0) != 0) throw InputError(where, name, "unexpected column (expected sleeper_<index>)");
    // Decimal digits only: stoi would also read "+3" or " 3" as sleeper 3.
    const std::string digits = name.substr(8);
    int index = -1;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || ec != std::errc() ||
        end != digits.data() + digits.size()) {
      throw InputError(where, name, "bad sleeper index (expected sleeper_<index>, index 0, 1, 2, ...)");
    }
    // Two columns for one sleeper would be summed as two sleepers' loads, or one dropped.
    if (const auto [it, fresh] = seen.emplace(index, name); !fresh) {
      throw InputError(where, name, "a second column for sleeper " + std::to_string(index) + " (after " + it->second + ")");
    }
    f.sleeper.push_back(index);
    f.force_n.push_back(t.columns[c]);
  }
  if (f.sleeper.empty()) throw InputError(where, "sleeper_0", "no sleeper_<index> columns");
  return f;
}

}  // namespace railvib::io
