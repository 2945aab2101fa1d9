#!/usr/bin/env bash
# Runs the engine benchmarks (and LAMMPS on the same scene when it is installed) and writes
# docs/benchmarks.md with the machine and the date. Run on an otherwise idle machine.
# Usage: bench/run_benchmarks.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bin="$build/bench/bench_engine"
[[ -x $bin ]] || { echo "no $bin: build first (bash deploy/build.sh)"; exit 1; }
csv=docs/bench_engine.csv  # the raw numbers, kept beside the tables
# The warmed-up boxes are kept for the run (bench/sheared_box.cpp): the LAMMPS rounds reuse them.
export MENISCUS_BENCH_CACHE=${MENISCUS_BENCH_CACHE:-$(mktemp -d)}
mkdir -p docs
# Three repetitions in random interleaving: a shared or virtual machine drifts, the median of
# interleaved repetitions is what one can compare.
"$bin" --benchmark_format=csv --benchmark_repetitions=3 --benchmark_enable_random_interleaving=true \
  > "$csv" 2> /tmp/bench_engine.err || { cat /tmp/bench_engine.err; exit 1; }

# value, rate, ratio: the CSV helpers (bench/csv_values.sh).
. bench/csv_values.sh

table() {  # $1: name filter (regex); one row per benchmark: median and spread of 3 repetitions
  awk -F, -v filter="$1" '
    NR == 1 { for (i = 1; i <= NF; ++i) { h = $i; gsub(/"/, "", h); col[h] = i }; next }
    $1 ~ filter && $1 ~ /_cv"?$/ {
      name = $1; gsub(/"/, "", name); sub(/_cv$/, "", name); cv[name] = $(col["particle_steps_per_s"])
    }
    $1 ~ filter && $1 ~ /_median"?$/ {
      name = $1; gsub(/"/, "", name); sub(/_median$/, "", name); label = $(col["label"]); gsub(/"/, "", label)
      order[++n] = name; lab[name] = label; med[name] = $(col["particle_steps_per_s"])
      pairs[name] = $(col["pairs_per_particle"]); contacts[name] = $(col["contacts_per_particle"])
    }
    END {
      for (k = 1; k <= n; ++k) {
        name = order[k]; short = name; sub(/\/min_time.*$/, "", short)
        printf "| %s | %s | %.3g | %.1f %% | %.2f | %.2f |\n", short, lab[name], med[name],
               100 * cv[name], pairs[name] + 0, contacts[name] + 0
      }
    }' "$csv"
}
header="| benchmark | label | particle-steps/s (median of 3) | spread (cv) | pairs/particle | contacts x2/particle |
| --- | --- | --- | --- | --- | --- |"

lammps_line="LAMMPS not installed here (apt-get install lammps), no side-by-side run."
if command -v lmp >/dev/null; then
  # Alternate LAMMPS and Meniscus (N = 4000, one thread) five times: the VM drifts by 10-25 %
  # over minutes, so each pair of runs shares its moment and the ratio of their medians compares
  # the codes, not the moments.
  lammps_rates=(); lammps_contacts=(); meniscus_rates=()
  for _ in 1 2 3 4 5; do
    bash bench/run_lammps.sh 4000 0.615 5000 > "$csv.lammps" 2>/dev/null
    lammps_rates+=("$(value "$csv.lammps" particle_steps_per_s '^4000$')")
    lammps_contacts+=("$(value "$csv.lammps" contacts_per_particle '^4000$')")
    "$bin" --benchmark_filter='^dry/N:4000/threads:1/' --benchmark_format=csv > "$csv.one" 2>/dev/null
    meniscus_rates+=("$(printf '%.4g' "$(rate 'dry/N:4000/threads:1/' "$csv.one" '.')")")
  done
  rm -f "$csv.one" "$csv.lammps"
  lammps_rate=$(median "${lammps_rates[@]}")
  meniscus_4000=$(median "${meniscus_rates[@]}")
  paired=$(for k in 0 1 2 3 4; do ratio "${meniscus_rates[$k]}" "${lammps_rates[$k]}"; echo; done | tr '\n' ' ')
  lammps_line="LAMMPS ($(lammps_version)), N = 4000, same constant-volume scene, one thread, 5000 steps, five runs alternating with five of Meniscus (bench_engine dry/N:4000/threads:1): LAMMPS ${lammps_rates[*]} particle-steps/s (median $lammps_rate; contacts x2 per particle ${lammps_contacts[*]}), Meniscus ${meniscus_rates[*]} (median $meniscus_4000; contacts x2 per particle $(table '^"?dry/N:4000/threads:1/' | awk -F'|' '{gsub(/ /, "", $7); print $7}')). Ratios of each pair: $paired. Both sheared to a strain of 1 before the timed steps. **Meniscus / LAMMPS = $(ratio "$meniscus_4000" "$lammps_rate")** (ratio of the medians; target 2)."
fi

speedups=""
for n in 1000 4000 16000 64000; do
  speedups+="N = $n: $(ratio "$(rate "dry/N:$n/threads:2/")" "$(rate "dry/N:$n/threads:1/")"); "
done
# Two threads over one in interleaved bursts (bench/thread_pairs.cpp): the one-thread engine, two
# independent copies of it at once (the ceiling of that moment) and the two-thread engine take
# turns, so each round compares one moment of the VM. Raw rounds in docs/thread_pairs.csv.
pairs_bin="$build/bench/thread_pairs"
paired_speedups="bench/thread_pairs was not built."
if [[ -x $pairs_bin ]]; then
  paired_speedups=""
  : > docs/thread_pairs.csv
  rounds_csv=$(mktemp)
  for n in 1000 4000 16000 64000; do
    "$pairs_bin" "$n" 20 0.2 > "$rounds_csv"
    if [[ $n == 1000 ]]; then head -1 "$rounds_csv" | sed 's/^/N,/' >> docs/thread_pairs.csv; fi
    grep -E '^[0-9]' "$rounds_csv" | sed "s/^/$n,/" >> docs/thread_pairs.csv
    quartiles() { echo "$(value "$rounds_csv" "$1" '^q25$')-$(value "$rounds_csv" "$1" '^q75$')"; }
    paired_speedups+="N = $n: **$(value "$rounds_csv" speedup '^median$') (quartiles $(quartiles speedup))**, "
    paired_speedups+="ceiling $(value "$rounds_csv" ceiling '^median$') ($(quartiles ceiling)); "
  done
  rm -f "$rounds_csv"
fi
# Flatness in interleaved bursts (bench/size_rounds.cpp): the four sizes take turns on one pinned
# CPU, so each round compares one moment. Raw rounds in docs/size_rounds.csv.
rounds_bin="$build/bench/size_rounds"
paired_flat="bench/size_rounds was not built."
sizes_csv=$(mktemp)
if [[ -x $rounds_bin ]]; then
  size_rounds=16 size_cpu=0
  "$rounds_bin" "$size_rounds" 0.2 "$size_cpu" > "$sizes_csv"
  grep -E '^(round|[0-9])' "$sizes_csv" > docs/size_rounds.csv
  median_costs=()
  for n in 1000 4000 16000 64000; do median_costs+=("$(value "$sizes_csv" "cost_ns_$n" '^median$')"); done
  printf -v paired_flat 'one thread on CPU %s, %s rounds: cost per particle-step (medians) %s, %s, %s and %s ns at N = 1000, 4000, 16000 and 64000; farthest size from the mean, median of the rounds %s %% (of the medians %s %%)' \
    "$size_cpu" "$size_rounds" "${median_costs[@]}" "$(value "$sizes_csv" farthest_pct '^median$')" "$(value "$sizes_csv" farthest_pct '^of_medians$')"
fi
# What the four barriers of a team step leave of the ideal two-thread speedup, for the one-thread
# costs just measured (bench/barrier_floor.cpp).
floor_bin="$build/bench/barrier_floor"
barrier_line="bench/barrier_floor was not built."
if [[ -x $floor_bin && -x $rounds_bin ]]; then
  floor_csv=$(mktemp)
  "$floor_bin" "${median_costs[@]}" > "$floor_csv"
  printf -v barrier_line 'one barrier of a two-thread team: %s us (median of %s rounds, %s-%s); ' \
    "$(value "$floor_csv" barrier_us .)" "$(value "$floor_csv" barrier_rounds .)" \
    "$(value "$floor_csv" barrier_lowest_us .)" "$(value "$floor_csv" barrier_highest_us .)"
  for n in 1000 4000 16000 64000; do
    printf -v bound 'N = %s: %sx; ' "$n" "$(value "$floor_csv" max_speedup "^$n\$")"
    barrier_line+=$bound
  done
  rm -f "$floor_csv"
fi
rm -f "$sizes_csv"
one_thread=$(for n in 1000 4000 16000 64000; do rate "dry/N:$n/threads:1/"; done)
# Flatness: each size's cost per particle-step against the mean cost of the four sizes.
flat=$(printf '%s\n' $one_thread | awk '{ cost[NR] = 1 / $1; sum += cost[NR] }
  END { mean = sum / NR; for (k = 1; k <= NR; ++k) { dev = 100 * (cost[k] / mean - 1); if (dev < 0) dev = -dev; if (dev > worst) worst = dev }
        printf "%.1f", worst }')
spread=$(printf '%s\n' $one_thread | sort -g | awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%.1f", 100 * (hi / lo - 1) }')
dry=$(rate 'effects/effects:0/')
selection=$(ratio "$(rate 'selection/direct:0/')" "$(rate 'selection/direct:1/')")

{
  echo "# Benchmarks"
  echo
  echo "Written by \`bench/run_benchmarks.sh\` on $(date -u +%Y-%m-%d) on $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(free -g | awk '/Mem:/ {print $2}') GiB, $(. /etc/os-release; echo "$PRETTY_NAME")."
  echo "Build: Release, -O3 -march=native, g++ $(g++ -dumpversion). Engine version $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet HEAD -- core bench 2>/dev/null || echo ", with uncommitted changes in core/ or bench/")."
  echo
  echo "Scene (bench/sheared_box.hpp, the same in bench/lammps/sheared_box.in): dense dry sheared box"
  echo "at constant volume, phi = 0.615, 50 1/s, Hertz-Mindlin, E = 1.14e8 Pa, nu = 0.35, mu = 0.09,"
  echo "e = 0.5, d uniform in 0.45-0.55 mm, dt = 1e-6 s, skin 0.1 d. Figure of merit: particle-steps"
  echo "per second of wall time (N x steps / s). Pairs and contacts are per particle (half list)."
  echo
  echo "## Size and threads"
  echo
  echo "$header"
  table '^"?dry/'
  echo
  echo "- Two threads over one (target >= 1.8), median of 20 rounds of 0.2 s bursts (bench/thread_pairs;"
  echo "  the ceiling is what two independent one-thread copies gave together in the same rounds):"
  echo "  $paired_speedups"
  echo "- The same from the table's medians (runs minutes apart, not paired): $speedups"
  echo "- The floor that synchronisation alone sets (bench/barrier_floor: a team step waits at four"
  echo "  barriers, so two threads take at least t1 / 2 + 4 barriers, with t1 the one-thread step at"
  echo "  the costs of bench/size_rounds below): $barrier_line"
  echo "- One-thread cost per particle-step from N = 1000 to 64000 (target flat within +-15 %), in 16"
  echo "  rounds of 0.2 s bursts of each size (bench/size_rounds, rounds in docs/size_rounds.csv):"
  echo "  $paired_flat."
  echo "- The same from the table's medians (runs minutes apart, not paired): the farthest size lies"
  echo "  $flat % from the four sizes' mean cost (fastest and slowest differ by $spread %)."
  echo
  echo "## Side by side with LAMMPS"
  echo
  echo "$lammps_line"
  echo "Reproduce: \`bash bench/run_lammps.sh 4000 0.615 5000\` (needs \`apt-get install lammps\`)."
  echo
  echo "## Cost of the effects (N = 4000, one thread, same prepared state)"
  echo
  echo "$header"
  table '^"?effects/'
  echo
  echo "Relative to dry ($dry particle-steps/s): capillary $(ratio "$dry" "$(rate 'effects/effects:1/')")x the cost,"
  echo "capillary + viscous_bridge $(ratio "$dry" "$(rate 'effects/effects:2/')")x, rolling_resistance $(ratio "$dry" "$(rate 'effects/effects:3/')")x."
  echo "The capillary rows also carry the longer neighbour range (D0): more pairs per particle."
  echo
  echo "## A dry scene pays nothing for the effects"
  echo
  echo "The dry state through the full build's selection table (make_engine, every effect compiled"
  echo "in) against the contact-law-alone instantiation constructed directly, same binary, three"
  echo "interleaved repetitions each:"
  echo
  echo "$header"
  table '^"?selection/'
  echo
  echo "Full build / contact law alone: **$selection** (target: within 3 %, i.e. >= 0.97)."
  echo
  cat bench/benchmarks-reading.md
  echo
  if [[ -f docs/benchmarks-portable.md ]]; then cat docs/benchmarks-portable.md; echo; fi
  if [[ -f docs/benchmarks-ingest.md ]]; then cat docs/benchmarks-ingest.md; fi
} > docs/benchmarks.md
echo "wrote docs/benchmarks.md"
