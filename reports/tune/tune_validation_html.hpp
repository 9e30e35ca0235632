#pragma once
// The held-out validation and the uncertainty set of a tune.json point as HTML sections: the
// acceptance criteria, baseline against tuned per case, the distribution of each metric, and
// figs. 5.1/5.2-style traces of `normal` and the worst case.

#include "reports/html/html_page.hpp"
#include "sim/config/fields.hpp"

namespace dctsync::reports {

/// Adds the uncertainty set table of tune.json point `point`.
void AddUncertaintySetSection(html::HtmlPage& page, const config::Json& point, int level);

/// Adds the validation sections of tune.json point `point` (its "validation" block).
void AddValidationSections(html::HtmlPage& page, const config::Json& point, int level);

}  // namespace dctsync::reports
