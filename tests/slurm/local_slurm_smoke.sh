#!/usr/bin/env bash
# Starts a private Slurm with deploy/slurm-local.sh, runs one batch job that writes a file,
# waits for COMPLETED and checks the file. Exit 77 (skipped) without root or Slurm.
set -euo pipefail

slurm_local=$1
if [[ $(id -u) -ne 0 ]] || ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  echo "skipped: needs root and the slurm-wlm and munge packages (deploy/install-deps.sh)"
  exit 77
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/meniscus-slurm-smoke.XXXX")
export MENISCUS_SLURM_DIR=$work/slurm
cleanup() {
  bash "$slurm_local" stop || true
  rm -rf "$work"
}
trap cleanup EXIT

eval "$(bash "$slurm_local" start)"
bash "$slurm_local" status

job=$(sbatch --parsable --chdir="$work" --output="$work/job.out" --wrap "echo hello > $work/hello.txt")
[[ $job =~ ^[0-9]+$ ]] || { echo "sbatch --parsable gave '$job'"; exit 1; }

state=""
for _ in $(seq 150); do
  state=$(scontrol show job "$job" | grep -oP 'JobState=\K[A-Z_]+' || true)
  case $state in
    COMPLETED) break ;;
    PENDING | CONFIGURING | RUNNING | COMPLETING | "") sleep 0.2 ;;
    *) break ;;
  esac
done
if [[ $state != COMPLETED ]]; then
  echo "job $job ended as '$state', not COMPLETED"
  scontrol show job "$job" || true
  cat "$work/job.out" || true
  exit 1
fi

[[ $(cat "$work/hello.txt") == hello ]] || { echo "hello.txt holds '$(cat "$work/hello.txt")'"; exit 1; }
echo "job $job COMPLETED and wrote hello.txt"
