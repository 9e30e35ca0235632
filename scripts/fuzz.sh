#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang, AddressSanitizer + UndefinedBehaviorSanitizer) and
# runs each for SECONDS (default 60) or 10^6 executions, whichever comes first, one after the
# other, from its seed corpus fuzz/corpus/NAME and the corpus grown by earlier runs
# (build/fuzz/corpus/NAME); prints per target the executions, the coverage (edges, features), the
# run time, the corpus size and any crash, leak or time-out (inputs in build/fuzz/findings/NAME;
# copy one into fuzz/regressions/NAME to have ctest replay it). Exit 1 when anything was found.
#   scripts/fuzz.sh [SECONDS] [NAME...]      e.g. scripts/fuzz.sh 600 design
# The time-out of one input is wall time, 20 s, or DCTSYNC_FUZZ_TIMEOUT_S (raise it when the
# fuzzers run at a low priority on a busy machine: a starved input is not a slow one).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(config set pressure_profile design report sweep_resume calibration)

# DCTSYNC_FUZZ_PREBUILT=1 runs the targets already in build/fuzz (built before, e.g. at a higher priority).
if [[ "${DCTSYNC_FUZZ_PREBUILT:-0}" != 1 ]]; then
  DCTSYNC_WITH_FUZZERS=1 scripts/setup.sh  # clang-14 and libclang-rt-14-dev

  flags=(-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=-O1 -gline-tables-only" -DDCTSYNC_BUILD_FUZZERS=ON
         -DDCTSYNC_BUILD_TESTS=OFF -DDCTSYNC_BUILD_BENCH=OFF -DDCTSYNC_LTO=OFF)
  if command -v ccache >/dev/null; then
    export CCACHE_BASEDIR="$PWD"
    flags+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S . -B build/fuzz "${flags[@]}" >/dev/null
  cmake --build build/fuzz -j "$(nproc)" --target "${targets[@]/%/_fuzzer}"
fi

# Targets whose input is configuration text get the dictionary of every config key.
declare -A dictionary=([config]=1 [set]=1 [pressure_profile]=1 [report]=1 [sweep_resume]=1 [calibration]=1)
found=0
summary=()
for name in "${targets[@]}"; do
  corpus=build/fuzz/corpus/$name findings=build/fuzz/findings/$name log=build/fuzz/$name.log
  mkdir -p "$corpus" "$findings"
  options=(-max_total_time="$seconds" -runs=1000000 -timeout="${DCTSYNC_FUZZ_TIMEOUT_S:-20}" -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$findings/")
  [[ -n "${dictionary[$name]:-}" ]] && options+=(-dict=fuzz/config.dict)
  echo "fuzz: $name for $seconds s" >&2
  status=0 started=$SECONDS
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "build/fuzz/fuzz/${name}_fuzzer" "${options[@]}" "$corpus" "fuzz/corpus/$name" >"$log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  coverage=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$log" | tail -1 || true)
  crashes=$(find "$findings" -type f ! -name 'slow-unit-*' | wc -l)
  slow=$(find "$findings" -type f -name 'slow-unit-*' | wc -l)  # over 10 s but under the time-out: noted, not failed
  elapsed=$((SECONDS - started)) inputs=$(find "$corpus" -type f | wc -l)
  ((status == 0 && crashes == 0)) || found=1
  summary+=("$(printf '%-17s %9s executions  %-22s %5d s  %6d inputs  %s' "$name" "${runs:-?}" "${coverage:-cov: ?}" \
    "$elapsed" "$inputs" \
    "$( ((status == 0 && crashes == 0)) && echo "no finding" || echo "FOUND: exit $status, $crashes input(s) in $findings, see $log")$( ((slow)) && echo ", $slow slow unit(s) in $findings")")")
done
printf '%s\n' "${summary[@]}"
exit "$found"
