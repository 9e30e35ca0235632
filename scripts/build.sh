#!/usr/bin/env bash
# Configures and builds dctsync: scripts/build.sh [release|asan|mpi] (default release; mpi: the
# OpenMPI executable only, for `mpirun -np K dctsync sweep`).
set -euo pipefail
cd "$(dirname "$0")/.."
flavour=${1:-release}
case "$flavour" in
  release) flags=(-DCMAKE_BUILD_TYPE=Release) ;;
  asan)    flags=(-DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=-O1" -DDCTSYNC_SANITIZE=ON -DDCTSYNC_BUILD_BENCH=OFF) ;;
  mpi)     flags=(-DCMAKE_BUILD_TYPE=Release -DDCTSYNC_WITH_MPI=ON -DDCTSYNC_BUILD_TESTS=OFF -DDCTSYNC_BUILD_BENCH=OFF) ;;
  *) echo "build.sh: unknown flavour '$flavour' (release|asan|mpi)" >&2; exit 2 ;;
esac
# The Python module and its tests use Debian's interpreter (setup.sh installs NumPy and pytest for
# it), not whichever python3 comes first on PATH.
if [[ -x /usr/bin/python3 ]]; then
  flags+=(-DPython_EXECUTABLE=/usr/bin/python3)
fi
# ccache (installed by setup.sh) lets the flavours share the objects whose compile lines agree.
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="$PWD"
  flags+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "build/$flavour" "${flags[@]}" >/dev/null
cmake --build "build/$flavour" -j "$(nproc)"
