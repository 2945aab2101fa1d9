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
mkdir -p docs
"$bin" --benchmark_format=csv > "$csv" 2> /tmp/bench_engine.err || { cat /tmp/bench_engine.err; exit 1; }

table() {  # $1: name filter (regex)
  awk -F, -v filter="$1" '
    NR == 1 { for (i = 1; i <= NF; ++i) { h = $i; gsub(/"/, "", h); col[h] = i }; next }
    $1 ~ filter && $1 !~ /_(mean|median|stddev|cv)"?$/ {
      name = $1; gsub(/"/, "", name); label = $(col["label"]); gsub(/"/, "", label)
      printf "| %s | %s | %.3g | %.2f | %.2f |\n", name, label, $(col["particle_steps_per_s"]),
             $(col["pairs_per_particle"]) + 0, $(col["contacts_per_particle"]) + 0
    }' "$csv"
}

lammps_line="LAMMPS not installed here (apt-get install lammps), no side-by-side run."
if command -v lmp >/dev/null; then
  lammps_line=$(bash bench/run_lammps.sh 4000 0.615 5000 | head -1)
  meniscus_4000=$(awk -F, 'NR==1 { for (i=1;i<=NF;++i) { h=$i; gsub(/"/,"",h); col[h]=i }; next }
    $1 ~ /dry\/N:4000\/threads:1\// { print $(col["particle_steps_per_s"]) }' "$csv")
  lammps_rate=$(echo "$lammps_line" | sed -E 's/.*: ([0-9.e+]+) particle-steps\/s/\1/')
  ratio=$(awk -v a="$meniscus_4000" -v b="$lammps_rate" 'BEGIN { printf "%.2f", a / b }')
  lammps_line="$lammps_line; Meniscus / LAMMPS at N = 4000, one thread: **$ratio**"
fi

{
  echo "# Benchmarks"
  echo
  echo "Written by \`bench/run_benchmarks.sh\` on $(date -u +%Y-%m-%d) on $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(free -g | awk '/Mem:/ {print $2}') GiB, $(. /etc/os-release; echo "$PRETTY_NAME")."
  echo "Build: Release, -O3 -march=native, g++ $(g++ -dumpversion). Engine version $(git describe --always --dirty 2>/dev/null || echo unknown)."
  echo
  echo "Scene (bench/sheared_box.hpp, the same in bench/lammps/sheared_box.in): dense dry sheared box"
  echo "at constant volume, phi = 0.615, 50 1/s, Hertz-Mindlin, E = 1.14e8 Pa, nu = 0.35, mu = 0.09,"
  echo "e = 0.5, d uniform in 0.45-0.55 mm, dt = 1e-6 s, skin 0.1 d. Figure of merit: particle-steps"
  echo "per second of wall time (N x steps / s). Pairs and contacts are per particle (half list)."
  echo
  echo "## Size and threads"
  echo
  echo "| benchmark | label | particle-steps/s | pairs/particle | contacts x2/particle |"
  echo "| --- | --- | --- | --- | --- |"
  table '^"?dry/'
  echo
  echo "## Side by side with LAMMPS"
  echo
  echo "$lammps_line"
  echo
  echo "## Cost of the effects (N = 4000, one thread, same state)"
  echo
  echo "| benchmark | label | particle-steps/s | pairs/particle | contacts x2/particle |"
  echo "| --- | --- | --- | --- | --- |"
  table '^"?effects/'
  echo
  echo "## A dry scene pays nothing for the effects"
  echo
  echo "The dry state through the full build's selection table against the contact-law-alone"
  echo "instantiation constructed directly (same binary, three repetitions each):"
  echo
  echo "| benchmark | label | particle-steps/s | pairs/particle | contacts x2/particle |"
  echo "| --- | --- | --- | --- | --- |"
  table '^"?selection/'
} > docs/benchmarks.md
echo "wrote docs/benchmarks.md"
