#!/usr/bin/env bash
# Writes the seed corpus tests/fuzz/corpus/<target>/ from the examples and the test data (small
# files, a few kB, so that libFuzzer's mutations stay quick, that reach every reader's main
# paths) and the JSON dictionaries tests/fuzz/dict/{scene,accuracy_model}.dict from the .proto
# field names. The committed files are this script's output; rerun it after changing a source
# (needs iconv, awk, jq and protoc). Inputs the fuzzers find are not seeds: they stay in
# build-fuzz/, except crash inputs, which are added by hand under corpus/<target>/crash-*.
set -euo pipefail
cd "$(dirname "$0")"
root=../..
data=$root/tests/data/rheometer
corpus=corpus
targets=(rheocompass rheoplus rspace trios auto_detect generic_csv scene accuracy_model bus_framing
  request_handler)
for target in "${targets[@]}"; do
  mkdir -p "$corpus/$target"
  find "$corpus/$target" -type f ! -name 'crash-*' -delete  # crash inputs stay
done

utf8_of() { iconv -f UTF-16 -t UTF-8 "$1"; }
utf16le() { printf '\xff\xfe'; iconv -f UTF-8 -t UTF-16LE; }

# RheoCompass text cut to the first `intervals` intervals of `rows` data rows each, with the
# announced point count made to match (CRLF kept).
cut_rheocompass() {
  awk -v rows="$1" -v intervals="$2" '
    function flush() { if (open) { printf "%s\t%d\r\n%s", label, kept, held; open = 0 } }
    past { next }  # read to the end: an early exit would break the pipe that feeds it
    { sub(/\r$/, "") }
    /^Interval and data points:/ {
      flush(); if (++seen > intervals) { past = 1; next }
      split($0, cells, "\t"); label = cells[1] "\t" cells[2]
      open = 1; header = 0; kept = 0; held = ""; next
    }
    open && header < 3 { held = held $0 "\r\n"; header++; next }
    open && /^\t/ { if (kept < rows) { held = held $0 "\r\n"; kept++ } next }
    { flush(); printf "%s\r\n", $0 }
    END { flush() }'
}

# The same log in French: labels, columns and decimal comma (acquisition.md).
in_french() {
  sed -e 's/^Project:/Projet:/' -e 's/^Result:/Résultat:/' \
    -e 's/^Interval and data points:/Intervalle et points de données:/' \
    -e 's/^Interval data:/Interval données:/' -e 's/Torque/Couple/' \
    -e 's/Normal Force/Force Normale/' -e 's/Status/Etat/' -e 's/(invalid)/(invalide)/' \
    -e '/^\t/s/\([0-9]\)\.\([0-9]\)/\1,\2/g'
}

utf8_of "$data/annular-ps500-eps0.03.csv" | cut_rheocompass 5 2 >/tmp/annular.$$
utf16le </tmp/annular.$$ >"$corpus/rheocompass/annular-utf16.csv"
cp /tmp/annular.$$ "$corpus/rheocompass/annular-utf8.csv"
in_french </tmp/annular.$$ | utf16le >"$corpus/rheocompass/annular-fr-utf16.csv"
for name in viscosity-curve stress-relaxation; do
  utf8_of "$data/antonpaar_rheocompass_en_${name}_utf16.csv" | cut_rheocompass 6 1 | utf16le \
    >"$corpus/rheocompass/$name-utf16.csv"
done

# Rheoplus: the first two data series, nine points each (the thousands separators start at 8).
awk '
  /^Data Series Information/ { if (++series > 2) exit }
  /^Number of Data Points:/ { sub(/[0-9]+$/, "9") }
  /^Meas\. Pts\./ { table = 1; units = 0; kept = 0; print; next }
  table && !units { units = 1; print; next }
  table && /^[0-9]/ { if (kept++ < 9) print; next }
  { table = 0; print }' "$data/antonpaar_rheoplus_mcr302_amplitude-sweep.txt" \
  >"$corpus/rheoplus/amplitude-sweep.txt"

# rSpace tables from the annular log's first two intervals (torque in N m): ';' with decimal
# comma and steps told by their action name, ',' with decimal point and one action name.
write_rspace() {
  awk -v separator="$1" -v decimal="$2" -v same="$3" '
    BEGIN { OFS = separator
      print "Action Name", "Time (sequence)(s)", "Time (action)(s)", "Gap(mm)", "Torque(N m)",
            "Normal force(N)", "Rotational speed(rpm)", "Angular displacement(rad)\r" }
    function number(v) { if (decimal == ",") gsub(/\./, ",", v); return v }
    { sub(/\r$/, "") }
    /^Interval and data points:/ { step++; start = ""; next }
    /^\t[0-9]/ {
      split($0, c, "\t")
      if (start == "") start = c[3]
      print (same ? "Shear rate table" : "Step " step), number(c[3]),
        number(sprintf("%.6g", c[3] - start)), number(c[6]), number(sprintf("%.6g", c[4] / 1000)),
        number(c[5]), number(c[7]), number(c[8]) "\r"
    }' /tmp/annular.$$
}
printf '\xef\xbb\xbf' >"$corpus/rspace/steps-semicolon-comma.csv"
write_rspace ";" "," 0 >>"$corpus/rspace/steps-semicolon-comma.csv"
write_rspace "," "." 1 >"$corpus/rspace/one-action-comma-point.csv"
rm /tmp/annular.$$

# TRIOS: key/value header, a section, two steps (tests/unit/acquisition/formats_test.cpp).
printf '%s\n' "Filename,run.tri" "Instrument name,DHR-3" "Operator,Ana" "rundate,2026-03-12" \
  "Geometry name,Annular" "[Geometry Parameters]" "Gap 1000 µm" "[step]" "Flow sweep - 1" \
  "Stress,Shear rate,Viscosity,Step time,Temperature,Torque,Normal force,Gap,Velocity" \
  "Pa,1/s,Pa.s,min,°C,µN.m,N,µm,rad/s" "1.5,10,0.15,0.5,25,120,2.9,1000,0.05" \
  "2.5,20,0.125,1.0,25.1,200,2.95,1001,0.05" "" "[step]" "Flow sweep - 2" "Stress,Torque" \
  "Pa,µN.m" "3,240" >"$corpus/trios/two-steps.csv"
tr ',' '\t' <"$corpus/trios/two-steps.csv" >"$corpus/trios/two-steps-tab.txt"

# Auto-detection sees every format.
cp "$corpus"/{rheocompass,rheoplus,rspace,trios}/* "$corpus/auto_detect/"

# Generic CSV: a column mapping, "%%", then the file (column_mapping.hpp).
{
  printf '%s\n' "# lab logger export" "separator = ;" "decimal = ," "header_line = 1" \
    "units_line = 2" "block_column = Step" "time = t" "torque = M" "normal_force = #4" \
    "gap = h" "rotation_speed = n [1/min]" "%%"
  printf '%s\r\n' "Step;t;M;F;h;n;phi" ";s;mN·m;N;mm;;rad" "1;0,5;4,24057;2,94622;9,678907;0,5;0,026" \
    "1;1;8,03505;2,95613;9,691928;0,5;0,052" "2;1,5;11,4383;2,95936;9,708295;1;0,078" \
    "2;2;13,9257;2,95954;9,724226;1;0,105"
} >"$corpus/generic_csv/mapped-semicolon.csv"
printf '%s\n' "time_s,torque_mNm,normal_force_N,gap_mm,speed_rpm" "0.5,4.24,2.95,9.68,0.5" \
  "1.0,8.04,2.96,9.69,0.5" >"$corpus/generic_csv/labels-only.csv"

# Scenes and accuracy models.
cp "$root"/examples/scenes/*.json "$root"/tests/data/scenes/*.json "$corpus/scene/"
cp "$root/docs/accuracy/dry/particles/model.json" "$corpus/accuracy_model/dry-particles.json"
cp "$root/docs/accuracy/wet/stiffness/model.json" "$corpus/accuracy_model/wet-stiffness.json"

# Requests, written in protobuf's text format and encoded by protoc. JSON files of the examples
# become text format through jq (the JSON names are the .proto field names).
text_of() {
  jq -r 'def text: to_entries | map(
           if (.value | type) == "object" then "\(.key) { \(.value | text) }"
           elif (.value | type) == "array" then
             (.key as $key | .value | map("\($key): \(tojson)") | join(" "))
           else "\(.key): \(.value | tojson)" end) | join(" ");
         text' "$1"
}
encode() {
  protoc --encode=meniscus.v1.Request -I "$root/proto" -I /usr/include \
    "$root/proto/meniscus/v1/bus.proto"
}
request() {  # request NAME BODY: corpus/request_handler/NAME, under its own request id
  printf 'request_id: "seed-%s" client: "fuzz@seed" %s\n' "$1" "$2" | encode \
    >"$corpus/request_handler/$1"
}
tiny="$(text_of "$root/tests/integration/daemon/data/tiny-dry.json")"
wet="$(text_of "$root/examples/scenes/wet-quick.json")"
targeted="$(text_of "$root/examples/scenes/dry-accuracy.json")"
cell="$(text_of "$root/examples/cells/navier-annular.json")"
sample="$(text_of "$root/examples/samples/ps500-silicone-eps0.03.json")"
model="$(text_of "$root/docs/accuracy/dry/particles/model.json")"
request ping "ping {}"
request submit-tiny "submit_job { scene { $tiny } priority: 2 tags: \"seed\" }"
request submit-wet "submit_job { scene { $wet } name: \"wet\" }"
request submit-targeted "submit_job { scene { $targeted } }"
request get-job "get_job { job_id: 1 include_scene: true }"
request list-jobs "list_jobs { states: JOB_STATE_QUEUED tag: \"seed\" limit: 10 }"
request cancel-job "cancel_job { job_id: 1 }"
request get-result "get_result { job_id: 1 include_series: true max_points: 10 }"
request open-run "open_run { cell { $cell } sample { $sample } file: \"annular.csv\"
  format: \"rheocompass\" encoding: \"utf16le\" name: \"seed run\" }"
samples=""
for seq in 1 2 3 4 5 6; do
  samples+=" samples { seq: $seq block: 0 source_line: $((10 + seq)) time_s: $seq
    torque_nm: 0.0$((40 + seq)) normal_force_n: 2.95 gap_m: 0.00968 rotation_rad_s: 0.0524
    deflection_angle_rad: 0.0$((2 * seq)) temperature_k: 298.15 status: \"Dy_auto\"
    original: $seq original: 4$seq }"
done
request append-samples "append_samples { run_id: 1 blocks { index: 0 name: \"Interval 1\"
  source_line: 7 columns { label: \"Torque\" unit: \"mN·m\" channel: \"torque\"
  si_unit: \"N m\" } } $samples }"
request finish-run "finish_run { run_id: 1 total_samples: 6 }"
request abort-run "finish_run { run_id: 1 abort: true message: \"bad file\" }"
request list-runs "list_runs { limit: 5 }"
request get-run-series "get_run_series { run_id: 1 max_points: 3 }"
request get-run-steady "get_run_steady { run_id: 1 }"
request list-comparisons "list_comparisons { run_id: 1 limit: 5 }"
request list-steady-states "list_steady_states { source: \"experiment\"
  min_inertial_number: 0.001 max_reduced_pressure: 10 liquid_content: 0.03 material: \"PS\" }"
request put-model "put_accuracy_model { model { $model } name: \"seed model\"
  origin: \"docs/accuracy\" fitted_on: \"study-dry-i0.01.json\" }"
request list-models "list_accuracy_models { limit: 3 }"
request quote-targeted "quote_scene { scene { $targeted } }"
grid_value() { printf 'fields { key: "%s" value { number_value: %s } }' "$1" "$2"; }
request submit-campaign "submit_campaign { name: \"seed campaign\" priority: 1
  cells { grid { $(grid_value inertial_number 0.05) } scene { $tiny } }
  cells { grid { $(grid_value inertial_number 0.05) } scene { $tiny } }
  campaign_json: \"{}\" }"
request get-campaign "get_campaign { campaign_id: 1 }"
request list-campaigns "list_campaigns { limit: 2 }"
request cancel-campaign "cancel_campaign { campaign_id: 1 }"

# Bus frames (fuzz_bus_framing.cpp): a count byte, then length-prefixed frames, the last taking
# the rest. A DEALER's request, a REQ's (empty delimiter), a reply and an event as a SUB sees it.
frames() {  # frames NAME COUNT FRAME...: all but the last FRAME are files of at most 255 bytes
  local name=$1 count=$2
  shift 2
  {
    printf "\\x$(printf %02x "$count")"
    while (($# > 1)); do
      printf "\\x$(printf %02x "$(stat -c %s "$1")")"
      cat "$1"
      shift
    done
    cat "$1"
  } >"$corpus/bus_framing/$name"
}
printf 'client-7' >/tmp/routing.$$
: >/tmp/empty.$$
printf 'job/1/done' >/tmp/topic.$$
frames dealer-ping 2 /tmp/routing.$$ "$corpus/request_handler/ping"
frames dealer-submit 2 /tmp/routing.$$ "$corpus/request_handler/submit-tiny"
frames req-get-job 3 /tmp/routing.$$ /tmp/empty.$$ "$corpus/request_handler/get-job"
frames truncated-ping 2 /tmp/routing.$$ <(head -c 5 "$corpus/request_handler/ping")
frames event-done 2 /tmp/topic.$$ "$corpus/request_handler/cancel-job"
rm /tmp/routing.$$ /tmp/empty.$$ /tmp/topic.$$

# JSON dictionaries: every field name of the messages as a key, and JSON's own tokens.
json_dictionary() {  # json_dictionary PROTO...: the dictionary on stdout
  printf '%s\n' '# libFuzzer dictionary, written by make-corpus.sh from the .proto field names.'
  printf '%s\n' '"{"' '"}"' '"["' '"]"' '","' '":"' '"true"' '"false"' '"null"' '"\\u0000"' \
    '"1e308"' '"-0"' '"4294967296"' '"18446744073709551616"' '"\"NaN\""' \
    '"\"Infinity\""' '"\"-Infinity\""' \
    '"\"maugis\""' '"\"willett\""'
  sed -n 's/^ *\(optional \|repeated \)\?[A-Za-z0-9_.]\+ \([a-z_0-9]\+\) = [0-9]\+;.*/\2/p' "$@" |
    sort -u | sed 's/.*/"\\"&\\":"/'
}
json_dictionary "$root/proto/meniscus/v1/scene.proto" >dict/scene.dict
json_dictionary "$root/proto/meniscus/v1/accuracy.proto" >dict/accuracy_model.dict
