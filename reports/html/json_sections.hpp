#pragma once
// Any JSON result document as tables: scalars as a key/value table, arrays of objects as record
// tables, nested objects under their own heading; pass/fail fields coloured.

#include "reports/html/html_page.hpp"
#include "sim/config/config.hpp"

namespace dctsync::reports::html {

/// Adds `document` (a JSON object) as tables to `page`, nested groups headed at `level`; skips
/// "config" and "dctsync_version"; throws config::InputError (naming `file`) unless it is an object.
void AddJsonSections(HtmlPage& page, const config::Json& document, const std::string& file, int level);

/// Returns the CSS class for a pass/fail-like value of `key` ("pass", "fail" or "").
std::string VerdictClass(const std::string& key, const config::Json& value);

}  // namespace dctsync::reports::html
