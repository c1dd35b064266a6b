# SPDX-License-Identifier: BSD-3-Clause
# railvib_fuzz_entries: the readers' fuzz entry points (entries.hpp), built
# with any compiler so that tests/fuzz replays the seeds and the kept crashing
# inputs in CI. With RAILVIB_BUILD_FUZZERS (clang only; the whole tree is then
# built with -fsanitize=fuzzer-no-link,address,undefined) also one libFuzzer
# executable per target: fuzz_study, fuzz_composition, fuzz_csv, fuzz_campaign, fuzz_npz
# (scripts/fuzz.sh builds and runs them; docs/fuzzing.md).
add_library(railvib_fuzz_entries STATIC entries.cpp)
target_include_directories(railvib_fuzz_entries PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(railvib_fuzz_entries PUBLIC railvib_all PRIVATE railvib_warnings)
# fuzz_campaign writes its campaign next to the studies of examples/.
target_compile_definitions(railvib_fuzz_entries PRIVATE RAILVIB_FUZZ_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

if(RAILVIB_BUILD_FUZZERS)
  foreach(target study composition csv campaign npz)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE railvib_fuzz_entries)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
