#!/usr/bin/env bash
# Installs the Debian packages dctsync needs (idempotent; quick when all are present).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  ccache  # the MPI build reuses the design and sim objects of the release build
  libeigen3-dev libnlopt-cxx-dev coinor-libipopt-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libbenchmark-dev
  chromium  # headless-browser checks of sweep.html and design.html (tests/reports)
  python3-scipy  # the independent SciPy analysis the design cross-check test and bench/compare_scipy.sh run
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module and its tests
  python3-matplotlib  # examples/python (headless, Agg)
)
if [[ "${DCTSYNC_WITH_MPI:-0}" == 1 ]]; then packages+=(libopenmpi-dev openmpi-bin); fi
# scripts/fuzz.sh: clang with its libFuzzer and sanitizer runtimes.
if [[ "${DCTSYNC_WITH_FUZZERS:-0}" == 1 ]]; then packages+=(clang-14 libclang-rt-14-dev); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""; [[ $(id -u) -eq 0 ]] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
