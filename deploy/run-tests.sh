#!/usr/bin/env bash
# The README's test command: installs what is needed, builds, and runs the default test suite
# (labels unit, hard, integration and browser; the long `validation` label has its own command).
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
bash deploy/build.sh
ctest --test-dir build --label-exclude validation --output-on-failure -j2 --timeout 900
