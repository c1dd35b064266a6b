// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/analysis/time_series.hpp>

#include <cmath>

#include <railvib/core/error.hpp>
#include <railvib/io/csv.hpp>
#include <railvib/io/run_output.hpp>

namespace railvib::analysis {

std::vector<TimeSeries> read_time_series(const std::filesystem::path& file, const std::vector<std::string>& columns,
                                         const std::string& time_column, double relative_tolerance) {
  if (columns.empty()) throw InputError({file.string(), 0, 0}, "", "no column asked for");
  const io::CsvTable table = io::read_table(file);
  const std::string where = file.string();
  // Data row i is CSV line i+2 (one header line); an .npz has no lines.
  const int lines = io::is_npz(file) ? 0 : 1;
  const auto& t = table.column(time_column);
  for (const auto& c : columns) (void)table.index(c);
  if (t.empty()) throw InputError({where, 2 * lines, lines}, time_column, "no data rows (the file has only a header)");
  if (t.size() < 2) throw InputError({where, 2 * lines, lines}, time_column, "only one sample: a time series needs at least 2");
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  if (!(dt > 0) || !std::isfinite(dt)) {
    throw InputError({where, 2 * lines, lines}, time_column, "time must increase (first " + io::format_number(t.front()) +
                                                     " s, last " + io::format_number(t.back()) + " s)");
  }
  // Each step against the first one (not the mean, which a single jump
  // would shift and so blame the wrong row).
  const double first = t[1] - t[0];
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double step = t[i] - t[i - 1];
    if (!(step > 0)) {
      throw InputError({where, (static_cast<int>(i) + 2) * lines, lines}, time_column,
                       "time does not increase (a non-monotonic time column): " + io::format_number(t[i]) +
                           " s after " + io::format_number(t[i - 1]) + " s");
    }
    if (!(std::abs(step - first) <= relative_tolerance * std::abs(first)) || !(step > 0)) {
      // Data row i+1 is file line i+2 (one header line, no blank lines).
      throw InputError({where, (static_cast<int>(i) + 2) * lines, lines}, time_column,
                       "non-uniform time step: " + io::format_number(step) + " s between " +
                           io::format_number(t[i - 1]) + " and " + io::format_number(t[i]) + " s, the first step is " +
                           io::format_number(first) + " s (resample to a constant step first)");
    }
  }
  std::vector<TimeSeries> out;
  for (const auto& c : columns) {
    TimeSeries s;
    s.file = file;
    s.name = c;
    s.t0_s = t.front();
    s.dt_s = dt;
    s.values = table.column(c);
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      if (!std::isfinite(s.values[i])) {
        throw InputError({where, (static_cast<int>(i) + 2) * lines, lines}, c, "not a finite number: " + io::format_number(s.values[i]));
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace railvib::analysis
