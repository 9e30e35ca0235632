#!/usr/bin/env bash
# Times the discrete-loop analysis of dctsync (BM_Discretize + BM_AnalyzeLoopDiscretePid, Google
# Benchmark CPU-time medians) against the same analysis in NumPy/SciPy in one process
# (bench/python/scipy_loop_analysis.py on bench/python/bench_loop.json, the same plant and PID),
# after checking that both give the same k_max and margins. The target is >= 100x.
# Usage: bench/compare_scipy.sh [BUILD_DIR]   (default build/release; needs python3-scipy, see scripts/setup.sh)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build/release}"
bench="$build/bench/bench_design_bench"
[[ -x "$bench" ]] || { echo "compare_scipy: $bench not built (cmake --build $build --target bench_design_bench)" >&2; exit 2; }
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT

"$build/apps/dctsync" design --config "$root/bench/python/bench_loop.json" --out "$tmp/design" >/dev/null 2>&1
"$bench" --benchmark_filter='^BM_(Discretize|AnalyzeLoopDiscretePid)$' --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_format=json >"$tmp/bench.json"
steps=$(/usr/bin/python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["loops"]["PID"]["step_response"]["y"]))' "$tmp/design/design.json")
/usr/bin/python3 "$root/bench/python/scipy_loop_analysis.py" "$root/bench/python/bench_loop.json" 20 "$steps" >"$tmp/scipy.json"

/usr/bin/python3 - "$tmp" <<'PY'
import json, sys
tmp = sys.argv[1]
ours = json.load(open(f"{tmp}/design/design.json"))["loops"]["PID"]
scipy = json.load(open(f"{tmp}/scipy.json"))
unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
median = {b["run_name"]: b["cpu_time"] * unit[b["time_unit"]]
          for b in json.load(open(f"{tmp}/bench.json"))["benchmarks"] if b.get("aggregate_name") == "median"}
for ours_value, theirs, name in ((ours["k_max"], scipy["k_max"], "k_max"),
                                 (ours["margins"]["gain_margin_dB"], scipy["gain_margin_dB"], "gain_margin_dB"),
                                 (ours["margins"]["phase_margin_deg"], scipy["phase_margin_deg"], "phase_margin_deg")):
    if abs(ours_value - theirs) > 1e-8 * abs(theirs):
        sys.exit(f"compare_scipy: {name} differs: dctsync {ours_value!r}, scipy {theirs!r}")
dctsync_s = median["BM_Discretize"] + median["BM_AnalyzeLoopDiscretePid"]
print("| analysis of one discrete PID loop (ZOH with delay, k_max, margins, Ms/Mt, 2000-point responses, step) | median |")
print("|---|---|")
print(f"| dctsync: BM_Discretize + BM_AnalyzeLoopDiscretePid (CPU) | {dctsync_s * 1e3:.3f} ms |")
print(f"| NumPy/SciPy, same analysis, one process (wall, {scipy['repetitions']} runs) | {scipy['median_s'] * 1e3:.1f} ms |")
print(f"| ratio | {scipy['median_s'] / dctsync_s:.0f}x (target: >= 100x) |")
print(f"k_max {ours['k_max']:.10g} N/m, GM {ours['margins']['gain_margin_dB']:.10g} dB, PM {ours['margins']['phase_margin_deg']:.10g} deg (both agree to 1e-8)")
PY
