#include "reports/tune/tune_html.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reports/html/csv_table.hpp"
#include "reports/html/json_sections.hpp"
#include "reports/html/json_values.hpp"
#include "reports/html/number_format.hpp"
#include "reports/html/svg_plot.hpp"
#include "reports/tune/gain_table_text.hpp"
#include "reports/tune/tune_validation_html.hpp"

namespace dctsync::reports {
namespace {

using config::Json;
using html::Cell;
using html::CellText;
using html::FormatValue;
using html::HtmlPage;
using html::OptionalNumber;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The values of `key` in every record, null as NaN, scaled by `factor`.
std::vector<double> Column(const Json& records, const char* key, double factor = 1.0) {
  std::vector<double> out;
  for (const auto& r : records) out.push_back(OptionalNumber(r.at(key)).value_or(kNaN) * factor);
  return out;
}

// A linear range over the finite values with 5 % room on each side, so no marker sits on the frame.
html::AxisRange PaddedRange(const std::vector<double>& values) {
  std::vector<double> finite;
  for (const double v : values)
    if (std::isfinite(v)) finite.push_back(v);
  if (finite.empty()) return html::AutoRange(finite, html::AxisScale::kLinear);
  const auto [low, high] = std::minmax_element(finite.begin(), finite.end());
  const double pad = 0.05 * std::max(*high - *low, 1e-9 * std::max(std::abs(*low), 1.0));
  return html::AutoRange({*low - pad, *high + pad}, html::AxisScale::kLinear);
}

std::vector<double> Joined(std::vector<double> a, const std::vector<double>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Cell ValueCell(const std::string& key, const Json& value) {
  const std::string css = html::VerdictClass(key, value);
  return Cell(CellText(value), css.empty() && value.is_number() ? "num" : css);
}

void AddTextTable(HtmlPage& page, const TextTable& table) {
  std::vector<std::vector<Cell>> rows;
  for (const auto& r : table.rows) {
    std::vector<Cell> row;
    for (const auto& text : r) row.emplace_back(text, html::ParseNumber(text) ? "num" : "");
    rows.push_back(std::move(row));
  }
  page.Table(table.headers, rows);
}

void AddRun(HtmlPage& page, const Json& point) {
  const Json& s = point.at("summary");
  page.List({"Solver " + s.at("algorithm").get<std::string>() + ": " + s.at("status").get<std::string>() + " — " +
                 s.at("message").get<std::string>(),
             "Evaluations: " + CellText(s.at("evaluations")) + " (" + CellText(s.at("failed_evaluations")) +
                 " failed) in " + FormatValue(OptionalNumber(s.at("wall_s"))) + " s",
             "Best point feasible: " + CellText(s.at("feasible")) + ", max violation " +
                 CellText(s.at("max_violation")) + "; tuned result usable: " + CellText(point.at("tuned_usable"))});
}

// Baseline beside tuned for the objective and every aggregate metric.
void AddAggregates(HtmlPage& page, const Json& point) {
  const Json& baseline = point.at("baseline");
  const Json& tuned = point.at("tuned");
  std::vector<std::vector<Cell>> rows = {
      {"objective", ValueCell("objective", baseline.at("objective")), ValueCell("objective", tuned.at("objective"))}};
  for (const auto& [key, value] : baseline.at("aggregate").items())
    rows.push_back({key, ValueCell(key, value), ValueCell(key, tuned.at("aggregate").at(key))});
  page.Table({"metric", "baseline", "tuned"}, rows);
}

void AddConstraints(HtmlPage& page, const Json& point) {
  std::vector<std::vector<Cell>> rows;
  for (const auto& c : point.at("constraints")) {
    const auto tuned = OptionalNumber(c.at("tuned"));
    rows.push_back({c.at("name").get<std::string>(), ValueCell("", c.at("baseline")),
                    Cell(CellText(c.at("tuned")), tuned && *tuned <= 0.0 ? "pass" : "fail")});
  }
  if (!rows.empty()) page.Table({"constraint g(x) ≤ 0", "baseline", "tuned"}, rows);
}

// Log scale when the positive objective values span more than a factor 20 (penalties dwarf the rest).
html::AxisScale ObjectiveScale(const std::vector<double>& values) {
  double low = std::numeric_limits<double>::infinity(), high = 0.0;
  for (const double v : values)
    if (std::isfinite(v)) {
      if (v <= 0.0) return html::AxisScale::kLinear;
      low = std::min(low, v), high = std::max(high, v);
    }
  return high > 20.0 * low ? html::AxisScale::kLog10 : html::AxisScale::kLinear;
}

void AddConvergence(HtmlPage& page, const Json& point) {
  const Json& history = point.at("history");
  if (history.empty()) return;
  html::Plot plot;
  plot.title = "Convergence: objective per evaluation";
  plot.x_label = "evaluation";
  plot.y_label = "objective [-]";
  const std::vector<double> evaluation = Column(history, "evaluation");
  const std::vector<double> objective = Column(history, "objective");
  plot.y_scale = ObjectiveScale(objective);
  plot.x_range = PaddedRange(evaluation);
  if (plot.y_scale == html::AxisScale::kLinear) plot.y_range = PaddedRange(objective);
  plot.series.push_back(html::Markers("evaluated", evaluation, objective, html::MarkerShape::kCircle, "#9aa3ad"));
  html::Series best = html::Line("best feasible so far", evaluation, Column(history, "best_objective"));
  best.steps = true;
  plot.series.push_back(std::move(best));
  page.Figure(html::RenderSvg(plot), "Every evaluation of the solver (finite-difference steps included) and the best "
                                     "feasible objective found so far.");
}

void AddLineScan(HtmlPage& page, const Json& point) {
  const Json& scan = point.at("line_scan");
  if (scan.empty()) return;
  html::Plot plot;
  plot.title = "Objective along the line baseline → tuned";
  plot.x_label = "t [-]  (x = baseline + t·(tuned − baseline), clamped to the bounds)";
  plot.y_label = "objective [-]";
  const std::vector<double> t = Column(scan, "t"), objective = Column(scan, "objective");
  const std::vector<double> violation = Column(scan, "max_violation");
  std::vector<double> infeasible(objective.size(), kNaN);
  for (std::size_t i = 0; i < objective.size(); ++i)
    if (!(violation[i] <= 0.0)) infeasible[i] = objective[i];
  html::Series line = html::Line("objective", t, objective);
  line.marker = html::MarkerShape::kCircle;
  plot.series.push_back(std::move(line));
  plot.series.push_back(html::Markers("infeasible (g > 0)", t, infeasible, html::MarkerShape::kCross, "#d1495b"));
  plot.vertical_lines = {{0.0, "baseline"}, {1.0, "tuned"}};
  plot.x_range = PaddedRange(Joined(t, {0.0, 1.0}));
  plot.y_range = PaddedRange(objective);
  page.Figure(html::RenderSvg(plot), "How smooth the objective is: a line through the baseline and the tuned point.");
}

void AddPareto(HtmlPage& page, const Json& point) {
  const Json& pareto = point.at("pareto");
  if (pareto.empty()) return;
  const char* speed = "worst_sleeve_speed_at_end_stop_m_per_s";
  const char* time = "mean_engagement_time_s";
  std::vector<double> x = Column(pareto, speed), y = Column(pareto, time, 1e3);
  std::vector<double> xf, yf, xi, yi;
  for (std::size_t i = 0; i < pareto.size(); ++i) {
    const bool feasible = pareto[i].at("feasible").get<bool>();
    (feasible ? xf : xi).push_back(x[i]);
    (feasible ? yf : yi).push_back(y[i]);
  }
  html::Plot plot;
  plot.title = "Pareto front: mean engagement time vs worst end-stop speed";
  plot.x_label = "worst sleeve speed at the end stop [m/s]";
  plot.y_label = "mean engagement time [ms]";
  plot.series.push_back(html::Markers("front (feasible)", xf, yf, html::MarkerShape::kCircle));
  plot.series.push_back(html::Markers("infeasible", xi, yi, html::MarkerShape::kCross, "#9aa3ad"));
  for (const char* side : {"baseline", "tuned"}) {
    const Json& a = point.at(side).at("aggregate");
    plot.series.push_back(html::Markers(side, {OptionalNumber(a.at(speed)).value_or(kNaN)},
                                        {OptionalNumber(a.at(time)).value_or(kNaN) * 1e3},
                                        side[0] == 'b' ? html::MarkerShape::kSquare : html::MarkerShape::kDiamond));
  }
  std::vector<double> all_x, all_y;
  for (const auto& series : plot.series) {
    all_x = Joined(all_x, series.x);
    all_y = Joined(all_y, series.y);
  }
  plot.x_range = PaddedRange(all_x);
  plot.y_range = PaddedRange(all_y);
  page.Figure(html::RenderSvg(plot), "ε-constraint front: minimum engagement-time objective with the worst end-stop "
                                     "speed capped, one solve per cap.");
  std::vector<std::vector<Cell>> rows;
  for (const auto& p : pareto)
    rows.push_back({ValueCell("", p.at("end_stop_speed_cap_m_per_s")), ValueCell("", p.at("status")),
                    Cell(CellText(p.at("feasible")), p.at("feasible").get<bool>() ? "pass" : "fail"),
                    ValueCell("", p.at("evaluations")), ValueCell("", p.at(speed)), ValueCell("", p.at(time)),
                    ValueCell("", p.at("worst_engagement_time_s"))});
  page.Table({"cap [m/s]", "status", "feasible", "evaluations", "worst end-stop speed [m/s]",
              "mean engagement time [s]", "worst engagement time [s]"},
             rows);
}

// The tunes of the ensemble and how each did on the selection draws; the chosen one is reported below.
void AddEnsemble(HtmlPage& page, const Json& point) {
  if (!point.contains("ensemble") || point.at("ensemble").size() < 2) return;
  page.Paragraph("Ensemble: " + std::to_string(point.at("ensemble").size()) +
                 " tunes from their own seeds, each run on the selection draws (a stream neither tuned on nor "
                 "validated on). Kept: the first usable one with the fewest engagements lost to the baseline there, "
                 "then the best mean objective there; everything below is that tune's.");
  std::vector<std::vector<Cell>> rows;
  int tune = 0;
  for (const auto& m : point.at("ensemble"))
    rows.push_back({Cell(std::to_string(++tune), "num"), ValueCell("", m.at("seed")), Cell(CellText(m.at("usable"))),
                    ValueCell("", m.at("tuning_objective")), ValueCell("", m.at("evaluations")),
                    ValueCell("", m.at("selection_lost")), ValueCell("", m.at("selection_mean_objective")),
                    ValueCell("", m.at("selection_baseline_mean_objective")),
                    Cell(m.at("chosen").get<bool>() ? "kept" : "—", m.at("chosen").get<bool>() ? "pass" : "")});
  page.Table({"tune", "seed", "usable", "objective (own tuning set)", "evaluations", "lost on selection",
              "mean objective on selection", "baseline's there", "kept"},
             rows);
}

// The solves of the case generation: how the tuning set grew and why.
void AddGeneration(HtmlPage& page, const Json& point) {
  if (!point.contains("generation") || point.at("generation").size() < 2) return;
  page.Paragraph("Case generation: after each solve the tuned point was screened on further draws of the tuning "
                 "stream (never the validation draws); the draws where it did worse than the baseline — a gear lost, "
                 "an engagement no longer clean, a higher objective — joined the tuning set.");
  std::vector<std::vector<Cell>> rows;
  int solve = 0;
  for (const auto& g : point.at("generation")) {
    std::string added;
    for (const auto& name : g.at("added")) added += (added.empty() ? "" : ", ") + name.get<std::string>();
    const std::string stop = g.at("algorithm").get<std::string>() + ": " + g.at("status").get<std::string>();
    rows.push_back({Cell(std::to_string(++solve), "num"), ValueCell("", g.at("tuning_cases")),
                    ValueCell("", g.at("evaluations")), Cell(stop), ValueCell("", g.at("objective")),
                    Cell(CellText(g.at("accepted"))), ValueCell("", g.at("screened")),
                    Cell(std::to_string(g.at("regressions").size()), "num"), Cell(added.empty() ? "—" : added)});
  }
  page.Table({"solve", "tuning cases", "evaluations", "solver: stop", "best objective", "kept", "screened",
              "worse than baseline", "added"},
             rows);
}

void AddSyncTimeBounds(HtmlPage& page, const Json& point) {
  std::vector<std::vector<Cell>> rows;
  for (const auto& b : point.at("sync_time_bounds"))
    rows.push_back({b.at("case").get<std::string>(), b.at("gear").get<std::string>(),
                    ValueCell("", b.at("slip_at_sync_start_rad_per_s")), ValueCell("", b.at("sync_time_s")),
                    ValueCell("", b.at("min_sync_time_s")), ValueCell("", b.at("ratio"))});
  if (rows.empty()) return;
  page.Paragraph("Physical minimum synchronization time t_min = J_i·|Δω|·sin θ/(r_m·μ_cone·n_r·F_max), F_max the "
                 "largest force the active line can deliver; the tuned controller's time against it:");
  page.Table({"case", "gear", "slip [rad/s]", "t_sync [s]", "t_min [s]", "t_sync / t_min"}, rows);
}

}  // namespace

void AddTuneSections(HtmlPage& page, const Json& tune, int level) {
  page.Paragraph("Solver " + tune.at("solver").get<std::string>() + ", seed " + CellText(tune.at("seed")) + ", " +
                 CellText(tune.at("evaluations")) + " evaluations in " +
                 FormatValue(OptionalNumber(tune.at("wall_s"))) +
                 " s over " + std::to_string(tune.at("operating_points").size()) + " operating point(s).");
  for (const auto& point : tune.at("operating_points")) {
    page.Heading("Tuning at " + PointHeading(point), level);
    AddEnsemble(page, point);
    AddRun(page, point);
    AddGeneration(page, point);
    AddAggregates(page, point);
    AddConstraints(page, point);
    AddConvergence(page, point);
    AddLineScan(page, point);
    AddPareto(page, point);
    AddSyncTimeBounds(page, point);
    if (point.contains("uncertainty_set")) AddUncertaintySetSection(page, point, level + 1);
    if (point.contains("validation")) AddValidationSections(page, point, level + 1);
  }
}

void AddGainTableSections(HtmlPage& page, const Json& gain_table, int level) {
  for (const auto& point : gain_table.at("points")) {
    page.Heading("Gain table at " + PointHeading(point), level);
    page.Paragraph(ObjectiveLine(point));
    AddTextTable(page, PidTable(point));
    AddTextTable(page, ManualTable(point));
    AddTextTable(page, MarginTable(point));
  }
}

std::string TuneHtml(const Json& tune, const Json& gain_table) {
  HtmlPage page("dctsync tune");
  page.Subtitle("dctsync " + tune.at("dctsync_version").get<std::string>() + " · status " +
                tune.at("status").get<std::string>());
  AddTuneSections(page, tune, 2);
  AddGainTableSections(page, gain_table, 2);
  return page.Render();
}

}  // namespace dctsync::reports
