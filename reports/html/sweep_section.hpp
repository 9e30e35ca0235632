#pragma once
// The results.csv of `dctsync sweep`: the case table and one plot per metric.

#include "reports/html/csv_table.hpp"
#include "reports/html/html_page.hpp"

namespace dctsync::reports::html {

/// Adds the case table (status coloured) and a plot of each numeric metric column against the
/// first swept column (one series per combination of the other swept columns); throws
/// config::InputError naming `file` unless the columns are case, <swept paths>, status, <metrics>.
void AddSweepSection(HtmlPage& page, const CsvTable& results, const std::string& file, int level);

}  // namespace dctsync::reports::html
