#include "reports/reproduction/reproduction_report.hpp"

#include <algorithm>
#include <sstream>

#include "reports/html/html_page.hpp"
#include "reports/io/envelope.hpp"
#include "reports/reproduction/delay_compensation_report.hpp"
#include "reports/io/markdown.hpp"

namespace dctsync::reports {

config::Json ReproductionJson(const std::vector<sim::ReproductionRow>& rows, const config::Config& config) {
  config::Json out = Envelope(config);
  config::Json list = config::Json::array();
  for (const auto& r : rows)
    list.push_back({{"id", r.id},
                    {"quantity", r.quantity},
                    {"unit", r.unit},
                    {"thesis", r.thesis ? config::Json(*r.thesis) : config::Json(r.thesis_text)},
                    {"ours", OrNull(r.ours)},
                    {"tolerance", r.tolerance},
                    {"pass", r.pass},
                    {"measured", r.measured}});
  out["rows"] = list;
  out["all_pass"] = std::all_of(rows.begin(), rows.end(), [](const auto& r) { return r.pass; });
  return out;
}

namespace {

std::vector<std::string> RowCells(const sim::ReproductionRow& r) {
  return {r.id, r.quantity + (r.unit.empty() ? "" : " [" + r.unit + "]"),
          r.thesis ? FormatSignificant(*r.thesis, 4) : r.thesis_text, r.ours ? FormatSignificant(*r.ours, 4) : "—",
          r.tolerance, r.pass ? "pass" : "FAIL", r.measured};
}

const std::vector<std::string> kRowHeader = {"id", "quantity", "thesis", "ours", "tolerance", "result", "measured"};

}  // namespace

std::string ReproductionHtml(const std::vector<sim::ReproductionRow>& rows, const std::vector<sim::FeedbackStudy>& studies) {
  const auto passed = std::count_if(rows.begin(), rows.end(), [](const auto& r) { return r.pass; });
  html::HtmlPage page("dctsync reproduce — the thesis' results, row by row");
  page.Subtitle("dctsync " DCTSYNC_VERSION " · " + std::to_string(passed) + " of " + std::to_string(rows.size()) +
                " rows pass");
  page.Heading("Rows (docs/reference.md)");
  std::vector<std::vector<html::Cell>> table;
  for (const auto& r : rows) {
    std::vector<html::Cell> cells;
    for (auto& text : RowCells(r)) cells.emplace_back(std::move(text));
    table.push_back(std::move(cells));
  }
  page.Table(kRowHeader, table);
  AddDelayCompensationSection(page, studies, 2);
  return page.Render();
}

std::string ReproductionMarkdown(const std::vector<sim::ReproductionRow>& rows) {
  const auto passed = std::count_if(rows.begin(), rows.end(), [](const auto& r) { return r.pass; });
  std::ostringstream md;
  md << "# dctsync reproduce — the thesis' results, row by row\n\n"
     << passed << " of " << rows.size() << " rows pass. Row ids are those of docs/reference.md; qualitative rows are "
     << "decided by the measured numbers shown.\n\n";
  MarkdownTable table(kRowHeader);
  for (const auto& r : rows) {
    std::vector<std::string> cells = RowCells(r);
    if (!r.pass) cells[5] = "**FAIL**";
    table.Row(cells);
  }
  md << table.Render();
  return md.str();
}

}  // namespace dctsync::reports
