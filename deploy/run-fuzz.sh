#!/usr/bin/env bash
# The long fuzz run (docs/fuzzing.md): builds the targets at -O1 in build-fuzz-long, then runs
# every target of its fuzz-targets.tsv (or the TARGETs named) for RUNS executions (default
# 1000000) from its seeds and the inputs earlier runs found, each bounded by MAX_SECONDS (default
# 7200), JOBS at a time (default 1). Prints a Markdown table (executions, time, exec/s, coverage,
# corpus, peak memory, result) and keeps each log in build-fuzz-long/fuzz-logs/. Fails when a
# target crashes or stops short of RUNS.
#   RUNS=1000000 MAX_SECONDS=7200 JOBS=1 bash deploy/run-fuzz.sh [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${RUNS:-1000000}
max_seconds=${MAX_SECONDS:-7200}
export FUZZ_BUILD_DIR=${FUZZ_BUILD_DIR:-build-fuzz-long} FUZZ_OPTIMIZATION=${FUZZ_OPTIMIZATION:--O1}
bash deploy/build-fuzz.sh
logs=$FUZZ_BUILD_DIR/fuzz-logs
mkdir -p "$logs"

stat_of() {  # stat_of LOG NAME: a number of libFuzzer's -print_final_stats
  sed -n "s/^stat::$2: *\([0-9.]*\)$/\1/p" "$1" | tail -1
}
status_of() {  # status_of LOG FIELD: a field of libFuzzer's last status line ("cov: 1234")
  grep -E '^#[0-9]+' "$1" | tail -1 | sed -n "s/.* $2: \([^ ]*\).*/\1/p"
}

# run_target NAME EXECUTABLE CORPUS SEEDS ENVIRONMENT OPTIONS: the target's row of the table.
run_target() {
  local name=$1 executable=$2 corpus=$3 seeds=$4 environment=$5 options=$6
  local log=$logs/$name.log start result executions seconds
  start=$(date +%s)
  # shellcheck disable=SC2086  # the environment and the options are word lists
  if env $environment "$executable" -runs="$runs" -max_total_time="$max_seconds" $options \
    "$corpus" "$seeds" >"$log" 2>&1; then
    result=ok
  else
    result="FAILED (a crash, leak, timeout or out-of-memory: $log)"
  fi
  seconds=$(($(date +%s) - start))
  executions=$(stat_of "$log" number_of_executed_units)
  if [[ $result == ok && ${executions:-0} -lt $runs ]]; then
    result="FAILED (stopped at $max_seconds s, short of $runs)"
  fi
  echo "| $name | ${executions:-?} | $seconds | $(stat_of "$log" average_exec_per_sec) |" \
    "$(status_of "$log" cov) | $(status_of "$log" corp) | $(stat_of "$log" peak_rss_mb) |" \
    "$result |"
}

rows=()
while IFS=$'\t' read -r name executable corpus seeds environment options; do
  if (($# > 0)) && [[ " $* " != *" $name "* ]]; then continue; fi
  while (($(jobs -rp | wc -l) >= ${JOBS:-1})); do wait -n || true; done
  rows+=("$logs/$name.row")
  run_target "$name" "$executable" "$corpus" "$seeds" "$environment" "$options" >"${rows[-1]}" &
done <"$FUZZ_BUILD_DIR/fuzz-targets.tsv"
wait

echo "| target | executions | seconds | exec/s | coverage | corpus (inputs/size) | peak RSS MB | result |"
echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |"
cat "${rows[@]}"
! grep -q FAILED "${rows[@]}"
