#include "reports/sweep/sweep_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "reports/html/number_format.hpp"
#include "reports/sweep/contour.hpp"

namespace dctsync::reports {
namespace {

using html::Plot;

// A sequential scale from dark blue through teal and green to yellow (t in [0, 1]).
std::string ScaleColor(double t) {
  static constexpr double kStops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4.0;
  const int k = std::min(static_cast<int>(t), 3);
  const double f = t - k;
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", static_cast<int>(kStops[k][0] + f * (kStops[k + 1][0] - kStops[k][0])),
                static_cast<int>(kStops[k][1] + f * (kStops[k + 1][1] - kStops[k][1])),
                static_cast<int>(kStops[k][2] + f * (kStops[k + 1][2] - kStops[k][2])));
  return buffer;
}

// Cell edges around sorted centres: midpoints inside, half a spacing beyond the ends.
std::vector<double> Edges(const std::vector<double>& c) {
  if (c.size() == 1) return {c[0] - 0.5 * std::max(std::abs(c[0]), 1e-12), c[0] + 0.5 * std::max(std::abs(c[0]), 1e-12)};
  std::vector<double> e = {c[0] - 0.5 * (c[1] - c[0])};
  for (std::size_t i = 0; i + 1 < c.size(); ++i) e.push_back(0.5 * (c[i] + c[i + 1]));
  e.push_back(c.back() + 0.5 * (c.back() - c[c.size() - 2]));
  return e;
}

}  // namespace

Plot Histogram(const std::string& title, const std::vector<double>& values) {
  std::vector<double> v;
  for (const double x : values)
    if (std::isfinite(x)) v.push_back(x);
  Plot plot;
  plot.title = title;
  plot.x_label = title;
  plot.y_label = "rows";
  plot.height_px = 260;
  if (v.empty()) return plot;
  const auto [lo_it, hi_it] = std::minmax_element(v.begin(), v.end());
  double lo = *lo_it, hi = *hi_it;
  if (hi == lo) {
    const double pad = std::max(std::abs(lo) * 0.05, 1e-12);
    lo -= pad, hi += pad;
  }
  const int bins = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(v.size())))), 5, 40);
  std::vector<int> counts(static_cast<std::size_t>(bins), 0);
  for (const double x : v) ++counts[std::min(static_cast<std::size_t>((x - lo) / (hi - lo) * bins), counts.size() - 1)];
  const double width = (hi - lo) / bins;
  for (int b = 0; b < bins; ++b)
    if (counts[b] > 0)
      plot.rects.push_back({lo + b * width, 0.0, lo + (b + 1) * width, static_cast<double>(counts[b]), html::PaletteColor(0),
                            std::to_string(counts[b]) + " rows in [" + html::FormatValue(lo + b * width) + ", " +
                                html::FormatValue(lo + (b + 1) * width) + ")"});
  return plot;
}

Plot Scatter(const std::string& title, const std::string& x_label, const std::string& y_label,
             const std::vector<PointGroup>& groups) {
  Plot plot;
  plot.title = title;
  plot.x_label = x_label;
  plot.y_label = y_label;
  plot.height_px = 280;
  for (std::size_t g = 0; g < groups.size(); ++g)
    plot.series.push_back(html::Markers(groups.size() > 1 ? groups[g].name : "", groups[g].x, groups[g].y,
                                        html::MarkerShape::kDot, groups[g].name == "failed" ? "#d1495b" : ""));
  return plot;
}

Plot HeatMap(const std::string& title, const std::string& x_label, const std::string& y_label,
             const std::vector<double>& x, const std::vector<double>& y, const std::vector<std::vector<double>>& z,
             const std::vector<Level>& levels, std::string* caption) {
  Plot plot;
  plot.title = title;
  plot.x_label = x_label;
  plot.y_label = y_label;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& column : z)
    for (const double v : column)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  const std::vector<double> ex = Edges(x), ey = Edges(y);
  plot.x_range = html::AxisRange{ex.front(), ex.back()};
  plot.y_range = html::AxisRange{ey.front(), ey.back()};
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < y.size(); ++j) {
      const double v = z[i][j];
      plot.rects.push_back({ex[i], ey[j], ex[i + 1], ey[j + 1],
                            std::isfinite(v) ? ScaleColor(hi > lo ? (v - lo) / (hi - lo) : 0.5) : "#d9d9d9",
                            x_label + " = " + html::FormatValue(x[i]) + ", " + y_label + " = " + html::FormatValue(y[j]) +
                                ": " + html::FormatValue(std::isfinite(v) ? std::optional<double>(v) : std::nullopt)});
    }
  for (const Level& level : levels) {
    html::Series line = html::Line(level.name, {}, {}, "#ffffff");
    line.dashed = level.dashed;
    LevelLine(x, y, level.z, level.value, &line.x, &line.y);
    if (line.x.empty()) line.name += " (not reached)";
    plot.series.push_back(std::move(line));
  }
  *caption = std::isfinite(lo) ? "Colour: dark blue = " + html::FormatValue(lo) + " … yellow = " + html::FormatValue(hi) +
                                     "; grey: no value."
                               : "No finite values.";
  return plot;
}

Plot Tornado(const std::string& metric, double nominal, std::vector<TornadoBar> bars) {
  std::stable_sort(bars.begin(), bars.end(), [&](const TornadoBar& a, const TornadoBar& b) {
    auto swing = [&](const TornadoBar& t) {
      return std::max(std::abs(std::isfinite(t.low) ? t.low - nominal : 0.0), std::abs(std::isfinite(t.high) ? t.high - nominal : 0.0));
    };
    return swing(a) < swing(b);  // drawn bottom-up: the widest ends on top
  });
  Plot plot;
  plot.title = "Tornado: " + metric;
  plot.x_label = metric + " (nominal " + html::FormatValue(nominal) + ")";
  plot.y_label = "";
  plot.height_px = 90 + 34 * static_cast<int>(bars.size());
  plot.vertical_lines.push_back({nominal, "nominal"});
  plot.y_range = html::AxisRange{-0.6, static_cast<double>(bars.size()) - 0.4};
  for (std::size_t k = 0; k < bars.size(); ++k) {
    const double y = static_cast<double>(k);
    plot.y_tick_labels.emplace_back(y, bars[k].axis);
    const std::pair<double, const char*> ends[] = {{bars[k].low, "low"}, {bars[k].high, "high"}};
    for (const auto& [value, which] : ends)
      if (std::isfinite(value))
        plot.rects.push_back({nominal, y - 0.32, value, y + 0.32, std::string(which) == "low" ? html::PaletteColor(0) : html::PaletteColor(1),
                              bars[k].axis + " at its " + which + " end: " + html::FormatValue(value)});
  }
  plot.series.push_back(html::Line("axis at its low end", {}, {}, html::PaletteColor(0)));
  plot.series.push_back(html::Line("axis at its high end", {}, {}, html::PaletteColor(1)));
  plot.width_px = 900;
  std::size_t longest = 0;
  for (const auto& b : bars) longest = std::max(longest, b.axis.size());
  plot.left_margin_px = static_cast<int>(std::min<std::size_t>(longest, 60) * 7 + 16);
  return plot;
}

}  // namespace dctsync::reports
