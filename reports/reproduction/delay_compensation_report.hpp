#pragma once
// The delay-compensation section of `dctsync reproduce`: JSON, Markdown and HTML of
// the chapter-5 scenarios run with each transport feedback.

#include <string>
#include <vector>

#include "reports/html/html_page.hpp"
#include "sim/analysis/delay_compensation.hpp"
#include "sim/config/config.hpp"

namespace dctsync::reports {

/// Returns reproduction.json's "delay_compensation": per feedback its summary and every case.
config::Json DelayCompensationJson(const std::vector<sim::FeedbackStudy>& studies);

/// Returns the Markdown section: the summary per feedback and the engagements side by side.
std::string DelayCompensationMarkdown(const std::vector<sim::FeedbackStudy>& studies);

/// Adds the same section to an HTML page, with end-stop speed against engagement time.
void AddDelayCompensationSection(html::HtmlPage& page, const std::vector<sim::FeedbackStudy>& studies, int level);

}  // namespace dctsync::reports
