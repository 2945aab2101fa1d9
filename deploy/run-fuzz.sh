#!/usr/bin/env bash
# The long fuzz run (docs/fuzzing.md): builds build-fuzz, then runs every target of
# build-fuzz/fuzz-targets.tsv for RUNS executions (default 1000000) from its seeds and the
# inputs earlier runs found, each bounded by MAX_SECONDS (default 7200), one after the other.
# Prints a Markdown table (executions, time, exec/s, coverage, corpus, crashes) and keeps each log in
# build-fuzz/fuzz-logs/. Fails when a target crashes or stops short of RUNS.
#   RUNS=1000000 MAX_SECONDS=7200 bash deploy/run-fuzz.sh [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${RUNS:-1000000}
max_seconds=${MAX_SECONDS:-7200}
bash deploy/build-fuzz.sh
logs=build-fuzz/fuzz-logs
mkdir -p "$logs"

stat_of() {  # stat_of LOG NAME: a number of libFuzzer's -print_final_stats
  sed -n "s/^stat::$2: *\([0-9.]*\)$/\1/p" "$1" | tail -1
}
status_of() {  # status_of LOG FIELD: a field of libFuzzer's last status line ("cov: 1234")
  grep -E '^#[0-9]+' "$1" | tail -1 | sed -n "s/.* $2: \([^ ]*\).*/\1/p"
}

failed=0
echo "| target | executions | seconds | exec/s | coverage | corpus (inputs/size) | peak RSS MB | result |"
echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |"
while IFS=$'\t' read -r name executable corpus seeds environment options; do
  if (($# > 0)) && [[ " $* " != *" $name "* ]]; then continue; fi
  log=$logs/$name.log
  start=$(date +%s)
  # shellcheck disable=SC2086  # the environment and the options are word lists
  if env $environment "$executable" -runs="$runs" -max_total_time="$max_seconds" $options \
    "$corpus" "$seeds" >"$log" 2>&1; then
    result=ok
  else
    result="CRASH (see $log)"
    failed=1
  fi
  seconds=$(($(date +%s) - start))
  executions=$(stat_of "$log" number_of_executed_units)
  if [[ $result == ok && ${executions:-0} -lt $runs ]]; then
    result="stopped at $max_seconds s, short of $runs"
    failed=1
  fi
  echo "| $name | ${executions:-?} | $seconds | $(stat_of "$log" average_exec_per_sec) |" \
    "$(status_of "$log" cov) | $(status_of "$log" corp) | $(stat_of "$log" peak_rss_mb) |" \
    "$result |"
done <build-fuzz/fuzz-targets.tsv
exit "$failed"
