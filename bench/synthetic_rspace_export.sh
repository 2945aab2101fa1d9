#!/usr/bin/env bash
# Writes a synthetic rSpace export of POINTS points in 10 steps to FILE (the stream of the ingest
# benchmarks: bench/ingest_rate.sh, bench/bus_load.sh).
# Usage: bench/synthetic_rspace_export.sh POINTS FILE
set -euo pipefail
awk -v n="${1:?points}" 'BEGIN {
  print "Action Name;Time (action)(s);Torque(mN m);Normal force(N);Gap(mm);Angular velocity(rad/s);Angular displacement(rad)";
  per = int(n / 10); angle = 0;
  for (i = 0; i < n; i++) {
    step = int(i / per) + 1; t = (i % per) * 0.1; w = 0.05 * step; angle += w * 0.1;
    printf "Step %d;%.2f;%.5f;%.4f;%.5f;%.4f;%.6f\n", step, t, 30 + 0.5 * sin(i), 2.96 + 0.01 * cos(i), 9.8 + 0.001 * sin(i / 7), w, angle;
  }
}' > "${2:?file}"
