#!/usr/bin/env bash
# Configures and builds the libFuzzer targets (tests/fuzz) in ./build-fuzz with clang 14, the
# sanitizers and coverage instrumentation; only the targets and the libraries they link are
# built. Extra arguments go to cmake. The short runs: ctest --test-dir build-fuzz -L fuzz.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
# -O1 and line tables only: what libFuzzer's documentation recommends, and a quicker build than
# the main one's -O3 with symbols good enough for the sanitizers' stack traces.
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DMENISCUS_FUZZ=ON -DMENISCUS_BUILD_TESTS=OFF -DMENISCUS_BUILD_BENCH=OFF "$@" >/dev/null
cmake --build build-fuzz -j"$jobs" --target fuzz_targets
