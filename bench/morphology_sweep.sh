#!/usr/bin/env bash
# The liquid's morphology against liquid content at one state (examples/scenes/wet-quick.json:
# PS beads, P* = 1, I = 0.05, N = 500), for docs/morphology.md: for each liquid content a run with
# output.morphology, its steady-window merged liquid fraction, bridges per grain and class
# frequencies (Markdown table). Then what the analysis costs: the eps = 0.03 scene with and
# without output.morphology, ROUNDS interleaved pairs, wall time of the sheared run.
#   bench/morphology_sweep.sh BUILD_DIR [CONTENTS] [ROUNDS]
set -euo pipefail
build=${1:?build dir}
contents=${2:-0.005 0.01 0.015 0.02 0.03 0.05 0.075}
rounds=${3:-3}
root=$(cd "$(dirname "$0")/.." && pwd)
meniscus="$build/clients/meniscus/meniscus"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# scene EPS MORPHOLOGY OUT.json: wet-quick at liquid content EPS, with output.morphology or not.
scene() {
  python3 - "$root/examples/scenes/wet-quick.json" "$1" "$2" "$3" <<'PY'
import json, sys
scene = json.load(open(sys.argv[1]))
scene["effects"]["capillary"]["liquid_content"] = float(sys.argv[2])
scene["name"] = f"wet-quick at liquid content {sys.argv[2]}"
if sys.argv[3] == "on":
    scene["output"] = {"morphology": True}
json.dump(scene, open(sys.argv[4], "w"), indent=1)
PY
}

run() {  # run SCENE OUT: meniscus run, one thread
  "$meniscus" run "$1" --out "$2" --threads 1 > /dev/null 2> "$2.log" || { cat "$2.log" >&2; exit 1; }
}

echo "| liquid content | bridges per grain | merged liquid fraction | bridge | open_trimer | trimer | open_tetramer | tetramer | pentamer | larger | samples |"
echo "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
for eps in $contents; do
  scene "$eps" on "$work/s.json"
  run "$work/s.json" "$work/out-$eps"
  python3 - "$work/out-$eps/summary.json" "$eps" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))["morphology"]
f = {c["name"]: c["frequency"] for c in m["classes"]}
cells = [sys.argv[2], f'{m["bridges_per_grain"]:.3f}', f'{m.get("merged_liquid_fraction", 0):.4f}']
cells += [f'{f.get(n, 0):.4f}' for n in
          ("bridge", "open_trimer", "trimer", "open_tetramer", "tetramer", "pentamer", "larger")]
cells.append(f'{m["samples"]:.0f}')
print("| " + " | ".join(cells) + " |")
PY
done

echo
echo "| round | sheared wall s without | with output.morphology | ratio |"
echo "| ---: | ---: | ---: | ---: |"
scene 0.03 off "$work/off.json"
scene 0.03 on "$work/on.json"
for ((r = 1; r <= rounds; r++)); do
  run "$work/off.json" "$work/off-$r"
  run "$work/on.json" "$work/on-$r"
  python3 - "$work/off-$r/summary.json" "$work/on-$r/summary.json" "$r" <<'PY'
import json, sys
off, on = (json.load(open(p)) for p in sys.argv[1:3])
sheared = lambda s: s["wall_s"] - s["prep_wall_s"]
print(f"| {sys.argv[3]} | {sheared(off):.2f} | {sheared(on):.2f} | {sheared(on) / sheared(off):.3f} |")
PY
done
