#!/usr/bin/env bash
# The README's main command: the whole twin on this machine, in a few minutes on 2 cores.
#   installs the Debian packages, builds, starts meniscusd (SQLite file demo-out/meniscus.db,
#   loopback ports), runs quick wet simulations at the example's P* and a few I (and two dry
#   ones for Eq. 11), replays the example rheometer log at high speed, prints the comparisons
#   as meniscusd publishes them, writes the report (demo-out/report/index.html), stops meniscusd.
#   Its dashboard (meniscusd --http) is live meanwhile at the address printed first.
# `deploy/demo.sh --serve`: the dashboard on the last demo's database, until Ctrl-C.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
serve=false
if [[ ${1:-} == --serve ]]; then serve=true; fi
bash deploy/install-deps.sh
# MENISCUS_BUILD_DIR: use binaries already built there instead of building ./build.
build="${MENISCUS_BUILD_DIR:-}"
if [[ -z $build ]]; then
  bash deploy/build.sh
  build="$root/build"
fi

meniscus="$build/clients/meniscus/meniscus"
meniscusd="$build/services/meniscusd/meniscusd"
sample="$root/examples/samples/ps500-silicone-eps0.03.json"
cell="$root/examples/cells/navier-annular.json"
log="$root/examples/rheometer/annular-ps500-eps0.03.csv"
out="$root/demo-out"

# --- Ports: the defaults when free, otherwise free ones.
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
api_port=5570
while ! port_free "$api_port" || ! port_free $((api_port + 1)); do api_port=$((api_port + 2)); done
api="tcp://127.0.0.1:$api_port"
events="tcp://127.0.0.1:$((api_port + 1))"
http_port=8080
while ! port_free "$http_port"; do http_port=$((http_port + 1)); done
dashboard="http://127.0.0.1:$http_port/"

if $serve; then
  if [[ ! -f $out/meniscus.db ]]; then
    echo "demo.sh --serve: no $out/meniscus.db yet; run bash deploy/demo.sh first" >&2
    exit 1
  fi
  echo "== the dashboard on $out/meniscus.db: open $dashboard (from another machine: ssh -L $http_port:127.0.0.1:$http_port THIS-HOST, then the same address); Ctrl-C stops it =="
  exec "$meniscusd" --db "$out/meniscus.db" --api "$api" --events "$events" --http "127.0.0.1:$http_port" \
    --workers 1 --calibrate off --log-level warn
fi
rm -rf "$out"
mkdir -p "$out/scenes"
cd "$out"  # meniscusd's default database is ./meniscus.db: here, demo-out/meniscus.db

# --- The experiment's state: each block's steady state, by the daemon's own code (no daemon yet).
"$meniscus" inspect "$log" --cell "$cell" --sample "$sample" --json >inspection.json
# The simulations take the P* and sigma_n of the log's last, fastest step (number 7): the example's
# stress-controlled rheometer holds the normal force, so every step has about the same.
block=7
echo "== the experiment's steady states (meniscus inspect); the simulations take block $block's P* and sigma_n =="
"$meniscus" inspect "$log" --cell "$cell" --sample "$sample"

"$meniscusd" --api "$api" --events "$events" --http "127.0.0.1:$http_port" --log-level warn \
  >meniscusd.log 2>&1 &
daemon_pid=$!
stop_daemon() {
  if kill -0 "$daemon_pid" 2>/dev/null; then
    kill -TERM "$daemon_pid"
    wait "$daemon_pid" || true
  fi
}
trap stop_daemon EXIT
for _ in $(seq 50); do
  "$meniscus" jobs --api "$api" --timeout 0.2 >/dev/null 2>&1 && break
  sleep 0.2
done
echo "== meniscusd on $api (events $events), database $out/meniscus.db; watch it live: $dashboard =="

# --- Quick simulations: the scenes meniscusd's auto-simulation would submit (preset quick: 400
# grains, strain 2.5, kappa 1e3; a minute or so each) at a few I, wet, and dry for Eq. 11.
scene() {  # name inertial_number [--dry]
  "$meniscus" scene auto --state inspection.json --block "$block" --sample "$sample" \
    --inertial-number "$2" "${@:3}" >"scenes/$1.json"
  echo "scenes/$1.json"
}
jobs=()
for i in 0.1 0.06 0.02 0.006; do
  jobs+=("$("$meniscus" submit "$(scene "wet-$i" "$i")" --api "$api" --tag demo)")
done
for i in 0.1 0.02; do
  jobs+=("$("$meniscus" submit "$(scene "dry-$i" "$i" --dry)" --api "$api" --tag demo)")
done
echo "== ${#jobs[@]} simulations submitted (wet at I = 0.1, 0.06, 0.02, 0.006; dry at I = 0.1, 0.02):"
"$meniscus" jobs --api "$api"
for job in "${jobs[@]}"; do
  "$meniscus" watch "$job" --api "$api" --events "$events" || true
done

# --- The experiment, replayed at 50x, with the comparisons printed as they are published.
echo "== replaying $(basename "$log") at 50x; live comparisons (simulation - experiment, z = delta / combined error):"
"$meniscus" compare --follow --api "$api" --events "$events" &
follow_pid=$!
sleep 0.5
"$meniscus" acquire "$log" --cell "$cell" --sample "$sample" --speed 50 --api "$api" \
  --outbox "$out/outbox" >acquire.log 2>&1
sleep 1  # the last block's comparison is published within milliseconds of its steady state
kill -TERM "$follow_pid" 2>/dev/null || true
wait "$follow_pid" 2>/dev/null || true
echo "== stored comparisons of run 1 (meniscus compare 1):"
"$meniscus" compare 1 --api "$api"
echo "== steady states of the run without a simulation near or around them are listed by: meniscus steady 1 --api $api"

echo "== report =="
"$meniscus" report --out report
stop_daemon
trap - EXIT
echo "== done: open $out/report/index.html (figures as PNG and SVG, the CSV behind each); database $out/meniscus.db =="
echo "== the dashboard (jobs, the run, the twin) on this database: bash deploy/demo.sh --serve, then open the address it prints ($dashboard when that port is free); Ctrl-C stops it =="
