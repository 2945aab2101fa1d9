#!/usr/bin/env bash
# A campaign through both executors on this machine, one after the other: the local worker pool
# and the Slurm executor on the private single-node Slurm of deploy/slurm-local.sh (as root).
# Prints, per executor, the campaign's wall time and, per job, the executor's overhead: the time
# from the job's start (taken from the queue; for Slurm, sbatch) to its stored result, minus the
# worker's own preparation and shear wall time (with Slurm this includes the wait in Slurm's queue,
# since every job is submitted at once). The Slurm path's cost per job is best read from the two
# campaign rows: (Slurm wall - local wall) x CPUs / jobs. CSV on stdout, progress on stderr.
#
#   bench/campaign_executors.sh [CAMPAIGN.json]   (default examples/campaigns/seed-fig6-quick.json)
#   BUILD=build WORKERS=2 (local workers; the Slurm node has 2 CPUs, one per job)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD:-build}
m=$build/clients/meniscus/meniscus
daemon=$build/services/meniscusd/meniscusd
campaign=${1:-examples/campaigns/seed-fig6-quick.json}
workers=${WORKERS:-2}
tmp=$(mktemp -d)
slurm_started=0
cleanup() {
  [[ -n ${daemon_pid:-} ]] && kill "$daemon_pid" 2>/dev/null && wait "$daemon_pid" 2>/dev/null
  ((slurm_started)) && deploy/slurm-local.sh stop >/dev/null 2>&1
  rm -rf "$tmp"
}
trap cleanup EXIT

free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }

# run_campaign NAME [meniscusd flags...]: prints the CSV rows of one executor.
run_campaign() {
  local name=$1
  shift
  local api_port events_port
  api_port=$(free_port)
  events_port=$(free_port)
  local api=tcp://127.0.0.1:$api_port
  # --calibrate off: the calibration benchmark would take a CPU from the campaign it measures.
  "$daemon" --db "$tmp/$name.db" --api "$api" --events "tcp://127.0.0.1:$events_port" \
    --calibrate off "$@" \
    >"$tmp/$name.log" 2>&1 &
  daemon_pid=$!
  for _ in $(seq 100); do "$m" jobs --api "$api" --timeout 0.2 >/dev/null 2>&1 && break; sleep 0.1; done
  local t0 t1 id
  t0=$(date +%s.%N)
  id=$("$m" campaign submit "$campaign" --api "$api" | tail -1)
  "$m" campaign status "$id" --wait --poll 0.5 --api "$api" >/dev/null 2>"$tmp/$name.progress" || true
  t1=$(date +%s.%N)
  "$m" campaign status "$id" --json --api "$api" >"$tmp/$name.status.json"
  kill "$daemon_pid"
  wait "$daemon_pid" 2>/dev/null || true
  daemon_pid=
  python3 - "$tmp/$name.status.json" "$name" "$t0" "$t1" <<'PY'
import json, sys
path, name, t0, t1 = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
status = json.load(open(path))
cpu = quoted = 0
for cell in status["cells"]:
    span = (int(cell["job_finished_unix_ms"]) - int(cell["job_started_unix_ms"])) / 1000
    worker = cell["worker_wall_s"]
    cpu += cell["cpu_s"]
    quoted += cell["predicted_cpu_s"]
    print(f"{name},job,{cell['job']},{span:.2f},{worker:.2f},{span - worker:.2f},"
          f"{cell['cpu_s']:.2f},{cell['predicted_cpu_s']:.2f}")
print(f"{name},campaign,{status['id']},{t1 - t0:.2f},,,{cpu:.2f},{quoted:.2f}")
PY
}

echo "executor,row,id,wall_s,worker_wall_s,overhead_s,cpu_s,quoted_cpu_s"
echo "local executor ($workers workers)..." >&2
run_campaign local --workers "$workers"
echo "Slurm executor..." >&2
eval "$(deploy/slurm-local.sh start)"
slurm_started=1
run_campaign slurm --executor slurm --spool "$tmp/spool" --slurm-cpus-per-job 1
