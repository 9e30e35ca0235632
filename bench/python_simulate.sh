#!/usr/bin/env bash
# The cost of calling the closed loop from Python: dctsync.simulate(scenario="normal", trace=False)
# (config resolution, the run, metrics.json's document as Python objects) against
# BM_ClosedLoopNormalBuildAndRun (the C++ closed loop on a resolved config; the issue's target:
# Python <= 1.2 x this) and BM_SimulateEntryNormal (the same work as the Python call, in C++:
# resolution, run, metrics document), measured back to back, alternating, `rounds` times.
# Usage: bench/python_simulate.sh [BUILD_DIR] [ROUNDS] [PYTHON]
set -euo pipefail
build=${1:-build/release} rounds=${2:-3} python=${3:-/usr/bin/python3}
median_ms() {  # the median real time (ms, the benchmarks' unit) of benchmark $2 of program $1
  "$build/bench/$1" --benchmark_filter="$2\$" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_format=csv 2>/dev/null | awk -F, '/_median/ {print $3}' | head -1
}
for b in bench_closed_loop_bench bench_simulate_entry_bench; do
  [[ -x "$build/bench/$b" ]] || { echo "python_simulate.sh: build $build/bench/$b first" >&2; exit 2; }
done
for ((r = 1; r <= rounds; ++r)); do
  loop_ms=$(median_ms bench_closed_loop_bench BM_ClosedLoopNormalBuildAndRun)
  entry_ms=$(median_ms bench_simulate_entry_bench BM_SimulateEntryNormal)
  py_ms=$(PYTHONPATH="$build/python" "$python" - <<'PY'
import statistics, time
import dctsync
dctsync.simulate(scenario="normal", trace=False)
means = []  # as Google Benchmark reports: the median over 5 repetitions of a repetition's mean
for _ in range(5):
    start = time.perf_counter()
    for _ in range(200):
        dctsync.simulate(scenario="normal", trace=False)
    means.append((time.perf_counter() - start) / 200)
print(f"{1e3 * statistics.median(means):.4f}")
PY
)
  "$python" -c "import sys; l, e, p = map(float, sys.argv[1:4]); print(f'round {sys.argv[4]}: closed loop {l:.3f} ms, '
f'C++ entry {e:.3f} ms, Python {p:.3f} ms; Python / closed loop {p / l:.3f}, Python / C++ entry {p / e:.3f}')" \
    "$loop_ms" "$entry_ms" "$py_ms" "$r"
done
