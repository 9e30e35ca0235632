#pragma once
// The results.csv of `dctsync sweep`: failures, tornado charts (one_at_a_time), heat maps and
// margin maps (two-axis grids), histograms, scatter against every axis, and the case table.

#include "reports/html/csv_table.hpp"
#include "reports/html/html_page.hpp"
#include "sim/config/fields.hpp"

namespace dctsync::reports::html {

/// Adds the study of `results` to `page` (`summary`: summary.json, or null when there is none —
/// then the mode is unknown and only histograms, scatter plots and the table are shown); throws
/// config::InputError naming `file` unless the columns are case, [scenario,] <swept paths>,
/// status, <metrics>[, message].
void AddSweepSection(HtmlPage& page, const CsvTable& results, const std::string& file, int level,
                     const config::Json* summary = nullptr);

}  // namespace dctsync::reports::html
