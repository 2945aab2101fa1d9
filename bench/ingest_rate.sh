#!/usr/bin/env bash
# Acquisition ingest rate into meniscusd (durable: every point committed, synchronous=FULL, before
# it is acknowledged). Writes a synthetic rSpace export of N points in 10 steps, then REPEATS
# times: starts a daemon on a fresh temporary database, times `meniscus acquire` (BATCH samples
# a request, IN_FLIGHT requests before their Ack), counts the stored rows and the CPU seconds of
# both processes, and prints a Markdown section for docs/benchmarks-ingest.md.
# Usage: bench/ingest_rate.sh BUILD_DIR [POINTS] [BATCH] [IN_FLIGHT] [REPEATS]
set -euo pipefail
build=${1:?build dir}
points=${2:-200000}
batch=${3:-5000}
in_flight=${4:-3}
repeats=${5:-3}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
daemon_pid=
trap '[[ -n "$daemon_pid" ]] && kill "$daemon_pid" 2>/dev/null; rm -rf "$work"' EXIT

bash "$root/bench/synthetic_rspace_export.sh" "$points" "$work/log.csv"

ticks=$(getconf CLK_TCK)
# utime + stime of a live process, in seconds.
cpu_seconds() {
  awk -v t="$ticks" '{ printf "%.2f", ($14 + $15) / t }' "/proc/$1/stat"
}

rows=()
rates=()
for ((r = 1; r <= repeats; r++)); do
  rm -f "$work"/m.db* "$work/outbox"
  port=$(( (RANDOM % 20000) + 30000 ))
  # --calibrate off: a fresh database would start the cost benchmark beside the ingest it measures.
  "$build/services/meniscusd/meniscusd" --db "$work/m.db" --api "tcp://127.0.0.1:$port" \
    --events "tcp://127.0.0.1:$((port + 1))" --workers 1 --log-level warn --calibrate off \
    2> "$work/daemon.log" &
  daemon_pid=$!
  sleep 1
  load=$(cut -d' ' -f1 /proc/loadavg)
  start=$(date +%s.%N)
  /usr/bin/time -f "%U %S" -o "$work/client.time" \
    "$build/clients/meniscus/meniscus" acquire "$work/log.csv" \
    --cell "$root/examples/cells/navier-annular.json" \
    --sample "$root/examples/samples/ps500-silicone-eps0.03.json" --api "tcp://127.0.0.1:$port" \
    --outbox "$work/outbox" --batch "$batch" --in-flight "$in_flight" > /dev/null
  end=$(date +%s.%N)
  daemon_cpu=$(cpu_seconds "$daemon_pid")
  kill "$daemon_pid"
  wait "$daemon_pid" || true
  daemon_pid=
  client_cpu=$(awk '{ printf "%.2f", $1 + $2 }' "$work/client.time")
  stored=$(sqlite3 "$work/m.db" "SELECT COUNT(*) FROM raw_samples")
  seconds=$(echo "$end - $start" | bc -l)
  rate=$(printf %.0f "$(echo "$stored / $seconds" | bc -l)")
  rates+=("$rate")
  rows+=("| $points | $batch | $in_flight | $(printf %.2f "$seconds") | $stored | $client_cpu | $daemon_cpu | $load | $rate |")
done
median=$(printf '%s\n' "${rates[@]}" | sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')

cat <<MD
## Acquisition ingest

\`bench/ingest_rate.sh\`: \`meniscus acquire\` of a synthetic rSpace export into \`meniscusd\` on
loopback; every point parsed, derived (Eq. 3-8), committed to SQLite (WAL, synchronous=FULL) in
raw and derived tables, and acknowledged before the client forgets it (outbox on disk).
Includes parsing the file and the steady-state analysis of its 10 steps. CPU columns: user +
system seconds of each process; load: the 1-minute load average when the run started.

| points | batch | in flight | wall s | stored | client CPU s | daemon CPU s | load | points/s (durable) |
| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |
$(printf '%s\n' "${rows[@]}")

Median of $repeats: **$median points/s**. Machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores; $(uname -sr); $(date -u '+%Y-%m-%d %H:%M UTC').
MD
