#pragma once
// reproduction.json and reproduction.md of `dctsync reproduce` (docs/formats.md).

#include <string>
#include <vector>

#include "sim/analysis/delay_compensation.hpp"
#include "sim/analysis/reproduction.hpp"
#include "sim/config/config.hpp"

namespace dctsync::reports {

/// Returns reproduction.json: envelope, one object per row, and all_pass.
config::Json ReproductionJson(const std::vector<sim::ReproductionRow>& rows, const config::Config& config);

/// Returns reproduction.md: the rows as a table with a pass/fail count.
std::string ReproductionMarkdown(const std::vector<sim::ReproductionRow>& rows);

/// Returns reproduction.html: the rows as a table and the delay-compensation section.
std::string ReproductionHtml(const std::vector<sim::ReproductionRow>& rows, const std::vector<sim::FeedbackStudy>& studies);

}  // namespace dctsync::reports
