#pragma once
// summary.json of `dctsync sweep`: counts, the seed, timing and percentiles of every metric.

#include <cstddef>

#include "reports/html/csv_table.hpp"
#include "sim/config/fields.hpp"

namespace dctsync::reports {

/// Timing of the invocation that finished the sweep (the only fields that depend on the machine).
struct SweepTiming {
  double wall_s = 0.0;
  std::size_t cases_run = 0;  // cases this invocation ran (a resumed run: the rest only)
};

/// Returns summary.json for `results` (results.csv as read back) run with `config` (the resolved
/// configuration as JSON): cases, completed (every row "ok"), failed, rows, failed_rows,
/// status_counts, seed, wall_s, cases_per_s, and per metric column its count, min, p05, mean,
/// p50, p95 and max over the non-empty cells (percentiles interpolated linearly between ranks).
config::Json SweepSummaryJson(const html::CsvTable& results, const config::Json& config, const SweepTiming& timing);

/// Returns the metric columns of results.csv: those between `status` and `message`.
std::vector<std::size_t> MetricColumns(const html::CsvTable& results);

/// Returns the swept columns of results.csv: those between `scenario` (or `case`) and `status`.
std::vector<std::size_t> AxisColumns(const html::CsvTable& results);

}  // namespace dctsync::reports
