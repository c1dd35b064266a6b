// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// NumPy .npz files (numpy.lib.format, format version 1.0): a zip archive
// (written and read through libzip; stored, as numpy.savez, and read
// stored or deflated, as numpy.savez_compressed) holding one `<name>.npy` per
// array, each a 1-D little-endian float64 ('<f8') array, in the order given,
// so that `numpy.load(file)[name]` returns the very doubles written. This is
// railvib's binary form of a CSV table (io/run_output.hpp): one array per
// CSV column, named as the column (units in the name: time_s, sleeper_3).
#include <filesystem>
#include <string>
#include <vector>

#include <railvib/io/csv.hpp>

namespace railvib::io {

/// Writes `names[i]` -> `columns[i]` (all of one length). Throws InputError
/// naming the file when it cannot be written or a name is empty.
void write_npz(const std::filesystem::path& file, const std::vector<std::string>& names,
               const std::vector<std::vector<double>>& columns);

/// Reads an .npz of 1-D float64 arrays of one length into a table (names in
/// archive order). A file that is not a zip, is truncated or fails its CRC,
/// an array that is not 1-D '<f8', or arrays of different lengths: InputError
/// naming the file (and the array).
[[nodiscard]] CsvTable read_npz(const std::filesystem::path& file);

}  // namespace railvib::io
