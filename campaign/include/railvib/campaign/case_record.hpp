#pragma once
// One case's result as bytes (docs/mpi.md): what a rank sends to rank 0 and
// what the case's completion marker keeps on disk, so that `--resume` and
// rank 0 see exactly the numbers the run computed, bit for bit (doubles are
// stored as their bytes, never printed and parsed).
//
//   <case folder>/case.done   "railvib-case 1\n", the case's parameter hash
//                             (16 hex digits) and "\n", then the record
//
// It is written last, into a temporary file renamed into place, so a case
// whose marker exists with the right hash has all its files complete.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <railvib/campaign/run.hpp>

namespace railvib::campaign {

/// The record of a case; `series` = false leaves out the time series (the
/// report draws them for the cases it shows only, see report.hpp).
[[nodiscard]] std::string encode_case(const CaseResult& c, bool series);
/// Throws NumericalError on a record that is not one.
[[nodiscard]] CaseResult decode_case(const std::string& bytes);

/// A hash of everything the case's numbers depend on: its study as TOML
/// (overrides and sweep values applied), its sample, its folder and the
/// free-field options. FNV-1a, 64 bits: stable across builds and machines.
[[nodiscard]] std::uint64_t case_hash(const Plan& plan, std::size_t i, const propagation::FreeFieldOptions& free_field);

inline constexpr const char* kCaseMarker = "case.done";

/// Writes `dir`/case.done atomically (temporary file, then rename).
void write_case_marker(const std::filesystem::path& dir, std::uint64_t hash, const std::string& record);
/// The record of a complete case: its marker exists and carries `hash`.
[[nodiscard]] std::optional<std::string> read_case_marker(const std::filesystem::path& dir, std::uint64_t hash);

}  // namespace railvib::campaign
