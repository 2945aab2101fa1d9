#!/usr/bin/env bash
# The unit tests under AddressSanitizer and UndefinedBehaviorSanitizer, in ./build-asan
# (RelWithDebInfo, -fsanitize=address,undefined, any report fails the test). The build takes
# longer than the release one: from scratch, about 27 minutes on 2 cores, 2.5 of them the 276 tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMENISCUS_SANITIZE=ON >/dev/null
cmake --build build-asan -j"$jobs"
# halt_on_error: a report is a failure, not a warning. detect_leaks stays on.
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
ctest --test-dir build-asan --label-regex unit --output-on-failure -j"$jobs" --timeout 1800
