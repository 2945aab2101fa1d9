#!/usr/bin/env bash
# Runs LAMMPS (Debian package `lammps`) on the benchmark scene, single-threaded, and prints its
# particle-steps per second as CSV (a header and one row; LAMMPS's neighbour statistics on
# stderr), so that the ratio to Meniscus can be reproduced side by side.
# Usage: bench/run_lammps.sh [N=4000] [PHI=0.615] [STEPS=5000]
set -euo pipefail
n=${1:-4000}; phi=${2:-0.615}; steps=${3:-5000}
command -v lmp >/dev/null || { echo "lammps is not installed (apt-get install lammps)"; exit 1; }
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
OMP_NUM_THREADS=1 lmp -nocite -log none -var N "$n" -var PHI "$phi" -var STEPS "$steps" \
  -in "$here/lammps/sheared_box.in" > out.txt
loop=$(grep "^Loop time" out.txt | tail -1 | awk '{print $4}')
# Mean contacts per grain over the timed run's thermo lines (the first repeats the warm-up's).
contacts=$(awk '/^Step c_z/ { block++; line = 0; next } /^Loop time/ { inside = 0 }
  block == 2 && $1 ~ /^[0-9]+$/ { if (line++ > 0) { sum += $2; count++ } }
  END { if (count) printf "%.2f", sum / count; else printf "nan" }' out.txt)
echo "n,phi,steps,loop_s,particle_steps_per_s,contacts_per_particle"
awk -v n="$n" -v phi="$phi" -v s="$steps" -v t="$loop" -v z="$contacts" \
  'BEGIN { printf "%d,%s,%d,%.3f,%.3g,%s\n", n, phi, s, t, n*s/t, z }'
grep -E "^Ave neighs/atom|^Neighbor list builds" out.txt >&2 || true
