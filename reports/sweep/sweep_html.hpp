#pragma once
// sweep.html: the self-contained report `dctsync sweep` writes beside results.csv.

#include <string>

#include "reports/html/csv_table.hpp"
#include "sim/config/fields.hpp"

namespace dctsync::reports {

/// Returns sweep.html for `results` and its `summary` (summary.json): the counts and the
/// percentiles of every metric, then the study of reports/html/sweep_section.hpp.
std::string SweepHtml(const html::CsvTable& results, const config::Json& summary);

}  // namespace dctsync::reports
