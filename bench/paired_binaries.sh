#!/usr/bin/env bash
# Two builds of `meniscus` on one scene, in interleaved rounds (alternating which goes first, so
# that each pair of runs shares the VM's moment): the sheared run's particle-steps/s of each
# (summary.json) and their ratio per round. For "this code costs nothing when the scene does not
# ask for it": build A with the code and B without it, run both on a scene that does not ask.
# Prints a CSV row per round, then the medians.
# Usage: bench/paired_binaries.sh MENISCUS-A MENISCUS-B SCENE [ROUNDS=7] [THREADS=1]
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/csv_values.sh
[[ $# -ge 3 ]] || { echo "usage: bench/paired_binaries.sh MENISCUS-A MENISCUS-B SCENE [ROUNDS=7] [THREADS=1]"; exit 2; }
a=$1 b=$2 scene=$3 rounds=${4:-7} threads=${5:-1}
for binary in "$a" "$b"; do [[ -x $binary ]] || { echo "not an executable: $binary"; exit 2; }; done
[[ -r $scene ]] || { echo "cannot read the scene $scene"; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rate_of() {  # rate_of BINARY: the sheared run's particle-steps/s
  "$1" run "$scene" --threads "$threads" --quiet --out "$work/out" > "$work/log" 2>&1 ||
    { cat "$work/log"; exit 1; }
  sed -n 's/.*"particle_steps_per_s": *\([0-9.eE+-]*\).*/\1/p' "$work/out/summary.json" | head -1
}
echo "round,a_particle_steps_per_s,b_particle_steps_per_s,a_over_b"
ratios=() rates_a=() rates_b=()
for ((r = 1; r <= rounds; ++r)); do
  if ((r % 2)); then ra=$(rate_of "$a"); rb=$(rate_of "$b"); else rb=$(rate_of "$b"); ra=$(rate_of "$a"); fi
  rates_a+=("$ra") rates_b+=("$rb") ratios+=("$(ratio "$ra" "$rb" 4)")
  echo "$r,$ra,$rb,${ratios[-1]}"
done
echo "median,$(median "${rates_a[@]}"),$(median "${rates_b[@]}"),$(median "${ratios[@]}")"
