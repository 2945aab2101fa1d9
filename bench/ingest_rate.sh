#!/usr/bin/env bash
# Acquisition ingest rate into meniscusd (durable: every point committed, synchronous=FULL, before
# it is acknowledged). Writes a synthetic rSpace export of N points in 10 steps, starts a daemon on
# a temporary database, times `meniscus acquire`, counts the stored rows, and prints a Markdown
# section for docs/benchmarks-ingest.md.
# Usage: bench/ingest_rate.sh BUILD_DIR [POINTS] [BATCH]
set -euo pipefail
build=${1:?build dir}
points=${2:-200000}
batch=${3:-5000}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'kill "$daemon_pid" 2>/dev/null || true; rm -rf "$work"' EXIT

awk -v n="$points" 'BEGIN {
  print "Action Name;Time (action)(s);Torque(mN m);Normal force(N);Gap(mm);Angular velocity(rad/s);Angular displacement(rad)";
  per = int(n / 10); angle = 0;
  for (i = 0; i < n; i++) {
    step = int(i / per) + 1; t = (i % per) * 0.1; w = 0.05 * step; angle += w * 0.1;
    printf "Step %d;%.2f;%.5f;%.4f;%.5f;%.4f;%.6f\n", step, t, 30 + 0.5 * sin(i), 2.96 + 0.01 * cos(i), 9.8 + 0.001 * sin(i / 7), w, angle;
  }
}' > "$work/log.csv"

port=$(( (RANDOM % 20000) + 30000 ))
"$build/services/meniscusd/meniscusd" --db "$work/m.db" --api "tcp://127.0.0.1:$port" \
  --events "tcp://127.0.0.1:$((port + 1))" --workers 1 --log-level warn 2> "$work/daemon.log" &
daemon_pid=$!
sleep 1
start=$(date +%s.%N)
"$build/clients/meniscus/meniscus" acquire "$work/log.csv" --cell "$root/examples/cells/navier-annular.json" \
  --sample "$root/examples/samples/ps500-silicone-eps0.03.json" --api "tcp://127.0.0.1:$port" \
  --outbox "$work/outbox" --batch "$batch" > /dev/null
end=$(date +%s.%N)
stored=$(sqlite3 "$work/m.db" "SELECT COUNT(*) FROM raw_samples")
seconds=$(echo "$end - $start" | bc -l)
rate=$(echo "$stored / $seconds" | bc -l)
cat <<MD
## Acquisition ingest

\`bench/ingest_rate.sh\`: \`meniscus acquire\` of a synthetic rSpace export into \`meniscusd\` on
loopback; every point parsed, derived (Eq. 3-8), committed to SQLite (WAL, synchronous=FULL) in
raw and derived tables, and acknowledged before the client forgets it (outbox on disk).
Includes parsing the file and the steady-state analysis of its 10 steps.

| points | batch | wall s | stored | points/s (durable) |
| ---: | ---: | ---: | ---: | ---: |
| $points | $batch | $(printf %.2f "$seconds") | $stored | $(printf %.0f "$rate") |

Machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores; $(uname -sr); $(date -u +%Y-%m-%d).
MD
