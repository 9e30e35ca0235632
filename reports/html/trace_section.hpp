#pragma once
// Plots of a simulation trace.csv against time, one plot per physical quantity.

#include "reports/html/csv_table.hpp"
#include "reports/html/html_page.hpp"

namespace dctsync::reports::html {

/// Adds plots vs t_s of every column of `trace`, grouped by unit suffix (positions in mm,
/// velocities, pressures in bar, forces, speeds and slips, torques; unitless columns such as
/// the state each on their own, text values as categories); throws config::InputError naming
/// `file` when there is no numeric t_s column.
void AddTraceSection(HtmlPage& page, const CsvTable& trace, const std::string& file);

}  // namespace dctsync::reports::html
