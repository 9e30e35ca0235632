#include "reports/html/sweep_section.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "reports/html/svg_plot.hpp"
#include "sim/config/input_error.hpp"

namespace dctsync::reports::html {
namespace {

constexpr std::size_t kMaxRows = 300;
constexpr std::size_t kMaxSeries = 10;  // more combinations of the other swept columns: one cloud

void AddTable(HtmlPage& page, const CsvTable& results, std::size_t status) {
  std::vector<std::vector<Cell>> rows;
  for (std::size_t r = 0; r < std::min(results.rows.size(), kMaxRows); ++r) {
    std::vector<Cell> row;
    for (std::size_t c = 0; c < results.header.size(); ++c) {
      const std::string& v = results.rows[r][c];
      row.emplace_back(v, c == status ? (v == "ok" ? "pass" : "fail") : (ParseNumber(v) ? "num" : ""));
    }
    rows.push_back(std::move(row));
  }
  page.Table(results.header, rows);
  if (results.rows.size() > kMaxRows)
    page.Paragraph("First " + std::to_string(kMaxRows) + " of " + std::to_string(results.rows.size()) + " cases shown.");
}

// The label of row r's values in the swept columns other than the first ("" when there are none).
std::string GroupLabel(const CsvTable& results, std::size_t r, std::size_t first_swept, std::size_t status) {
  std::string label;
  for (std::size_t c = first_swept + 1; c < status; ++c)
    label.append(label.empty() ? "" : ", ").append(results.header[c]).append(" = ").append(results.rows[r][c]);
  return label;
}

}  // namespace

void AddSweepSection(HtmlPage& page, const CsvTable& results, const std::string& file, int level) {
  const auto status = results.Column("status");
  if (results.header.empty() || results.header.front() != "case" || !status || *status < 2)
    throw config::InputError(file + ": expected the columns case, <swept config paths>, status, <metrics>");
  AddTable(page, results, *status);

  const std::size_t x_column = 1;
  if (!results.IsNumeric(x_column)) {
    page.Paragraph("No plots: the first swept column " + results.header[x_column] + " is not numeric.");
    return;
  }
  const std::vector<double> x = results.Numbers(x_column);
  std::map<std::string, std::vector<std::size_t>> groups;  // label -> rows, in x order
  std::vector<std::size_t> order(results.rows.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  for (const std::size_t r : order) groups[GroupLabel(results, r, x_column, *status)].push_back(r);
  const bool cloud = groups.size() > kMaxSeries;

  page.Heading("Metrics against " + results.header[x_column], level);
  for (std::size_t c = *status + 1; c < results.header.size(); ++c) {
    if (!results.IsNumeric(c)) continue;
    const std::vector<double> y = results.Numbers(c);
    if (std::none_of(y.begin(), y.end(), [](double v) { return std::isfinite(v); })) continue;
    Plot plot;
    plot.title = results.header[c];
    plot.x_label = results.header[x_column];
    plot.y_label = results.header[c];
    plot.height_px = 300;
    for (const auto& [label, rows] : groups) {
      Series s = Markers(cloud ? "" : label, {}, {}, MarkerShape::kCircle);
      s.line = !cloud;
      for (const std::size_t r : rows) {
        s.x.push_back(x[r]);
        s.y.push_back(y[r]);
      }
      if (cloud) s.color = PaletteColor(0);
      plot.series.push_back(std::move(s));
    }
    page.Figure(RenderSvg(plot));
  }
}

}  // namespace dctsync::reports::html
