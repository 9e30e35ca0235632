#pragma once
// Line plots as standalone SVG: named series with a legend, linear or log-10 axes, ticks,
// reference lines; non-finite points break a line.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reports/html/axis.hpp"

namespace dctsync::reports::html {

/// The symbol drawn at every point of a series.
enum class MarkerShape { kNone, kCircle, kCross, kSquare, kDiamond, kDot };  ///< kDot: one compact path per series

/// One curve; a point with a non-finite coordinate (or <= 0 on a log axis) is a gap.
struct Series {
  std::string name;  ///< legend text; empty: not in the legend
  std::vector<double> x, y;
  bool line = true;                         ///< join the points
  MarkerShape marker = MarkerShape::kNone;  ///< symbol at each point
  bool steps = false;                       ///< hold each value until the next x (sampled signals)
  bool dashed = false;
  std::string color;  ///< CSS colour; empty: the next palette colour
};

/// A horizontal or vertical line at a data value, with an optional label.
struct ReferenceLine {
  double value = 0.0;
  std::string label;
};

/// A filled rectangle between two corners in data coordinates (bars, heat-map cells), drawn under
/// the series; `tooltip` becomes its <title>.
struct Rect {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  std::string color;
  std::string tooltip;
};

/// Everything one plot shows; ranges left empty are chosen from the data and reference lines
/// (the y range from the points inside x_range when that is given).
struct Plot {
  std::string title;
  std::string x_label;  ///< with its unit, e.g. "ω [rad/s]"
  std::string y_label;
  AxisScale x_scale = AxisScale::kLinear;
  AxisScale y_scale = AxisScale::kLinear;
  std::optional<AxisRange> x_range, y_range;
  std::vector<Series> series;
  std::vector<Rect> rects;
  std::vector<ReferenceLine> horizontal_lines, vertical_lines;
  std::vector<std::pair<double, std::string>> y_tick_labels;  ///< replaces the numeric y ticks (categories)
  bool equal_aspect = false;  ///< one data unit is as long on both axes (e.g. the z-plane)
  int width_px = 760;
  int left_margin_px = 0;  ///< room for the y tick labels; 0: 72 px
  int height_px = 380;
};

/// Where the plot area lies in the SVG and how data maps onto it.
struct PlotLayout {
  double left = 0.0, top = 0.0, width = 0.0, height = 0.0;  ///< plot area in pixels
  int legend_rows = 0;
  AxisMap x, y;
};

/// Returns a line series through these points (colour empty: the next palette colour).
Series Line(std::string name, std::vector<double> x, std::vector<double> y, std::string color = "");

/// Returns a series of unjoined symbols at these points.
Series Markers(std::string name, std::vector<double> x, std::vector<double> y, MarkerShape shape, std::string color = "");

/// Returns the colour that palette slot `index` (any integer >= 0) stands for.
const char* PaletteColor(int index);

/// Returns the plot area and the data-to-pixel maps RenderSvg uses for `plot`.
PlotLayout ComputeLayout(const Plot& plot);

/// Returns the plot as one <svg> element (no external resources); every text is escaped.
std::string RenderSvg(const Plot& plot);

}  // namespace dctsync::reports::html
