#!/usr/bin/env bash
# The accuracy study of docs/accuracy.md for one state: one `meniscus study accuracy` per knob
# around the same base scene (so that each knob's reference is its own most accurate value, with
# the others at the base), the base run shared between them. CPU heavy: see docs/accuracy.md.
# Usage: bench/accuracy_study.sh BUILD_DIR SCENE OUT_DIR "PARTICLES" "STRAINS" "FRACTIONS" "STIFFNESS"
#   e.g. bench/accuracy_study.sh build examples/scenes/study-dry-i0.01.json docs/accuracy/dry \
#          1000,2000,4000 3,10 0.02,0.1,0.2 1e3,1e5,real
set -euo pipefail
build=${1:?build dir}; scene=${2:?scene}; out=${3:?output dir}
particles=${4:-1000,2000,4000}; strains=${5:-3,10}; fractions=${6:-0.02,0.1,0.2}
stiffness=${7:-1e3,1e5,real}
meniscus="$build/clients/meniscus/meniscus"
mkdir -p "$out"
run_knob() {  # $1 folder, $2 FIELD=values
  local dir="$out/$1"
  mkdir -p "$dir/runs"
  # The base configuration is the same in every knob's study: run it once, reuse it after.
  if [[ -d "$out/base-run" && ! -d "$dir/runs/base" ]]; then cp -r "$out/base-run" "$dir/runs/base"; fi
  "$meniscus" study accuracy --scene "$scene" --vary "$2" --out "$dir" --threads 1
  [[ -d "$out/base-run" ]] || cp -r "$dir/runs/base" "$out/base-run"
}
run_knob particles "grains.count=$particles"
run_knob strain "run.strain=$strains"
run_knob timestep "run.timestep_fraction=$fractions"
run_knob stiffness "material.stiffness_level=$stiffness"
echo "study of $scene written to $out"
