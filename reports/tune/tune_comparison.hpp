#pragma once
// `dctsync report` over a folder of tune runs (one tune.json per subfolder, e.g. the feedback
// options of scripts/delay_compensation_study.sh): one table of their held-out validation.

#include <string>
#include <utility>
#include <vector>

#include "reports/html/html_page.hpp"
#include "sim/config/config.hpp"

namespace dctsync::reports {

/// Adds a table comparing tune.json documents `runs` (label, document) headed at `level`: each
/// run's transport feedback, solver, budget and its validation, baseline → tuned; throws
/// nlohmann's json exceptions when a field is missing or of the wrong type.
void AddTuneComparison(html::HtmlPage& page, const std::vector<std::pair<std::string, config::Json>>& runs, int level);

}  // namespace dctsync::reports
