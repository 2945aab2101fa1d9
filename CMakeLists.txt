cmake_minimum_required(VERSION 3.25)
project(meniscus VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MENISCUS_BUILD_TESTS "Build the test suites" ON)
option(MENISCUS_BUILD_BENCH "Build the benchmarks" ON)
option(MENISCUS_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(MENISCUS_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; deploy/build-fuzz.sh)" OFF)

set(MENISCUS_ENGINE_VERSION "${PROJECT_VERSION}")

# The engine is built for the machine it runs on (the pair loop gains ~20 % from AVX2 and FMA);
# set MENISCUS_MARCH to a portable level such as x86-64-v2 to build a binary for other machines.
set(MENISCUS_MARCH "native" CACHE STRING "value of -march for the whole build (empty: none)")
if(MENISCUS_MARCH)
  add_compile_options(-march=${MENISCUS_MARCH})
endif()

add_library(meniscus_warnings INTERFACE)
# -Wshadow=local is GCC's spelling; clang (the fuzz build) has no such option.
target_compile_options(meniscus_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>)
include(cmake/MeniscusTargets.cmake)
if(MENISCUS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MENISCUS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MENISCUS_FUZZ needs clang's libFuzzer: -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Every library is instrumented for coverage and checked by the sanitizers; only the fuzz
  # targets link libFuzzer's main (meniscus_add_fuzz_target). Any undefined behaviour is a crash.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(Protobuf REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
# Hashes (checkpoint checksums, reuse keys, SHA-256 of exports); already under libzmq.
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
# Strict JSON checks of scenes, and JSON output whose keys keep an order.
find_package(nlohmann_json 3 REQUIRED)
find_package(cppzmq REQUIRED)
# Multi-page TIFF stacks of segmented tomography volumes (core/morphology).
find_package(TIFF REQUIRED)
find_package(Threads REQUIRED)

# Example data shipped with the project (copied from shared/, provenance in examples/README.md).
set(MENISCUS_EXAMPLES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/examples")

add_subdirectory(proto)
add_subdirectory(core)
if(MENISCUS_FUZZ AND TARGET meniscus_dem)
  # The instrumentation keeps the engine's `omp simd` loops from vectorizing, which clang reports
  # (-Wpass-failed); the fuzz build measures no speed.
  target_compile_options(meniscus_dem PRIVATE -Wno-pass-failed)
endif()
add_subdirectory(services)
add_subdirectory(clients)

if(MENISCUS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(MENISCUS_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

if(MENISCUS_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
