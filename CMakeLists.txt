# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.25)
project(railvib VERSION 0.9.0 DESCRIPTION "Railway-induced ground vibration toolkit" LANGUAGES CXX)

option(RAILVIB_BUILD_TESTS "Build the Catch2 test suite" ON)
option(RAILVIB_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(RAILVIB_BUILD_EXAMPLES "Build the example programs" ON)
option(RAILVIB_BUILD_PYTHON "Build the Python module when pybind11, Python 3 and numpy are found (docs/python.md)" ON)
option(RAILVIB_BUILD_FUZZERS "Build the libFuzzer targets of the readers (clang only; docs/fuzzing.md)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
if(RAILVIB_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RAILVIB_BUILD_FUZZERS needs clang (libFuzzer): e.g. CXX=clang++-16; see docs/fuzzing.md")
  endif()
  # Every library the readers use is instrumented, so coverage guides the fuzzer through them.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake ${CMAKE_CURRENT_SOURCE_DIR}/plugins/cmake)

# The build tree mirrors the install tree: bin/, lib/, lib/railvib/plugins/.
# The host finds built-in plugins relative to its own library (lib/), so both work.
set(RAILVIB_PLUGIN_SUBDIR "railvib/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(RAILVIB_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/${RAILVIB_PLUGIN_SUBDIR})
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(SuiteSparse REQUIRED COMPONENTS KLU)
find_package(tomlplusplus REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)  # .npz time series (io/npz.hpp); Debian: libzip-dev
find_package(Threads REQUIRED)
find_package(OpenSSL 1.1 REQUIRED COMPONENTS Crypto)  # SHA-256 of a run's inputs (io/provenance.hpp)

add_library(railvib_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false positives inside libstdc++'s
# std::string concatenation at -O2 (GCC bug 105329).
# -Wno-missing-field-initializers: GCC before 14 warns on designated
# initializers that leave members at their defaults, the very style of the
# typed parameters (integrators::Newmark{.gamma = 0.6}; GCC bug 96868).
target_compile_options(railvib_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,14>>:-Wno-missing-field-initializers>)

include(RailvibPlugin)
include(RailvibLibrary)

add_subdirectory(plugins)   # the plugin SDK, railvib::sdk
add_subdirectory(core)      # the libraries and the `railvib` program (core/<library>/)
add_subdirectory(analysis)
add_subdirectory(foundations)
add_subdirectory(integrators)
add_custom_target(railvib_builtin_plugins)
get_property(_builtin_plugins GLOBAL PROPERTY RAILVIB_BUILTIN_PLUGIN_TARGETS)
if(_builtin_plugins)
  add_dependencies(railvib_builtin_plugins ${_builtin_plugins})
endif()
if(RAILVIB_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(RAILVIB_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(RAILVIB_BUILD_FUZZERS OR RAILVIB_BUILD_TESTS)
  add_subdirectory(fuzz)  # the entry points; the fuzzers themselves only with RAILVIB_BUILD_FUZZERS
endif()
if(RAILVIB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RAILVIB_BUILD_PYTHON)
  add_subdirectory(python)  # after enable_testing(): it registers tests/python
endif()

# CMake package: find_package(railvib) gives railvib::railvib (everything),
# the plugin SDK railvib::sdk, each library (railvib::kernel, io, host, soil, study, campaign, analysis)
# and, for code written against the former layout, railvib::core and
# railvib::propagation (interface targets over the new libraries).
include(CMakePackageConfigHelpers)
set(RAILVIB_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/railvib)
install(EXPORT railvibTargets NAMESPACE railvib:: DESTINATION ${RAILVIB_CMAKE_INSTALL_DIR})
configure_package_config_file(cmake/railvibConfig.cmake.in
  ${CMAKE_BINARY_DIR}/railvibConfig.cmake INSTALL_DESTINATION ${RAILVIB_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/railvibConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/railvibConfig.cmake ${CMAKE_BINARY_DIR}/railvibConfigVersion.cmake
  cmake/FindSuiteSparse.cmake plugins/cmake/RailvibPlugin.cmake
  DESTINATION ${RAILVIB_CMAKE_INSTALL_DIR})
