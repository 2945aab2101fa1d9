# Helpers of the benchmark scripts that read the CSV of the benchmark programs (a header line
# first). Sourced by bench/run_benchmarks.sh and bench/portable_rounds.sh.

# value CSV COLUMN ROW-REGEX...: the COLUMN (a header name) of the first row of CSV whose first
# field matches every ROW-REGEX.
value() {
  local file=$1 column=$2
  shift 2
  awk -F, -v column="$column" -v patterns="$*" '
    NR == 1 { for (i = 1; i <= NF; ++i) { h = $i; gsub(/"/, "", h); col[h] = i }; n = split(patterns, p, " "); next }
    { for (k = 1; k <= n; ++k) if ($1 !~ p[k]) next; print $(col[column]); exit }' "$file"
}
# rate NAME-REGEX [CSV] [ROW-REGEX]: the particle-steps/s of the benchmark whose name matches,
# from the row matching ROW-REGEX (default: the median of the repetitions) of CSV (default: $csv).
rate() { value "${2:-$csv}" particle_steps_per_s "$1" "${3:-_median\"?$}"; }
# ratio A B [DIGITS=2]: A / B with DIGITS decimals.
ratio() { awk -v a="$1" -v b="$2" -v d="${3:-2}" 'BEGIN { printf "%." d "f", a / b }'; }
# median X...: the median of numbers (the mean of the middle two for an even count).
median() {
  printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else printf "%.4g\n", (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
# lammps_version: the installed LAMMPS's release as its help text gives it ("29 Sep 2021 - Update 2").
lammps_version() {
  lmp -h 2>/dev/null | sed -n 's/.*Simulator - \(.*[0-9]\)[[:space:]]*$/\1/p' | head -1
}
