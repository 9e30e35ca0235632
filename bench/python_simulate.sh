#!/usr/bin/env bash
# The cost of calling the closed loop from Python: dctsync.simulate(scenario="normal", trace=False)
# (config resolution, the run, metrics.json to a dict) against BM_ClosedLoopNormalBuildAndRun (the
# C++ closed loop on a resolved config), measured back to back, alternating, `rounds` times.
# Usage: bench/python_simulate.sh [BUILD_DIR] [ROUNDS]   (target: Python <= 1.2 x C++)
set -euo pipefail
build=${1:-build/release} rounds=${2:-3}
bench="$build/bench/bench_closed_loop_bench"
[[ -x "$bench" ]] || { echo "python_simulate.sh: build $bench first (target bench_closed_loop_bench)" >&2; exit 2; }
for ((r = 1; r <= rounds; ++r)); do
  cpp_ms=$("$bench" --benchmark_filter='BM_ClosedLoopNormalBuildAndRun$' --benchmark_repetitions=5 \
             --benchmark_report_aggregates_only=true --benchmark_format=csv 2>/dev/null |
           awk -F, '/_median/ {print $3}' | head -1)  # real_time, in ms (the benchmark's unit)
  py_ms=$(PYTHONPATH="$build/python" python3 - <<'PY'
import statistics, time
import dctsync
dctsync.simulate(scenario="normal", trace=False)
medians = []
for _ in range(5):
    t = []
    for _ in range(60):
        start = time.perf_counter()
        dctsync.simulate(scenario="normal", trace=False)
        t.append(time.perf_counter() - start)
    medians.append(statistics.median(t))
print(f"{1e3 * statistics.median(medians):.4f}")
PY
)
  python3 -c "import sys; c, p = map(float, sys.argv[1:]); print(f'round {sys.argv[3]}: C++ {c:.3f} ms, Python {p:.3f} ms, ratio {p / c:.3f}')" \
    "$cpp_ms" "$py_ms" "$r"
done
