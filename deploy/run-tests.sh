#!/usr/bin/env bash
# The README's test command: installs what is needed, builds, and runs the default test suite
# (labels unit, hard, integration, slurm, python and browser; the long `validation` label has its
# own command), then a few seconds of every fuzz target (label fuzz; the long run is
# deploy/run-fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
bash deploy/build.sh
ctest --test-dir build --label-exclude validation --output-on-failure -j2 --timeout 900
bash deploy/build-fuzz.sh
ctest --test-dir build-fuzz -L fuzz --output-on-failure -j2
