#include "reports/calibrate/calibrate_html.hpp"

#include <cmath>

#include "reports/html/html_page.hpp"
#include "reports/html/number_format.hpp"
#include "reports/html/svg_plot.hpp"

namespace dctsync::reports {

namespace cal = optimize::calibration;
using html::FormatValue;

namespace {

std::optional<double> Finite(double v) { return std::isfinite(v) ? std::optional<double>(v) : std::nullopt; }

void AddIntervalTable(html::HtmlPage& page, const cal::CalibrationResult& r) {
  std::vector<std::vector<html::Cell>> rows;
  for (const auto& e : r.estimates)
    rows.push_back({e.path + (e.is_factor ? " (factor)" : ""), html::Cell(FormatValue(e.nominal, 5), "num"),
                    html::Cell(FormatValue(e.value, 5), "num"), html::Cell(FormatValue(Finite(e.std_error), 3), "num"),
                    html::Cell(FormatValue(e.ci95_low, 5) + " … " + FormatValue(e.ci95_high, 5), "num"),
                    html::Cell(e.identifiable ? "yes" : "no", e.identifiable ? "pass" : "fail"),
                    e.at_bound ? "at a bound" : ""});
  page.Table({"parameter", "nominal", "estimate", "std error", "95 % interval", "identifiable", "note"}, rows);
  if (!r.uncertainty.unidentifiable.empty()) page.List(r.uncertainty.unidentifiable);
  std::string sv;
  for (double s : r.uncertainty.singular_values) sv += (sv.empty() ? "" : ", ") + FormatValue(s, 3);
  page.Paragraph("Singular values of the Jacobian on the box-scaled parameters: " + sv + ". Residual variance " +
                 FormatValue(r.uncertainty.residual_variance, 4) + " on " +
                 std::to_string(r.uncertainty.degrees_of_freedom) + " degrees of freedom (≈ 1 when the noise levels are right).");
}

// A heat map of the correlation matrix: blue −1, white 0, red +1; grey where not identifiable.
void AddCorrelationMap(html::HtmlPage& page, const cal::CalibrationResult& r) {
  html::Plot plot;
  plot.title = "Correlation of the estimates";
  const int n = static_cast<int>(r.estimates.size());
  plot.x_range = html::AxisRange{0.0, static_cast<double>(n)};
  plot.y_range = html::AxisRange{0.0, static_cast<double>(n)};
  plot.height_px = 140 + 36 * n;
  plot.left_margin_px = 300;
  for (int i = 0; i < n; ++i) {
    plot.y_tick_labels.emplace_back(n - i - 0.5, r.estimates[static_cast<std::size_t>(i)].path);
    for (int j = 0; j < n; ++j) {
      const double c = r.correlation[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
      std::string color = "#cccccc";
      if (std::isfinite(c)) {
        const int fade = static_cast<int>(std::lround(255.0 * (1.0 - std::min(1.0, std::fabs(c)))));
        char buffer[16];
        std::snprintf(buffer, sizeof buffer, c >= 0 ? "#ff%02x%02x" : "#%02x%02xff", fade, fade);
        color = buffer;
      }
      plot.rects.push_back({static_cast<double>(j), static_cast<double>(n - i - 1), static_cast<double>(j + 1),
                            static_cast<double>(n - i), color,
                            r.estimates[static_cast<std::size_t>(i)].path + " / " +
                                r.estimates[static_cast<std::size_t>(j)].path + ": " + FormatValue(Finite(c), 3)});
    }
  }
  plot.x_label = "parameter index (same order as the rows)";
  page.Figure(html::RenderSvg(plot), "Correlation: red +1, white 0, blue −1, grey not identifiable");
}

std::vector<double> Minus(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d(a.size(), NAN);
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) d[k] = a[k] - b[k];
  return d;
}

void AddExperiment(html::HtmlPage& page, const cal::ExperimentFit& f) {
  const auto& e = f.experiment;
  page.Heading(e.params.file + (e.params.holdout ? " (held out)" : ""), 3);
  std::vector<std::vector<html::Cell>> rows;
  for (const auto& s : f.signals)
    rows.push_back({s.signal, s.fitted ? "fitted" : (e.params.holdout ? "held out" : "shown"),
                    html::Cell(std::to_string(s.samples), "num"), html::Cell(FormatValue(s.rms_before, 4), "num"),
                    html::Cell(FormatValue(s.rms_after, 4), "num")});
  page.Table({"signal", "role", "samples", "RMS error before", "RMS error after"}, rows);
  for (const auto& s : f.signals) {
    html::Plot plot;
    plot.title = s.signal + ": measured and simulated";
    plot.x_label = "t [s]";
    plot.y_label = s.signal;
    plot.height_px = 300;
    const auto& measured = e.log.Signal(s.signal);
    plot.series.push_back(html::Markers("measured", e.log.t_s, measured, html::MarkerShape::kDot));
    plot.series.push_back(html::Line("before (base plant)", e.log.t_s, f.before.Signal(s.signal)));
    plot.series.back().dashed = true;
    plot.series.push_back(html::Line("after (calibrated)", e.log.t_s, f.after.Signal(s.signal)));
    page.Figure(html::RenderSvg(plot));
    html::Plot residual;
    residual.title = s.signal + ": simulated − measured";
    residual.x_label = "t [s]";
    residual.y_label = s.signal;
    residual.height_px = 220;
    residual.series.push_back(html::Markers("before", e.log.t_s, Minus(f.before.Signal(s.signal), measured), html::MarkerShape::kDot));
    residual.series.push_back(html::Markers("after", e.log.t_s, Minus(f.after.Signal(s.signal), measured), html::MarkerShape::kDot));
    residual.horizontal_lines.push_back({0.0, ""});
    page.Figure(html::RenderSvg(residual));
  }
}

}  // namespace

std::string CalibrateHtml(const cal::CalibrationResult& r) {
  html::HtmlPage page("dctsync calibrate");
  page.Subtitle("dctsync " DCTSYNC_VERSION " · " + r.solver.algorithm + " " + std::string(optimize::ToString(r.solver.status)) +
                " · " + std::to_string(r.solver.evaluations) + " evaluations · seed " + std::to_string(r.seed) + " · " +
                FormatValue(r.wall_s, 3) + " s");
  page.Heading("Estimates and 95 % intervals");
  page.Paragraph("χ² (Σ of squared weighted residuals) " + FormatValue(r.objective_before, 5) + " with the base plant, " +
                 FormatValue(r.objective_after, 5) + " calibrated, over " + std::to_string(r.residuals) + " residuals.");
  AddIntervalTable(page, r);
  page.Heading("Correlation map");
  AddCorrelationMap(page, r);
  page.Heading("Experiments");
  for (const auto& f : r.experiments) AddExperiment(page, f);
  return page.Render();
}

}  // namespace dctsync::reports
