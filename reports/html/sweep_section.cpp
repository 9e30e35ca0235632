#include "reports/html/sweep_section.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "reports/sweep/sweep_plots.hpp"
#include "reports/sweep/sweep_summary.hpp"
#include "sim/config/input_error.hpp"

namespace dctsync::reports::html {
namespace {

constexpr std::size_t kMaxRows = 300;
constexpr std::size_t kMaxFailures = 20;

// What the sections share: the table, its column roles and the rows of each scenario.
struct Study {
  const CsvTable& t;
  std::size_t status;
  std::optional<std::size_t> scenario;
  std::vector<std::size_t> axes, metrics;  // metrics: numeric and not constant
  std::vector<std::string> scenarios;      // in order of appearance ("" without the column)

  std::string ScenarioOf(std::size_t r) const { return scenario ? t.rows[r][*scenario] : ""; }
  std::string Suffix(const std::string& s) const { return scenarios.size() > 1 ? " (" + s + ")" : ""; }
};

bool Varies(const std::vector<double>& v) {
  std::optional<double> first;
  for (const double x : v) {
    if (!std::isfinite(x)) continue;
    if (first && x != *first) return true;
    first = x;
  }
  return false;
}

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
    page.Paragraph("First " + std::to_string(kMaxRows) + " of " + std::to_string(results.rows.size()) + " rows shown.");
}

void AddOverview(HtmlPage& page, const Study& s) {
  std::map<std::string, int> counts;
  std::vector<std::vector<Cell>> failures;
  const auto message = s.t.Column("message");
  for (std::size_t r = 0; r < s.t.rows.size(); ++r) {
    const std::string& status = s.t.rows[r][s.status];
    ++counts[status];
    if (status != "ok" && failures.size() < kMaxFailures)
      failures.push_back({s.t.rows[r][0], s.ScenarioOf(r), Cell(status, "fail"), message ? s.t.rows[r][*message] : ""});
  }
  std::string text = std::to_string(s.t.rows.size()) + " rows:";
  for (const auto& [status, n] : counts) text.append(" ").append(std::to_string(n)).append(" ").append(status).append(",");
  text.back() = '.';
  page.Paragraph(text);
  if (!failures.empty()) page.Table({"case", "scenario", "status", "message"}, failures);
  const std::size_t failed = s.t.rows.size() - static_cast<std::size_t>(counts["ok"]);
  if (failed > failures.size())
    page.Paragraph("First " + std::to_string(failures.size()) + " of " + std::to_string(failed) + " failed rows shown.");
}

// one_at_a_time: case 0 is nominal, case 1 + 2j axis j at its low end, 2 + 2j at its high end.
void AddTornadoes(HtmlPage& page, const Study& s, int level) {
  page.Heading("Tornado charts (one axis at a time)", level);
  for (const std::string& scenario : s.scenarios) {
    std::map<std::size_t, std::size_t> row_of_case;
    for (std::size_t r = 0; r < s.t.rows.size(); ++r)
      if (s.ScenarioOf(r) == scenario) row_of_case[static_cast<std::size_t>(std::stoul(s.t.rows[r][0]))] = r;
    if (!row_of_case.count(0)) continue;
    for (const std::size_t m : s.metrics) {
      const auto value = [&](std::size_t c) {
        return row_of_case.count(c) ? ParseNumber(s.t.rows[row_of_case[c]][m]).value_or(NAN) : NAN;
      };
      std::vector<TornadoBar> bars;
      for (std::size_t j = 0; j < s.axes.size(); ++j) bars.push_back({s.t.header[s.axes[j]], value(1 + 2 * j), value(2 + 2 * j)});
      if (!std::isfinite(value(0))) continue;
      page.Figure(RenderSvg(Tornado(s.t.header[m] + s.Suffix(scenario), value(0), bars)));
    }
  }
}

// Two-axis grids: a heat map per metric, and per transport state a margin map (GM coloured, the
// 6 dB and 45° level lines drawn).
void AddHeatMaps(HtmlPage& page, const Study& s, int level) {
  page.Heading("Heat maps over " + s.t.header[s.axes[0]] + " and " + s.t.header[s.axes[1]], level);
  for (const std::string& scenario : s.scenarios) {
    const std::vector<double> ax = s.t.Numbers(s.axes[0]), ay = s.t.Numbers(s.axes[1]);
    std::set<double> xs, ys;
    for (std::size_t r = 0; r < s.t.rows.size(); ++r)
      if (s.ScenarioOf(r) == scenario) xs.insert(ax[r]), ys.insert(ay[r]);
    const std::vector<double> x(xs.begin(), xs.end()), y(ys.begin(), ys.end());
    auto field = [&](std::size_t column) {
      std::vector<std::vector<double>> z(x.size(), std::vector<double>(y.size(), NAN));
      const std::vector<double> v = s.t.Numbers(column);
      for (std::size_t r = 0; r < s.t.rows.size(); ++r)
        if (s.ScenarioOf(r) == scenario)
          z[std::lower_bound(x.begin(), x.end(), ax[r]) - x.begin()][std::lower_bound(y.begin(), y.end(), ay[r]) - y.begin()] = v[r];
      return z;
    };
    auto figure = [&](const std::string& title, const std::vector<std::vector<double>>& z, const std::vector<Level>& levels,
                      const std::string& note) {
      std::string caption;
      const Plot plot = HeatMap(title + s.Suffix(scenario), s.t.header[s.axes[0]], s.t.header[s.axes[1]], x, y, z, levels,
                                &caption);
      page.Figure(RenderSvg(plot), caption + note);
    };
    for (const std::size_t m : s.metrics) {
      const std::string& name = s.t.header[m];
      const std::string suffix = ".gain_margin_dB";
      if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
      const std::string state = name.substr(0, name.size() - suffix.size());
      // Margins of an unstable loop measure nothing: those cells are left out (grey).
      auto stable_only = [&](std::vector<std::vector<double>> z) {
        if (const auto stable = s.t.Column(state + ".stable")) {
          const auto flags = field(*stable);
          for (std::size_t i = 0; i < z.size(); ++i)
            for (std::size_t j = 0; j < z[i].size(); ++j)
              if (flags[i][j] != 1.0) z[i][j] = NAN;
        }
        return z;
      };
      const auto gm = stable_only(field(m));
      std::vector<Level> levels = {{gm, 6.0, "GM = 6 dB", false}};
      if (const auto pm = s.t.Column(state + ".phase_margin_deg")) levels.push_back({stable_only(field(*pm)), 45.0, "PM = 45°", true});
      figure("Margin map " + state + ": gain margin [dB]", gm, levels, " Grey cells: unstable loop.");
    }
    for (const std::size_t m : s.metrics) figure(s.t.header[m], field(m), {}, "");
  }
}

void AddHistograms(HtmlPage& page, const Study& s, int level) {
  page.Heading("Distributions", level);
  for (const std::size_t m : s.metrics) page.Figure(RenderSvg(Histogram(s.t.header[m], s.t.Numbers(m))));
}

void AddScatter(HtmlPage& page, const Study& s, int level) {
  for (const std::size_t a : s.axes) {
    if (!s.t.IsNumeric(a)) continue;
    page.Heading("Metrics against " + s.t.header[a], level);
    const std::vector<double> x = s.t.Numbers(a);
    for (const std::size_t m : s.metrics) {
      const std::vector<double> y = s.t.Numbers(m);
      std::vector<PointGroup> groups;
      for (const std::string& scenario : s.scenarios) groups.push_back({scenario.empty() ? "ok" : scenario, {}, {}});
      groups.push_back({"failed", {}, {}});
      for (std::size_t r = 0; r < s.t.rows.size(); ++r) {
        PointGroup& g = s.t.rows[r][s.status] != "ok"
                            ? groups.back()
                            : groups[std::find(s.scenarios.begin(), s.scenarios.end(), s.ScenarioOf(r)) - s.scenarios.begin()];
        g.x.push_back(x[r]);
        g.y.push_back(y[r]);
      }
      if (groups.back().x.empty()) groups.pop_back();
      page.Figure(RenderSvg(Scatter(s.t.header[m] + " against " + s.t.header[a], s.t.header[a], s.t.header[m], groups)));
    }
  }
}

}  // namespace

void AddSweepSection(HtmlPage& page, const CsvTable& results, const std::string& file, int level,
                     const config::Json* summary) {
  const auto status = results.Column("status");
  if (results.header.empty() || results.header.front() != "case" || !status || *status < 2)
    throw config::InputError(file + ": expected the columns case, [scenario,] <swept config paths>, status, <metrics>");
  Study s{results, *status, results.Column("scenario"), AxisColumns(results), {}, {}};
  for (const std::size_t m : MetricColumns(results))
    if (results.IsNumeric(m) && Varies(results.Numbers(m))) s.metrics.push_back(m);
  for (std::size_t r = 0; r < results.rows.size(); ++r)
    if (std::find(s.scenarios.begin(), s.scenarios.end(), s.ScenarioOf(r)) == s.scenarios.end())
      s.scenarios.push_back(s.ScenarioOf(r));
  std::string mode;
  if (summary && summary->contains("config")) {
    const config::Json& sweep = summary->at("config").value("sweep", config::Json::object());
    mode = sweep.value("mode", "");
  }
  AddOverview(page, s);
  if (s.metrics.empty()) page.Paragraph("No metric varies across the rows: no plots.");
  else {
    if (mode == "one_at_a_time") AddTornadoes(page, s, level);
    if (mode == "grid" && s.axes.size() == 2 && results.IsNumeric(s.axes[0]) && results.IsNumeric(s.axes[1]))
      AddHeatMaps(page, s, level);
    AddHistograms(page, s, level);
    AddScatter(page, s, level);
  }
  page.Heading("Rows", level);
  AddTable(page, results, *status);
}

}  // namespace dctsync::reports::html
