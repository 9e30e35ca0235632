#!/usr/bin/env bash
# Installs what is needed, builds (Release) and runs the whole test suite; then the unit tests
# once more under AddressSanitizer + UndefinedBehaviorSanitizer, without the minutes-long
# end-to-end command runs (default tune, tune and sweep commands, the design property test,
# the report command over real runs and the kill-safety test), whose code the unit tests run under the sanitizers. The OpenMPI executable is built too, so that the
# sweep test compares `mpirun -np 3 dctsync sweep` with the single-process bytes.
set -euo pipefail
cd "$(dirname "$0")/.."
DCTSYNC_WITH_MPI=1 scripts/setup.sh
scripts/build.sh release
scripts/build.sh mpi
export DCTSYNC_MPI_EXE="$PWD/build/mpi/apps/dctsync"
(cd build/release && ctest --output-on-failure -j "$(nproc)")
if [[ "${DCTSYNC_SKIP_SANITIZERS:-0}" != 1 ]]; then
  scripts/build.sh asan
  (cd build/asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j "$(nproc)" -E "${DCTSYNC_SANITIZER_EXCLUDE:-TuneAcceptance|TuneCommand|SweepCommand|DesignCommandProperty|ReportCommand|KillSafety}")
fi
