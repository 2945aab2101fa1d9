#!/usr/bin/env bash
# The README's main command: the whole twin on this machine, in a few minutes on 2 cores.
#   installs the Debian packages, builds, starts meniscusd (SQLite file demo-out/meniscus.db,
#   loopback ports), runs quick wet simulations at the example's P* and a few I (and two dry
#   ones for Eq. 11), replays the example rheometer log at high speed, prints the comparisons
#   as meniscusd publishes them, writes the report (demo-out/report/index.html), stops meniscusd.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
bash deploy/install-deps.sh
# MENISCUS_BUILD_DIR: use binaries already built there instead of building ./build.
build="${MENISCUS_BUILD_DIR:-}"
if [[ -z $build ]]; then
  bash deploy/build.sh
  build="$root/build"
fi

meniscus="$build/clients/meniscus/meniscus"
meniscusd="$build/services/meniscusd/meniscusd"
sample="$root/examples/samples/ps500-silicone-eps0.03.json"
cell="$root/examples/cells/navier-annular.json"
log="$root/examples/rheometer/annular-ps500-eps0.03.csv"
out="$root/demo-out"
rm -rf "$out"
mkdir -p "$out/scenes"
cd "$out"  # meniscusd's default database is ./meniscus.db: here, demo-out/meniscus.db

# A number of a flat JSON file (the example files are flat enough for this).
json_number() { sed -n "s/.*\"$2\"[[:space:]]*:[[:space:]]*\([-0-9.eE+]*\).*/\1/p" "$1" | head -n 1; }

# --- The experiment's state: sigma_n from the log's normal force (Eq. 5), then P*.
diameter=$(json_number "$sample" grain_diameter_m)
density=$(json_number "$sample" grain_density_kg_m3)
spread=$(json_number "$sample" grain_diameter_std_over_mean)
friction=$(json_number "$sample" intergranular_friction)
mass=$(json_number "$sample" grain_mass_kg)
tension=$(json_number "$sample" surface_tension_n_m)
angle=$(json_number "$sample" contact_angle_deg)
eps=$(json_number "$sample" liquid_content)
r_in=$(json_number "$cell" inner_radius_m)
r_out=$(json_number "$cell" outer_radius_m)
# Mean of the export's "Normal Force" column (UTF-16 text, tab-separated, column 5).
normal_force=$(iconv -f UTF-16 -t UTF-8 "$log" | tr -d '\r' |
  awk -F'\t' '$2 ~ /^[0-9]+$/ && $5 != "" { s += $5; n++ } END { printf "%.6g", s / n }')
read -r sigma_n p_star < <(awk -v fn="$normal_force" -v m="$mass" -v ri="$r_in" -v ro="$r_out" \
  -v d="$diameter" -v g="$tension" 'BEGIN {
    pi = atan2(0, -1); s = (fn + m * 9.81 / 2) / (pi * (ro * ro - ri * ri));
    printf "%.6g %.4g\n", s, s * d * d / (pi * d * g) }')
echo "== the experiment: mean normal force ${normal_force} N -> sigma_n = ${sigma_n} Pa, P* = ${p_star} =="

# --- Ports: the defaults when free, otherwise two free ones.
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
api_port=5570
while ! port_free "$api_port" || ! port_free $((api_port + 1)); do api_port=$((api_port + 2)); done
api="tcp://127.0.0.1:$api_port"
events="tcp://127.0.0.1:$((api_port + 1))"

"$meniscusd" --api "$api" --events "$events" --log-level warn >meniscusd.log 2>&1 &
daemon_pid=$!
stop_daemon() {
  if kill -0 "$daemon_pid" 2>/dev/null; then
    kill -TERM "$daemon_pid"
    wait "$daemon_pid" || true
  fi
}
trap stop_daemon EXIT
for _ in $(seq 50); do
  "$meniscus" jobs --api "$api" --timeout 0.2 >/dev/null 2>&1 && break
  sleep 0.2
done
echo "== meniscusd on $api (events $events), database $out/meniscus.db =="

# --- Quick simulations: 400 grains, strain 2.5, kappa 1e3 (small on purpose; a minute or so).
scene() {  # name inertial_number wet|dry
  local capillary="" state
  if [[ $3 == wet ]]; then
    capillary="\"effects\": { \"capillary\": { \"surface_tension_n_m\": $tension, \"contact_angle_deg\": $angle, \"liquid_content\": $eps } },"
    state="\"inertial_number\": $2, \"reduced_pressure\": $p_star"
  else
    state="\"inertial_number\": $2, \"normal_stress_pa\": $sigma_n"
  fi
  cat >"scenes/$1.json" <<JSON
{
  "name": "demo $3 I = $2",
  "grains": { "count": 400, "diameter_m": $diameter, "polydispersity": $spread, "density_kg_m3": $density },
  "material": { "young_modulus_pa": 3.4e9, "poisson_ratio": 0.35, "friction": $friction, "restitution": 0.5, "stiffness_level": 1e3 },
  $capillary
  "shear": { $state },
  "run": { "strain": 2.5, "timestep_fraction": 0.05, "seed": 1, "sample_every_strain": 0.02 }
}
JSON
  echo "scenes/$1.json"
}
jobs=()
for i in 0.1 0.06 0.02 0.006; do
  jobs+=("$("$meniscus" submit "$(scene "wet-$i" "$i" wet)" --api "$api" --tag demo)")
done
for i in 0.1 0.02; do
  jobs+=("$("$meniscus" submit "$(scene "dry-$i" "$i" dry)" --api "$api" --tag demo)")
done
echo "== ${#jobs[@]} simulations submitted (wet at P* = $p_star, I = 0.1, 0.06, 0.02, 0.006; dry at I = 0.1, 0.02) =="
for job in "${jobs[@]}"; do
  "$meniscus" watch "$job" --api "$api" --events "$events" || true
done

# --- The experiment, replayed at 50x, with the comparisons printed as they are published.
echo "== replaying $(basename "$log") at 50x; live comparisons (simulation - experiment, z = delta / combined error):"
"$meniscus" compare --follow --api "$api" --events "$events" &
follow_pid=$!
sleep 0.5
"$meniscus" acquire "$log" --cell "$cell" --sample "$sample" --speed 50 --api "$api" \
  --outbox "$out/outbox" >acquire.log 2>&1
sleep 1  # the last block's comparison is published within milliseconds of its steady state
kill -TERM "$follow_pid" 2>/dev/null || true
wait "$follow_pid" 2>/dev/null || true
echo "== stored comparisons of run 1 (meniscus compare 1):"
"$meniscus" compare 1 --api "$api"
echo "== steady states of the run without a simulation near or around them are listed by: meniscus steady 1 --api $api"

echo "== report =="
"$meniscus" report --out report
stop_daemon
trap - EXIT
echo "== done: open $out/report/index.html (figures as PNG and SVG, the CSV behind each); database $out/meniscus.db =="
