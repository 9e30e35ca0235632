#pragma once
// reproduction.json and reproduction.md of `dctsync reproduce` (CONTRACTS.md).

#include <string>
#include <vector>

#include "sim/analysis/reproduction.hpp"
#include "sim/config/config.hpp"

namespace dctsync::reports {

/// Returns reproduction.json: envelope, one object per row, and all_pass.
config::Json ReproductionJson(const std::vector<sim::ReproductionRow>& rows, const config::Config& config);

/// Returns reproduction.md: the rows as a table with a pass/fail count.
std::string ReproductionMarkdown(const std::vector<sim::ReproductionRow>& rows);

}  // namespace dctsync::reports
