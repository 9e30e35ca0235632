#pragma once
// design.html of `dctsync design`, and the same sections in `dctsync report`'s index.html.

#include <string>

#include "reports/html/html_page.hpp"
#include "sim/config/config.hpp"

namespace dctsync::reports {

/// Adds the content of design.md plus its plots (Bode of L, |S|, |T|, steps, root loci), read
/// from a design.json document, to `page` with headings at `level`; throws nlohmann's json
/// exceptions when a field is missing or of the wrong type.
void AddDesignSections(html::HtmlPage& page, const config::Json& design, int level);

/// Returns design.html: a self-contained page of AddDesignSections for a design.json document.
std::string DesignHtml(const config::Json& design);

}  // namespace dctsync::reports
