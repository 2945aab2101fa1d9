#!/usr/bin/env bash
# Does a quote hold on the machine that runs the job? For each build given (e.g. the native one
# and one targeting AVX2, -DMENISCUS_MARCH=x86-64-v3), interleaved: the build's own calibration
# (`meniscus calibrate`, kept in a private cache file), then per accuracy-targeted scene the quote
# with the shipped coefficients, the quote with the calibration, and the CPU time of
# `meniscus run` (which resolves the target with the calibration). CSV on stdout.
#
#   bench/quote_vs_measured.sh BUILD_DIR [BUILD_DIR ...] -- SCENE.json [SCENE.json ...]
set -euo pipefail
cd "$(dirname "$0")/.."
builds=()
while [[ $# -gt 0 && $1 != -- ]]; do builds+=("$1"); shift; done
shift || true
scenes=("$@")
((${#builds[@]} > 0 && ${#scenes[@]} > 0)) || { echo "usage: $0 BUILD... -- SCENE..." >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

field() { python3 -c "import json,sys; print(json.load(open('$1'))['$2'])"; }

echo "build,scene,shipped_quote_cpu_s,calibrated_quote_cpu_s,measured_cpu_s,measured_over_shipped,measured_over_calibrated"
for b in "${builds[@]}"; do
  echo "calibrating $b..." >&2
  MENISCUS_CALIBRATION="$tmp/$(basename "$b").calibration.json" "$b/clients/meniscus/meniscus" calibrate >/dev/null
done
for scene in "${scenes[@]}"; do
  for b in "${builds[@]}"; do
    m=$b/clients/meniscus/meniscus
    cal="$tmp/$(basename "$b").calibration.json"
    MENISCUS_CALIBRATION="$tmp/none.json" "$m" submit "$scene" --quote --json 2>/dev/null >"$tmp/shipped.json"
    MENISCUS_CALIBRATION="$cal" "$m" submit "$scene" --quote --json 2>/dev/null >"$tmp/calibrated.json"
    echo "running $scene with $b..." >&2
    MENISCUS_CALIBRATION="$cal" "$m" run "$scene" --out "$tmp/run" --quiet >/dev/null 2>&1
    shipped=$(field "$tmp/shipped.json" predicted_cpu_s)
    calibrated=$(field "$tmp/calibrated.json" predicted_cpu_s)
    measured=$(field "$tmp/run/summary.json" cpu_s)
    python3 -c "print(f'$(basename "$b"),$(basename "$scene"),{$shipped:.3f},{$calibrated:.3f},{$measured:.3f},{$measured/$shipped:.2f},{$measured/$calibrated:.2f}')"
  done
done
