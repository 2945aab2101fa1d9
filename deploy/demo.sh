#!/usr/bin/env bash
# The README's main command: installs what is needed, builds, and runs the demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
bash deploy/build.sh
out=demo-out
mkdir -p "$out"
echo "== meniscus run examples/scenes/dry-quick.json (500 dry polystyrene beads, I = 0.05) =="
./build/clients/meniscus/meniscus run examples/scenes/dry-quick.json --out "$out/dry-quick" --threads 2
echo "== results in $out/dry-quick/summary.json and $out/dry-quick/timeseries.csv =="
