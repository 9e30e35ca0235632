#pragma once
// tune.html of `dctsync tune`, and the same sections in `dctsync report`'s index.html.

#include <string>

#include "reports/html/html_page.hpp"
#include "sim/config/config.hpp"

namespace dctsync::reports {

/// Adds a tune.json document to `page`, per operating point headed at `level`: the run, the
/// aggregate metrics and constraints baseline beside tuned, the convergence, line-scan and Pareto
/// plots, and the synchronization-time bounds; throws nlohmann's json exceptions when a field is
/// missing or of the wrong type.
void AddTuneSections(html::HtmlPage& page, const config::Json& tune, int level);

/// Adds a gain_table.json document to `page`, per operating point headed at `level`: the PID,
/// manual-controller and margin tables; throws nlohmann's json exceptions for a malformed document.
void AddGainTableSections(html::HtmlPage& page, const config::Json& gain_table, int level);

/// Returns tune.html: a self-contained page of AddTuneSections and AddGainTableSections.
std::string TuneHtml(const config::Json& tune, const config::Json& gain_table);

}  // namespace dctsync::reports
