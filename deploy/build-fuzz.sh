#!/usr/bin/env bash
# Configures and builds the libFuzzer targets (tests/fuzz) with clang 14, the sanitizers and
# coverage instrumentation; only the targets and the libraries they link are built. Extra
# arguments go to cmake. The short runs: ctest --test-dir build-fuzz -L fuzz.
#   FUZZ_BUILD_DIR  the build folder (default build-fuzz)
#   FUZZ_OPTIMIZATION  (default -O0) the default suite's build: a cold build of the targets
#     costs 7.4 CPU minutes at -O0 and about twice that at -O1, which runs inputs 2-3 times as
#     fast; deploy/run-fuzz.sh, the long run, builds with -O1 in build-fuzz-long.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
dir=${FUZZ_BUILD_DIR:-build-fuzz}
# Line tables only: enough for the sanitizers' stack traces, for little build time. Without
# NDEBUG, so that a failed assert() is a finding too.
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="${FUZZ_OPTIMIZATION:--O0} -gline-tables-only" \
  -DMENISCUS_FUZZ=ON -DMENISCUS_BUILD_TESTS=OFF -DMENISCUS_BUILD_BENCH=OFF "$@" >/dev/null
cmake --build "$dir" -j"$jobs" --target fuzz_targets
