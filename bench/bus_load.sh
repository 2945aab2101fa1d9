#!/usr/bin/env bash
# meniscusd under load with CURVE on, loopback only: 100 clients (bench/bus_load.cpp) mixing
# queries and submit+cancel pairs, while `meniscus acquire` streams a synthetic rSpace
# export at full rate. Each round measures the ingest alone, then under the load, on the same
# daemon, so that the two runs are taken close together; one worker is kept busy by a long job
# in both, as on a lab server. Prints the ingest rates, their ratio, and the load's counts and
# reply latencies (JSON per round), for docs/benchmarks-security.md.
# Usage: bench/bus_load.sh BUILD_DIR [ROUNDS] [CLIENTS] [RATE_PER_CLIENT] [POINTS]
set -euo pipefail
build=${1:?build dir}
rounds=${2:-3}
clients=${3:-100}
rate=${4:-5}
points=${5:-200000}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
daemon_pid=
trap '[[ -n "$daemon_pid" ]] && kill "$daemon_pid" 2>/dev/null; rm -rf "$work"' EXIT
meniscus="$build/clients/meniscus/meniscus"

bash "$root/bench/synthetic_rspace_export.sh" "$points" "$work/log.csv"

keys="$work/keys"
for name in server admin rheometer reader submitter; do "$meniscus" keys new "$name" --out "$keys" > /dev/null; done
"$meniscus" keys allow "$keys/admin.pub" --role admin --db "$work/m.db" > /dev/null
"$meniscus" keys allow "$keys/rheometer.pub" --role acquisition --db "$work/m.db" > /dev/null
"$meniscus" keys allow "$keys/reader.pub" --role reader --db "$work/m.db" > /dev/null
"$meniscus" keys allow "$keys/submitter.pub" --role submitter --db "$work/m.db" > /dev/null

port=$(( (RANDOM % 20000) + 30000 ))
api="tcp://127.0.0.1:$port"
"$build/services/meniscusd/meniscusd" --db "$work/m.db" --api "$api" \
  --events "tcp://127.0.0.1:$((port + 1))" --workers 1 --log-level warn --calibrate off \
  --curve-secret "$keys/server.key" --max-queued-per-client 1000 2> "$work/daemon.log" &
daemon_pid=$!
sleep 1
export MENISCUS_SERVER_KEY="$keys/server.pub"
# The long job that keeps the one worker busy in both measurements.
MENISCUS_KEY="$keys/admin.key" "$meniscus" submit "$root/examples/scenes/dry-quick.json" \
  --api "$api" > /dev/null

acquire() {
  rm -f "$work/outbox"
  local start end stored_before stored_after
  stored_before=$(sqlite3 "$work/m.db" "SELECT COUNT(*) FROM raw_samples")
  start=$(date +%s.%N)
  MENISCUS_KEY="$keys/rheometer.key" "$meniscus" acquire "$work/log.csv" \
    --cell "$root/examples/cells/navier-annular.json" \
    --sample "$root/examples/samples/ps500-silicone-eps0.03.json" --api "$api" \
    --outbox "$work/outbox" > /dev/null
  end=$(date +%s.%N)
  stored_after=$(sqlite3 "$work/m.db" "SELECT COUNT(*) FROM raw_samples")
  printf %.0f "$(echo "($stored_after - $stored_before) / ($end - $start)" | bc -l)"
}

echo "| round | ingest alone: points/s | ingest under load: points/s | ratio | load: requests, lost, p50 ms, p99 ms |"
echo "| ---: | ---: | ---: | ---: | --- |"
for ((r = 1; r <= rounds; r++)); do
  alone=$(acquire)
  "$build/bench/bus_load" --api "$api" --reader-key "$keys/reader.key" \
    --submitter-key "$keys/submitter.key" --server-key "$keys/server.pub" \
    --scene "$root/tests/integration/daemon/data/tiny-dry.json" --clients "$clients" \
    --rate "$rate" --seconds 12 > "$work/load.json" &
  load_pid=$!
  sleep 2  # the clients are all connected and sending
  loaded=$(acquire)
  wait "$load_pid" || echo "round $r: the load lost requests" >&2
  ratio=$(printf %.2f "$(echo "$loaded / $alone" | bc -l)")
  summary=$(python3 -c 'import json, sys
d = json.load(open(sys.argv[1])); l = d["latency_ms"]
print("%d, %d, %.1f, %.1f" % (d["requests"], d["lost"], l["p50"], l["p99"]))' "$work/load.json")
  echo "| $r | $alone | $loaded | $ratio | $summary |"
  cp "$work/load.json" "${BUS_LOAD_JSON_DIR:-$work}/load-round-$r.json" 2>/dev/null || true
done
