#include "reports/tune/tune_validation_html.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "reports/html/json_values.hpp"
#include "reports/html/number_format.hpp"
#include "reports/html/svg_plot.hpp"

namespace dctsync::reports {
namespace {

using config::Json;
using html::Cell;
using html::CellText;
using html::OptionalNumber;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kBaselineColor = "#4c6a92";
const char* const kTunedColor = "#d1495b";

std::vector<double> Values(const Json& list, double factor = 1.0) {
  std::vector<double> out;
  for (const auto& v : list) out.push_back(OptionalNumber(v).value_or(kNaN) * factor);
  return out;
}

std::string Grade(const Json& c) {
  if (c.at("all_engaged_cleanly").get<bool>()) return "clean";
  if (c.at("all_engaged").get<bool>()) return "engaged, unclean";
  return "NOT engaged";
}

std::string GradeClass(const Json& c) {
  if (c.at("all_engaged_cleanly").get<bool>()) return "pass";
  return c.at("all_engaged").get<bool>() ? "" : "fail";
}

void AddCriteria(html::HtmlPage& page, const Json& v) {
  std::vector<std::vector<Cell>> rows;
  for (const auto& c : v.at("criteria"))
    rows.push_back({c.at("name").get<std::string>(),
                    Cell(c.at("pass").get<bool>() ? "pass" : "FAIL", c.at("pass").get<bool>() ? "pass" : "fail"),
                    c.at("detail").get<std::string>()});
  page.Table({"criterion (issue 12)", "verdict", "numbers"}, rows);
  if (!v.at("regressions").empty()) {
    std::string names;
    for (const auto& n : v.at("regressions")) names += (names.empty() ? "" : ", ") + n.get<std::string>();
    page.Paragraph("Cases where the tuned controller does worse than the baseline (engaged → not, clean → unclean): " +
                   names + ". `dctsync tune` exits 1.");
  }
  if (v.contains("lost_reruns") && !v.at("lost_reruns").empty()) {
    std::vector<std::vector<Cell>> reruns;
    for (const auto& l : v.at("lost_reruns")) {
      const Json& after = l.at("after_end_s");
      reruns.push_back({l.at("case").get<std::string>(), Cell(CellText(l.at("duration_s")), "num"),
                        Cell(l.at("all_engaged").get<bool>() ? "yes" : "no", l.at("all_engaged").get<bool>() ? "pass" : "fail"),
                        Cell(after.is_null() ? "—" : CellText(Json(1e3 * after.get<double>())), "num")});
    }
    page.Paragraph("The cases with a lost engagement, run again with the tuned controller for longer: late, or never?");
    page.Table({"case", "run to (s)", "every gear engaged", "last engagement after the case's end (ms)"}, reruns);
  }
}

void AddSummary(html::HtmlPage& page, const Json& v) {
  const Json& b = v.at("baseline");
  const Json& t = v.at("tuned");
  std::vector<std::vector<Cell>> rows = {{"mean objective", CellText(b.at("mean_objective")), CellText(t.at("mean_objective"))}};
  for (const auto& [key, value] : b.at("aggregate").items())
    rows.push_back({key, CellText(value), CellText(t.at("aggregate").at(key))});
  page.Table({"over every validation case", "baseline", "tuned"}, rows);
}

void AddCaseTable(html::HtmlPage& page, const Json& v) {
  const Json& b = v.at("baseline").at("cases");
  const Json& t = v.at("tuned").at("cases");
  std::vector<std::vector<Cell>> rows;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Json& cb = b[i];
    const Json& ct = t[i];
    rows.push_back({cb.at("name").get<std::string>(), Cell(CellText(cb.at("objective")), "num"),
                    Cell(CellText(ct.at("objective")), "num"), Cell(Grade(cb), GradeClass(cb)),
                    Cell(Grade(ct), GradeClass(ct)), Cell(CellText(cb.at("worst_sleeve_speed_at_end_stop_m_per_s")), "num"),
                    Cell(CellText(ct.at("worst_sleeve_speed_at_end_stop_m_per_s")), "num"),
                    Cell(CellText(ct.at("worst_slip_at_lock_rad_per_s")), "num"),
                    ct.at("unclean_reason").get<std::string>()});
  }
  page.Table({"case", "objective baseline", "objective tuned", "baseline", "tuned", "v_end baseline [m/s]",
              "v_end tuned [m/s]", "slip at lock tuned [rad/s]", "tuned: first unclean engagement"},
             rows);
}

// The empirical distribution (sorted values against their cumulative share) of one metric.
html::Series Cdf(const std::string& name, const Json& cases, const char* key, const char* color) {
  std::vector<double> values;
  for (const auto& c : cases)
    if (const auto v = OptionalNumber(c.at(key))) values.push_back(*v);
  std::sort(values.begin(), values.end());
  std::vector<double> share;
  for (std::size_t i = 0; i < values.size(); ++i) share.push_back((i + 1.0) / static_cast<double>(values.size()));
  html::Series s = html::Line(name, values, share, color);
  s.steps = true;
  return s;
}

void AddDistributions(html::HtmlPage& page, const Json& v) {
  const std::pair<const char*, const char*> metrics[] = {
      {"objective", "objective [-]"},
      {"worst_engagement_time_s", "engagement time, worst gear [s]"},
      {"worst_sync_time_s", "synchronization time, worst gear [s]"},
      {"worst_sleeve_speed_at_sync_m_per_s", "sleeve speed at the sync position [m/s]"},
      {"worst_sleeve_speed_at_end_stop_m_per_s", "sleeve speed at the end stop [m/s]"},
      {"worst_slip_at_lock_rad_per_s", "slip at lock [rad/s]"},
      {"worst_throw_back_speed_m_per_s", "throw-back speed [m/s]"},
      {"worst_second_force_peak_ratio", "second force peak / sync force [-]"}};
  for (const auto& [key, label] : metrics) {
    html::Plot plot;
    plot.title = std::string("Distribution over the validation cases: ") + label;
    plot.x_label = label;
    plot.y_label = "share of cases ≤ x [-]";
    plot.height_px = 260;
    plot.series.push_back(Cdf("baseline", v.at("baseline").at("cases"), key, kBaselineColor));
    plot.series.push_back(Cdf("tuned", v.at("tuned").at("cases"), key, kTunedColor));
    page.Figure(html::RenderSvg(plot));
  }
}

struct TraceSignal {
  const char* column;
  const char* title;
  const char* y_label;
  double factor;
};

void AddTraceFigures(html::HtmlPage& page, const Json& figure) {
  const Json& b = figure.at("baseline");
  const Json& t = figure.at("tuned");
  const TraceSignal signals[] = {{"sleeve_position_m", "Sleeve position (dashed: position reference)", "l_s [mm]", 1e3},
                                 {"sleeve_velocity_m_per_s", "Sleeve velocity", "v_s [m/s]", 1.0},
                                 {"sync_force_N", "Synchronization force", "F_sync [N]", 1.0},
                                 {"slip_rad_per_s", "Slip to the gear on the sleeve's side", "slip [rad/s]", 1.0},
                                 {"state", "Controller state (appendix C)", "state [-]", 1.0}};
  for (const auto& s : signals) {
    html::Plot plot;
    plot.title = figure.at("case").get<std::string>() + ": " + s.title;
    plot.x_label = "t [s]";
    plot.y_label = s.y_label;
    plot.height_px = 240;
    for (const auto& [side, trace, color] : {std::tuple{"baseline", &b, kBaselineColor}, std::tuple{"tuned", &t, kTunedColor}}) {
      if (!trace->contains(s.column)) continue;
      html::Series line = html::Line(side, Values(trace->at("t_s")), Values(trace->at(s.column), s.factor), color);
      line.steps = std::string(s.column) == "state";
      plot.series.push_back(std::move(line));
      if (std::string(s.column) == "sleeve_position_m") {
        html::Series reference = html::Line("", Values(trace->at("t_s")), Values(trace->at("position_reference_m"), 1e3), color);
        reference.dashed = true;
        reference.steps = true;
        plot.series.push_back(std::move(reference));
      }
    }
    page.Figure(html::RenderSvg(plot));
  }
}

}  // namespace

void AddUncertaintySetSection(html::HtmlPage& page, const Json& point, int level) {
  page.Heading("Uncertainty set (tuning and validation draws)", level);
  std::vector<std::vector<Cell>> rows;
  for (const auto& p : point.at("uncertainty_set"))
    rows.push_back({p.at("path").get<std::string>(), p.at("absolute").get<bool>() ? "value" : "factor on nominal",
                    Cell(CellText(p.at("low")), "num"), Cell(CellText(p.at("high")), "num"),
                    p.at("reason").get<std::string>()});
  page.Table({"parameter", "kind", "low", "high", "range from"}, rows);
}

void AddValidationSections(html::HtmlPage& page, const Json& point, int level) {
  const Json& v = point.at("validation");
  page.Heading("Held-out validation", level);
  page.Paragraph("Baseline (thesis controller) and tuned controller on every built-in scenario, each with its own "
                 "settings and only the tuned leaves applied, and on " + CellText(v.at("validation_draws")) +
                 " draws of the uncertainty set from a stream independent of the tuning draws.");
  AddCriteria(page, v);
  AddSummary(page, v);
  page.Heading("Distributions, baseline against tuned", level + 1);
  AddDistributions(page, v);
  for (const auto& figure : v.at("figures")) {
    page.Heading("Traces: " + figure.at("case").get<std::string>() + " — " + figure.at("why").get<std::string>() +
                     " (as figs. 5.1/5.2)",
                 level + 1);
    AddTraceFigures(page, figure);
  }
  page.Heading("Per case", level + 1);
  AddCaseTable(page, v);
}

}  // namespace dctsync::reports
