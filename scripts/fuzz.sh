#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang, AddressSanitizer + UndefinedBehaviorSanitizer) and
# runs each for SECONDS (default 60), one after the other, from its seed corpus fuzz/corpus/NAME
# and the corpus grown by earlier runs (build/fuzz/corpus/NAME); prints per target the executions,
# the coverage (edges, features) and any crash, leak or time-out (inputs in build/fuzz/findings/NAME;
# copy one into fuzz/regressions/NAME to have ctest replay it). Exit 1 when anything was found.
#   scripts/fuzz.sh [SECONDS] [NAME...]      e.g. scripts/fuzz.sh 600 design
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(config set pressure_profile design report sweep_resume)

DCTSYNC_WITH_FUZZERS=1 scripts/setup.sh  # clang-14 and libclang-rt-14-dev

flags=(-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=-O1 -gline-tables-only" -DDCTSYNC_BUILD_FUZZERS=ON
       -DDCTSYNC_BUILD_TESTS=OFF -DDCTSYNC_BUILD_BENCH=OFF -DDCTSYNC_LTO=OFF)
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="$PWD"
  flags+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build/fuzz "${flags[@]}" >/dev/null
cmake --build build/fuzz -j "$(nproc)" --target "${targets[@]/%/_fuzzer}"

# Targets whose input is configuration text get the dictionary of every config key.
declare -A dictionary=([config]=1 [set]=1 [pressure_profile]=1 [report]=1 [sweep_resume]=1)
found=0
summary=()
for name in "${targets[@]}"; do
  corpus=build/fuzz/corpus/$name findings=build/fuzz/findings/$name log=build/fuzz/$name.log
  mkdir -p "$corpus" "$findings"
  options=(-max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$findings/")
  [[ -n "${dictionary[$name]:-}" ]] && options+=(-dict=fuzz/config.dict)
  echo "fuzz: $name for $seconds s" >&2
  status=0
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "build/fuzz/fuzz/${name}_fuzzer" "${options[@]}" "$corpus" "fuzz/corpus/$name" >"$log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  coverage=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$log" | tail -1)
  crashes=$(find "$findings" -type f | wc -l)
  ((status == 0 && crashes == 0)) || found=1
  summary+=("$(printf '%-17s %12s executions  %-22s %s' "$name" "${runs:-?}" "${coverage:-cov: ?}" \
    "$( ((status == 0 && crashes == 0)) && echo "no finding" || echo "FOUND: exit $status, $crashes input(s) in $findings, see $log")")")
done
printf '%s\n' "${summary[@]}"
exit "$found"
