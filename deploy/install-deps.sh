#!/usr/bin/env bash
# Installs every Debian 12 package that Meniscus needs to build, test, benchmark and report.
# Idempotent: when everything is already installed it checks and says nothing more.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev
  libzmq3-dev cppzmq-dev libsodium-dev
  libprotobuf-dev protobuf-compiler
  libsqlite3-dev sqlite3
  libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev
  libbenchmark-dev
  libcli11-dev
  nlohmann-json3-dev # strict JSON of scenes (protobuf's parser accepts trailing commas); ordered JSON output
  libtiff-dev        # core/morphology: multi-page TIFF stacks of tomography volumes
  gnuplot-nox
  slurm-wlm slurm-client munge # deploy/slurm-local.sh: the local Slurm of the campaign tests
  # clients/python: the Python client, its tests, its example's plot and its venv install check
  python3 python3-venv python3-pip python3-setuptools python3-wheel python3-zmq python3-protobuf
  python3-pandas python3-pytest python3-matplotlib
  libcpp-httplib-dev # meniscusd --http: the dashboard's server
  nodejs             # npm ci of the dashboard's uPlot and of playwright-core (the build)
  chromium           # the dashboard's browser tests (headless, driven by playwright-core)
  # deploy/build-fuzz.sh: libFuzzer and the sanitizers' runtimes, clang's OpenMP, the symbolizer
  clang-14 libclang-rt-14-dev libomp-14-dev llvm-14
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# npm comes with nodejs from some sources and as a package of its own from Debian.
if ! command -v npm >/dev/null 2>&1; then missing+=(npm); fi

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
