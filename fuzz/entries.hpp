// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The libFuzzer entry points of railvib's readers (docs/fuzzing.md), as plain
// functions: fuzz/fuzz_*.cpp hand them to libFuzzer (clang), and
// tests/fuzz replays the seeds and every kept crashing input through the very
// same functions (any compiler). Each feeds the bytes to a reader exactly as
// the CLI would and returns 0 when the reader accepted them or refused them
// with an InputError whose message names the input file. Anything else is a
// finding: another exception escapes, a message without the file name aborts.
#include <cstddef>
#include <cstdint>

namespace railvib::fuzz {

/// A whole study file through load_study's reader and validator
/// (parse_study: every section read and checked; no plugin is made, nothing
/// is run).
int study_entry(const std::uint8_t* data, std::size_t size);

/// A composition file (`[vehicle] composition_file`) through read_composition.
int composition_entry(const std::uint8_t* data, std::size_t size);

/// A CSV through one of the CSV readers, chosen by the first byte (mod 3):
/// 0 `railvib analyze` (analysis::read_time_series, every non-time column of
/// the header), 1 `railvib freefield --forces` (io::read_ground_forces),
/// 2 a measured irregularity profile (irregularity::measured_profile). The
/// rest of the bytes is the file.
int csv_entry(const std::uint8_t* data, std::size_t size);

/// An .npz (`--format npz`) through io::read_table, the reader behind
/// `analyze FILE.npz`, `freefield --forces FILE.npz` and railvib.read_series:
/// libzip's side (the archive, inflate, the CRC) and railvib's .npy parser.
int npz_entry(const std::uint8_t* data, std::size_t size);

/// A campaign file (`railvib study FILE [--set key=value]...`) through
/// campaign::read_plan: the file, its [[configuration]] tables, [sweep] and
/// the override parser behind --set. Leading lines `--set key=value` are the
/// command line's overrides; the rest is the file, written next to the
/// studies of examples/ (a folder per example, linked), so that `file =
/// "A.toml"` and `file = "../thalys-mevergnies/A.toml"` name real studies.
/// The file must be named by the error, or the override (`--set key`).
int campaign_entry(const std::uint8_t* data, std::size_t size);

/// The selector byte of csv_entry for each reader.
enum class CsvReader : std::uint8_t { analyze = 0, ground_forces = 1, profile = 2 };

}  // namespace railvib::fuzz
