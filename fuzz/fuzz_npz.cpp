// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: railvib::fuzz::npz_entry (fuzz/entries.hpp, docs/fuzzing.md).
#include "entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return railvib::fuzz::npz_entry(data, size);
}
