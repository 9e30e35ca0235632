#include "reports/sweep/sweep_html.hpp"

#include "reports/html/html_page.hpp"
#include "reports/html/number_format.hpp"
#include "reports/html/sweep_section.hpp"

namespace dctsync::reports {

std::string SweepHtml(const html::CsvTable& results, const config::Json& summary) {
  html::HtmlPage page("dctsync sweep");
  const config::Json& sweep = summary.at("config").at("sweep");
  page.Subtitle("dctsync " DCTSYNC_VERSION " · mode " + sweep.at("mode").get<std::string>() + ", analysis " +
                sweep.at("analysis").get<std::string>() + " · seed " + summary.at("seed").dump() + " · " +
                summary.at("cases").dump() + " cases, " + summary.at("failed").dump() + " failed");
  page.Heading("Summary");
  // The outcome probabilities over the rows (summary.json: <event>_probability, <event>_wilson95).
  std::vector<std::vector<html::Cell>> shares;
  const config::Json& probabilities = summary.value("probabilities", config::Json::object());
  const std::string suffix = "_probability";
  for (const auto& [key, share] : probabilities.items()) {
    if (key.size() <= suffix.size() || !key.ends_with(suffix)) continue;
    const std::string event = key.substr(0, key.size() - suffix.size());
    const config::Json& interval = probabilities.at(event + "_wilson95");
    shares.push_back({event, html::Cell(html::FormatValue(share.get<double>()), "num"),
                      html::Cell("[" + html::FormatValue(interval[0].get<double>()) + ", " +
                                     html::FormatValue(interval[1].get<double>()) + "]",
                                 "num")});
  }
  if (!shares.empty()) page.Table({"outcome over the rows", "probability", "95 % Wilson interval"}, shares);
  std::vector<std::vector<html::Cell>> rows;
  for (const auto& [name, m] : summary.at("metrics").items()) {
    std::vector<html::Cell> row = {name, html::Cell(m.at("count").dump(), "num")};
    for (const char* key : {"min", "p05", "mean", "p50", "p95", "max"})
      row.emplace_back(m.contains(key) ? html::FormatValue(m.at(key).get<double>()) : "—", "num");
    rows.push_back(std::move(row));
  }
  page.Table({"metric", "count", "min", "p05", "mean", "p50", "p95", "max"}, rows);
  page.Heading("Study");
  html::AddSweepSection(page, results, "results.csv", 3, &summary);
  return page.Render();
}

}  // namespace dctsync::reports
