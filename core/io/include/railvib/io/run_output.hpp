// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The files of one run (DESIGN §6, docs/outputs.md), written the same way by
// the single commands (`railvib receptance`, `simulate`, `freefield`,
// `moving-load`) and by each run of `railvib study`, and read back by
// `freefield --forces`, `analyze` and Python:
//   receptance.csv            frequency_hz,direct_re,direct_im,cross_re,cross_im (m/N)
//   ground_forces.{csv,npz}   time_s,sleeper_<i> (N, downward)
//   contact_forces.{csv,npz}  time_s,wheelset_<i> (N)
//   ground_velocity.{csv,npz} time_s,receiver_<d>m (m/s, upward)
//   metrics.csv               receiver_m,ppv_m_s,kb_fmax
// A time series is a table whose first column is time_s, written as CSV (the
// default) or as an .npz of one float64 array per column (io/npz.hpp); the
// reader tells them apart by the extension. The receiver metrics and their
// attenuation fits (attenuation.csv) are computed and written by
// <railvib/analysis/receiver_metrics.hpp>.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <railvib/io/csv.hpp>
#include <railvib/soil/ground_forces.hpp>
#include <railvib/track/receptance.hpp>

namespace railvib::io {

/// How the time series of a run are written (`--format`).
enum class SeriesFormat { csv, npz };

/// "csv" / "npz"; nullopt for anything else.
[[nodiscard]] std::optional<SeriesFormat> parse_series_format(std::string_view name);
[[nodiscard]] const char* format_name(SeriesFormat f);
/// "ground_forces" -> "ground_forces.csv" or "ground_forces.npz".
[[nodiscard]] std::string series_file(const std::string& stem, SeriesFormat f);

/// Writes a table (one name per column, columns of one length): an .npz when
/// `file` ends in .npz, else CSV (one row per sample).
void write_table(const std::filesystem::path& file, const std::vector<std::string>& names,
                 const std::vector<std::vector<double>>& columns);
/// Reads a table written by write_table (or any railvib CSV): .npz by its
/// extension, else CSV. Errors are InputError naming the file.
[[nodiscard]] CsvTable read_table(const std::filesystem::path& file);
/// True when `file` is read as an .npz (its extension).
[[nodiscard]] bool is_npz(const std::filesystem::path& file);

/// time_s and one column `<prefix><i>` per entry of each sample's row.
void write_time_table(const std::filesystem::path& file, const std::string& prefix, const std::vector<double>& time_s,
                      const std::vector<std::vector<double>>& by_sample);

/// NumericalError naming the frequency when a value is not finite.
void write_receptance(const std::filesystem::path& file, const std::vector<double>& frequency_hz, const track::Receptance& r);

/// "receiver_9m" for 9.0.
[[nodiscard]] std::string receiver_column(double distance_m);

/// ground_velocity (velocity [receiver][sample]).
void write_ground_velocity(const std::filesystem::path& file, const std::vector<double>& time_s,
                           const std::vector<double>& receivers_m, const std::vector<std::vector<double>>& velocity_m_s);

/// ground_forces (time_s, sleeper_<index> per column of `f`).
void write_ground_forces(const soil::GroundForces& f, const std::filesystem::path& file);
/// Reads ground_forces.csv or .npz; checks a uniform time step (relative
/// 1e-6) and sleeper_<index> column names. Errors are InputError naming the file.
[[nodiscard]] soil::GroundForces read_ground_forces(const std::filesystem::path& file);

}  // namespace railvib::io

namespace railvib::soil {
// Their former home (the kernel's ground_forces.hpp), for code written against it.
using io::read_ground_forces;
using io::write_ground_forces;
}  // namespace railvib::soil
