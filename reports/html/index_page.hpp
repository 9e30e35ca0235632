#pragma once
// index.html of `dctsync report`: one page over whatever result files a folder holds.

#include <filesystem>
#include <string>

namespace dctsync::reports::html {

/// Returns index.html over the result files in `folder` (design.json, metrics.json, trace.csv,
/// reproduction.json, tune.json, gain_table.json, results.csv, summary.json), a section each;
/// throws config::InputError naming the file that is unreadable or malformed, or saying that
/// the folder is missing or holds no result files.
std::string IndexHtml(const std::filesystem::path& folder);

}  // namespace dctsync::reports::html
