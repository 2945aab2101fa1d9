#!/usr/bin/env bash
# The native build and a build for AVX2 machines without AVX-512 (-march=x86-64-v3) side by side,
# in interleaved rounds: a VM drifts by 10-25 % over minutes, so each round compares one moment.
#  - Each round runs, in alternating order, both builds' bench_engine effects rows (dry,
#    capillary, capillary + viscous bridge, rolling resistance: N = 4000, one thread, the same
#    prepared state) and selection rows (the full build's table against the contact law alone),
#    and one LAMMPS run of the dry scene when LAMMPS is installed (bench/run_lammps.sh).
#  - Then, per build, two threads against one and against the two-copy ceiling of the same rounds
#    (bench/thread_pairs), dry, capillary and capillary + viscous bridge at N = 4000.
# Writes docs/benchmarks-portable.md (which bench/run_benchmarks.sh puts into docs/benchmarks.md)
# and the raw rows in docs/portable_rounds.csv and docs/portable_thread_pairs.csv.
# Usage: bench/portable_rounds.sh [NATIVE-BUILD=build] [AVX2-BUILD=build-v3] [ROUNDS=5]
# The AVX2 build: cmake -S . -B build-v3 -DCMAKE_BUILD_TYPE=Release -DMENISCUS_MARCH=x86-64-v3
#                 cmake --build build-v3 --target bench_engine thread_pairs
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/csv_values.sh
native=${1:-build}
avx2=${2:-build-v3}
rounds=${3:-5}
for b in "$native" "$avx2"; do
  for program in bench_engine thread_pairs; do
    [[ -x $b/bench/$program ]] || { echo "no $b/bench/$program: build it first (see the usage)"; exit 1; }
  done
done
march_of() { sed -n 's/^MENISCUS_MARCH:STRING=//p' "$1/CMakeCache.txt"; }
export MENISCUS_BENCH_CACHE=${MENISCUS_BENCH_CACHE:-$(mktemp -d)}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rows=(effects:0 effects:1 effects:2 effects:3)
names=(dry capillary capillary+viscous_bridge rolling_resistance)
has_lammps=false
command -v lmp >/dev/null && has_lammps=true

raw=docs/portable_rounds.csv
echo "round,build,march,dry,capillary,capillary_viscous,rolling,selection_full,selection_alone,lammps" > "$raw"
bench_round() {  # bench_round ROUND BUILD LAMMPS-RATE: one row of $raw
  local csv=$work/bench.csv
  "$2/bench/bench_engine" --benchmark_filter='^(effects|selection)/' --benchmark_format=csv \
    > "$csv" 2>/dev/null
  local line="$1,$2,$(march_of "$2")"
  for row in "${rows[@]}"; do line+=",$(rate "^\"?effects/$row/" "$csv" '.')"; done
  line+=",$(rate 'selection/direct:0/' "$csv"),$(rate 'selection/direct:1/' "$csv"),$3"
  echo "$line" >> "$raw"
}
for ((r = 1; r <= rounds; ++r)); do
  echo "round $r of $rounds" >&2
  lammps=nan
  if $has_lammps; then
    bash bench/run_lammps.sh 4000 0.615 5000 > "$work/lammps.csv" 2>/dev/null
    lammps=$(value "$work/lammps.csv" particle_steps_per_s '^4000$')
  fi
  if ((r % 2)); then order=("$native" "$avx2"); else order=("$avx2" "$native"); fi
  for b in "${order[@]}"; do bench_round "$r" "$b" "$lammps"; done
done

# per_round BUILD EXPR: EXPR (an awk expression of the fields of $raw) for each round of BUILD;
# med BUILD EXPR: its median over the rounds.
per_round() {
  awk -F, -v build="$1" 'NR > 1 && $2 == build { print '"$2"' }' "$raw"
}
med() { median $(per_round "$1" "$2"); }
fmt() { printf '%.3g' "$1"; }

pairs_raw=docs/portable_thread_pairs.csv
echo "build,march,effects,round,steps,one_thread,two_copies,two_threads,speedup,ceiling" > "$pairs_raw"
declare -A speedup ceiling fraction
for e in 0 1 2; do
  for b in "$native" "$avx2"; do
    echo "thread_pairs ${names[$e]} ($b)" >&2
    "$b/bench/thread_pairs" 4000 20 0.2 "$e" > "$work/pairs.csv" 2>/dev/null
    grep -E '^[0-9]' "$work/pairs.csv" | sed "s/^/$b,$(march_of "$b"),${names[$e]},/" >> "$pairs_raw"
    speedup[$b,$e]=$(value "$work/pairs.csv" speedup '^median$')
    ceiling[$b,$e]=$(value "$work/pairs.csv" ceiling '^median$')
    # Per round: the two-thread speedup as a fraction of that round's two-copy ceiling.
    fraction[$b,$e]=$(median $(awk -F, '/^[0-9]/ { print $6 / $7 }' "$work/pairs.csv"))
  done
done

{
  echo "## Native and AVX2 builds side by side"
  echo
  echo "Written by \`bench/portable_rounds.sh\` on $(date -u '+%Y-%m-%d %H:%M UTC') on $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores;"
  echo "engine version $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet HEAD -- core bench 2>/dev/null || echo ", with uncommitted changes in core/ or bench/")."
  echo "Builds: \`$native\` (-march=$(march_of "$native")) and \`$avx2\` (-march=$(march_of "$avx2"): AVX2 and FMA, no AVX-512),"
  echo "Release, g++ $(g++ -dumpversion). $rounds rounds; in each, both builds' bench_engine rows (alternating which goes"
  echo "first)$($has_lammps && echo " and one LAMMPS run") on the dense sheared box at N = 4000, one thread (the effects rows share"
  echo "the prepared state; with capillary the state is at P* ~ 1). Medians over the rounds; each ratio"
  echo "is taken within a round, then its median. Raw rows: docs/portable_rounds.csv."
  echo
  echo "| build | dry | capillary | capillary + viscous | rolling | wet / dry cost | cap + visc / dry | rolling / dry | full build / law alone | Meniscus / LAMMPS |"
  echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
  for b in "$native" "$avx2"; do
    lammps_ratio="no LAMMPS"
    if $has_lammps; then lammps_ratio="**$(fmt "$(med "$b" '$4 / $10')")**"; fi
    echo "| -march=$(march_of "$b") | $(fmt "$(med "$b" '$4')") | $(fmt "$(med "$b" '$5')") | $(fmt "$(med "$b" '$6')") | $(fmt "$(med "$b" '$7')") | **$(fmt "$(med "$b" '$4 / $5')")** | **$(fmt "$(med "$b" '$4 / $6')")** | **$(fmt "$(med "$b" '$4 / $7')")** | **$(fmt "$(med "$b" '$8 / $9')")** | $lammps_ratio |"
  done
  echo
  echo "Rates in particle-steps/s. Targets (issue 18): wet / dry <= 1.3, capillary + viscous / dry <= 1.4,"
  echo "rolling / dry <= 1.3, full build / law alone >= 0.97, Meniscus / LAMMPS >= 2.5, on both builds."
  if $has_lammps; then
    echo "LAMMPS ($(lammps_version)), same scene, one thread, 5000 steps: median $(fmt "$(med "$native" '$10')") particle-steps/s."
  fi
  echo
  echo "Two threads at N = 4000 (bench/thread_pairs, 20 rounds of 0.2 s bursts per row; the ceiling is"
  echo "what two independent one-thread copies gave together in the same rounds; target: two threads"
  echo "at least 0.9 of the ceiling). Raw rounds: docs/portable_thread_pairs.csv."
  echo
  echo "| build | law | two threads / one (median) | two-copy ceiling (median) | two threads / ceiling (median of the rounds) |"
  echo "| --- | --- | ---: | ---: | ---: |"
  for b in "$native" "$avx2"; do
    for e in 0 1 2; do
      echo "| -march=$(march_of "$b") | ${names[$e]} | ${speedup[$b,$e]} | ${ceiling[$b,$e]} | **$(fmt "${fraction[$b,$e]}")** |"
    done
  done
} > docs/benchmarks-portable.md
echo "wrote docs/benchmarks-portable.md" >&2
