#include "reports/html/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "reports/html/escape.hpp"
#include "reports/html/number_format.hpp"

namespace dctsync::reports::html {
namespace {

constexpr double kRight = 24.0, kBottom = 46.0;
constexpr double kTitleHeight = 28.0, kLegendRowHeight = 18.0;
constexpr double kCharWidth = 6.6;  // average width of a 12 px sans-serif character
constexpr const char* kFont = "system-ui, -apple-system, 'Segoe UI', Roboto, Helvetica, Arial, sans-serif";

// The left margin: room for the y tick labels.
double Left(const Plot& plot) { return plot.left_margin_px > 0 ? plot.left_margin_px : 72.0; }

/// One legend item and where it goes.
struct LegendItem {
  std::size_t series;
  double x, y;
};

double TextWidth(const std::string& text) {
  std::size_t characters = 0;  // count UTF-8 code points, not bytes
  for (const unsigned char c : text) characters += (c & 0xC0) != 0x80;
  return kCharWidth * static_cast<double>(characters);
}

std::vector<std::string> Colors(const Plot& plot) {
  std::vector<std::string> colors;
  int next = 0;
  for (const auto& s : plot.series) colors.push_back(s.color.empty() ? PaletteColor(next++) : s.color);
  return colors;
}

// Legend items flow left to right under the title, wrapping to new rows; one item per name.
std::vector<LegendItem> PlaceLegend(const Plot& plot, int* rows) {
  std::vector<LegendItem> items;
  std::vector<std::string> seen;
  const double kLeft = Left(plot);
  double x = kLeft, y = kTitleHeight + 4.0;
  *rows = 0;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const std::string& name = plot.series[i].name;
    if (name.empty() || std::find(seen.begin(), seen.end(), name) != seen.end()) continue;
    seen.push_back(name);
    const double width = 30.0 + TextWidth(name) + 14.0;
    if (*rows == 0) *rows = 1;
    if (x + width > plot.width_px - kRight && x > kLeft) {
      x = kLeft;
      y += kLegendRowHeight;
      ++*rows;
    }
    items.push_back({i, x, y});
    x += width;
  }
  return items;
}

AxisRange ChooseRange(const std::optional<AxisRange>& given, AxisScale scale, std::vector<double> values,
                      const std::vector<ReferenceLine>& lines) {
  if (given) return *given;
  for (const auto& l : lines) values.push_back(l.value);
  return AutoRange(values, scale);
}

// Widens one range about its centre so that a data unit spans as many pixels on both axes.
void EqualizeAspect(AxisRange& x, AxisRange& y, double width, double height) {
  const double x_per_px = (x.high - x.low) / width, y_per_px = (y.high - y.low) / height;
  AxisRange& widen = x_per_px < y_per_px ? x : y;
  const double per_px = std::max(x_per_px, y_per_px), pixels = x_per_px < y_per_px ? width : height;
  const double centre = 0.5 * (widen.low + widen.high), half = 0.5 * per_px * pixels;
  widen = {centre - half, centre + half};
}

std::string Attr(double pixel) {
  std::string out = "\"";
  return out.append(FormatPixel(pixel)).append("\"");
}

// Path data through the mapped points; a non-mappable point ends the current piece.
std::string LinePath(const Series& s, const PlotLayout& layout) {
  std::string d;
  bool open = false;
  double last_y = 0.0;
  const std::size_t n = std::min(s.x.size(), s.y.size());
  for (std::size_t i = 0; i < n; ++i) {
    double px = layout.x.ToPixel(s.x[i]), py = layout.y.ToPixel(s.y[i]);
    if (!std::isfinite(px) || !std::isfinite(py)) {
      open = false;
      continue;
    }
    px = std::clamp(px, -1e5, 1e5);  // far outside the clip: keep the direction, bound the number
    py = std::clamp(py, -1e5, 1e5);
    if (open && s.steps) d.append("L").append(FormatPixel(px)).append(",").append(FormatPixel(last_y));
    d.append(open ? "L" : "M").append(FormatPixel(px)).append(",").append(FormatPixel(py));
    open = true;
    last_y = py;
  }
  return d;
}

std::string MarkerSvg(MarkerShape shape, double x, double y, const std::string& color) {
  const std::string fill = "fill=\"" + color + "\"", stroke = "stroke=\"" + color + "\"";
  switch (shape) {
    case MarkerShape::kCircle:
      return "<circle cx=" + Attr(x) + " cy=" + Attr(y) + " r=\"3.5\" fill=\"white\" " + stroke +
             " stroke-width=\"1.6\"/>";
    case MarkerShape::kCross:
      return "<path d=\"M" + FormatPixel(x - 4) + "," + FormatPixel(y - 4) + "L" + FormatPixel(x + 4) + "," +
             FormatPixel(y + 4) + "M" + FormatPixel(x - 4) + "," + FormatPixel(y + 4) + "L" + FormatPixel(x + 4) +
             "," + FormatPixel(y - 4) + "\" " + stroke + " stroke-width=\"1.8\"/>";
    case MarkerShape::kSquare:
      return "<rect x=" + Attr(x - 3.5) + " y=" + Attr(y - 3.5) + " width=\"7\" height=\"7\" " + fill + "/>";
    case MarkerShape::kDiamond:
      return "<path d=\"M" + FormatPixel(x) + "," + FormatPixel(y - 5) + "L" + FormatPixel(x + 5) + "," +
             FormatPixel(y) + "L" + FormatPixel(x) + "," + FormatPixel(y + 5) + "L" + FormatPixel(x - 5) + "," +
             FormatPixel(y) + "Z\" " + fill + "/>";
    case MarkerShape::kDot:
      return "<circle cx=" + Attr(x) + " cy=" + Attr(y) + " r=\"2.5\" " + fill + "/>";
    case MarkerShape::kNone: break;
  }
  return "";
}

std::string SeriesSvg(const Series& s, const std::string& color, const PlotLayout& layout) {
  std::string out;
  if (s.line) {
    const std::string d = LinePath(s, layout);
    if (!d.empty())
      out += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + color + "\" stroke-width=\"1.8\"" +
             (s.dashed ? " stroke-dasharray=\"6 4\"" : "") + " stroke-linejoin=\"round\"/>\n";
  }
  if (s.marker == MarkerShape::kDot) {  // zero-length round-capped strokes: one element for any number of points
    std::string d;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      const double px = layout.x.ToPixel(s.x[i]), py = layout.y.ToPixel(s.y[i]);
      if (std::isfinite(px) && std::isfinite(py)) d.append("M").append(FormatPixel(px)).append(",").append(FormatPixel(py)).append("h0");
    }
    if (!d.empty())
      out += "<path d=\"" + d + "\" stroke=\"" + color + "\" stroke-width=\"5\" stroke-linecap=\"round\" stroke-opacity=\"0.7\"/>\n";
  } else if (s.marker != MarkerShape::kNone)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      const double px = layout.x.ToPixel(s.x[i]), py = layout.y.ToPixel(s.y[i]);
      if (std::isfinite(px) && std::isfinite(py)) out += MarkerSvg(s.marker, px, py, color) + "\n";
    }
  return out;
}

std::string Text(double x, double y, const std::string& text, const std::string& extra) {
  return "<text x=" + Attr(x) + " y=" + Attr(y) + " " + extra + ">" + Escape(text) + "</text>\n";
}

}  // namespace

Series Line(std::string name, std::vector<double> x, std::vector<double> y, std::string color) {
  Series s;
  s.name = std::move(name);
  s.x = std::move(x);
  s.y = std::move(y);
  s.color = std::move(color);
  return s;
}

Series Markers(std::string name, std::vector<double> x, std::vector<double> y, MarkerShape shape, std::string color) {
  Series s = Line(std::move(name), std::move(x), std::move(y), std::move(color));
  s.line = false;
  s.marker = shape;
  return s;
}

const char* PaletteColor(int index) {
  static constexpr const char* kPalette[] = {"#1f5fa8", "#d1495b", "#2a9d5c", "#e08a1e", "#7b4fa0",
                                             "#2bb3c0", "#8c6d46", "#d45fa8", "#5f6b7a", "#a5a617"};
  return kPalette[static_cast<std::size_t>(std::abs(index)) % std::size(kPalette)];
}

PlotLayout ComputeLayout(const Plot& plot) {
  int rows = 0;
  PlaceLegend(plot, &rows);
  const double top = kTitleHeight + rows * kLegendRowHeight + 10.0;
  const double kLeft = Left(plot);
  const double width = plot.width_px - kLeft - kRight, height = plot.height_px - top - kBottom;
  std::vector<double> xs, ys;
  for (const auto& s : plot.series)  // with a given x range, only the points inside it set the y range
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (plot.x_range && !(s.x[i] >= plot.x_range->low && s.x[i] <= plot.x_range->high)) continue;
      xs.push_back(s.x[i]);
      ys.push_back(s.y[i]);
    }
  for (const auto& r : plot.rects) {
    xs.insert(xs.end(), {r.x0, r.x1});
    ys.insert(ys.end(), {r.y0, r.y1});
  }
  AxisRange x = ChooseRange(plot.x_range, plot.x_scale, std::move(xs), plot.vertical_lines);
  AxisRange y = ChooseRange(plot.y_range, plot.y_scale, std::move(ys), plot.horizontal_lines);
  if (plot.equal_aspect && plot.x_scale == AxisScale::kLinear && plot.y_scale == AxisScale::kLinear)
    EqualizeAspect(x, y, width, height);
  return {kLeft, top, width, height, rows, AxisMap(x, plot.x_scale, kLeft, kLeft + width),
          AxisMap(y, plot.y_scale, top + height, top)};
}

std::string RenderSvg(const Plot& plot) {
  const PlotLayout L = ComputeLayout(plot);
  const std::vector<std::string> colors = Colors(plot);
  const double right = L.left + L.width, bottom = L.top + L.height;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" << plot.width_px << "\" height=\""
      << plot.height_px << "\" viewBox=\"0 0 " << plot.width_px << " " << plot.height_px << "\" font-family=\""
      << kFont << "\" font-size=\"12\" role=\"img\" aria-label=\"" << Escape(plot.title) << "\">\n"
      << "<title>" << Escape(plot.title) << "</title>\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << Text(plot.width_px / 2.0, 19.0, plot.title, "text-anchor=\"middle\" font-size=\"14\" font-weight=\"600\"");

  int rows = 0;
  for (const auto& item : PlaceLegend(plot, &rows)) {
    const Series& s = plot.series[item.series];
    const std::string& c = colors[item.series];
    const double cy = item.y + 6.0;
    if (s.line)
      svg << "<line x1=" << Attr(item.x) << " y1=" << Attr(cy) << " x2=" << Attr(item.x + 22) << " y2=" << Attr(cy)
          << " stroke=\"" << c << "\" stroke-width=\"2.2\"" << (s.dashed ? " stroke-dasharray=\"6 4\"" : "")
          << "/>\n";
    svg << MarkerSvg(s.marker, item.x + 11, cy, c) << Text(item.x + 28, cy + 4, s.name, "");
  }

  // Grid and ticks.
  auto ticks = [](const AxisMap& axis) { return MajorTicks(axis.range(), axis.scale()); };
  auto minor = [](const AxisMap& axis) {
    return axis.scale() == AxisScale::kLog10 ? MinorLogTicks(axis.range()) : std::vector<double>{};
  };
  auto tick_step = [](const AxisMap& axis, double value) {
    return axis.scale() == AxisScale::kLog10 ? value : NiceStep(axis.range().low, axis.range().high);
  };
  for (const double v : minor(L.x))
    svg << "<line x1=" << Attr(L.x.ToPixel(v)) << " y1=" << Attr(L.top) << " x2=" << Attr(L.x.ToPixel(v))
        << " y2=" << Attr(bottom) << " stroke=\"#f0f0f0\"/>\n";
  for (const double v : minor(L.y))
    svg << "<line x1=" << Attr(L.left) << " y1=" << Attr(L.y.ToPixel(v)) << " x2=" << Attr(right)
        << " y2=" << Attr(L.y.ToPixel(v)) << " stroke=\"#f0f0f0\"/>\n";
  for (const double v : ticks(L.x)) {
    const double px = L.x.ToPixel(v);
    svg << "<line x1=" << Attr(px) << " y1=" << Attr(L.top) << " x2=" << Attr(px) << " y2=" << Attr(bottom + 4)
        << " stroke=\"#dcdcdc\"/>\n"
        << Text(px, bottom + 17, FormatTick(v, tick_step(L.x, v)), "text-anchor=\"middle\" fill=\"#333\"");
  }
  std::vector<std::pair<double, std::string>> y_ticks = plot.y_tick_labels;
  if (y_ticks.empty())
    for (const double v : ticks(L.y)) y_ticks.emplace_back(v, FormatTick(v, tick_step(L.y, v)));
  for (const auto& [v, label] : y_ticks) {
    const double py = L.y.ToPixel(v);
    if (!std::isfinite(py)) continue;
    svg << "<line x1=" << Attr(L.left - 4) << " y1=" << Attr(py) << " x2=" << Attr(right) << " y2=" << Attr(py)
        << " stroke=\"#dcdcdc\"/>\n"
        << Text(L.left - 7, py + 4, label, "text-anchor=\"end\" fill=\"#333\"");
  }

  // Data, clipped to the plot area by a nested viewport whose user space equals the outer one.
  svg << "<svg x=" << Attr(L.left) << " y=" << Attr(L.top) << " width=" << Attr(L.width) << " height="
      << Attr(L.height) << " viewBox=\"" << FormatPixel(L.left) << " " << FormatPixel(L.top) << " "
      << FormatPixel(L.width) << " " << FormatPixel(L.height) << "\">\n";
  const std::string reference = " stroke=\"#555\" stroke-width=\"1\" stroke-dasharray=\"4 3\"/>\n";
  for (const auto& h : plot.horizontal_lines) {
    const double py = L.y.ToPixel(h.value);
    if (!std::isfinite(py)) continue;
    svg << "<line x1=" << Attr(L.left) << " y1=" << Attr(py) << " x2=" << Attr(right) << " y2=" << Attr(py)
        << reference << Text(right - 4, py - 4, h.label, "text-anchor=\"end\" fill=\"#555\" font-size=\"11\"");
  }
  for (const auto& v : plot.vertical_lines) {
    const double px = L.x.ToPixel(v.value);
    if (!std::isfinite(px)) continue;
    svg << "<line x1=" << Attr(px) << " y1=" << Attr(L.top) << " x2=" << Attr(px) << " y2=" << Attr(bottom)
        << reference << Text(px + 4, L.top + 13, v.label, "fill=\"#555\" font-size=\"11\"");
  }
  for (const auto& r : plot.rects) {
    const double x0 = L.x.ToPixel(r.x0), x1 = L.x.ToPixel(r.x1), y0 = L.y.ToPixel(r.y0), y1 = L.y.ToPixel(r.y1);
    if (!std::isfinite(x0) || !std::isfinite(x1) || !std::isfinite(y0) || !std::isfinite(y1)) continue;
    svg << "<rect x=" << Attr(std::min(x0, x1)) << " y=" << Attr(std::min(y0, y1)) << " width=" << Attr(std::abs(x1 - x0))
        << " height=" << Attr(std::abs(y1 - y0)) << " fill=\"" << r.color << "\">"
        << (r.tooltip.empty() ? "" : "<title>" + Escape(r.tooltip) + "</title>") << "</rect>\n";
  }
  for (std::size_t i = 0; i < plot.series.size(); ++i) svg << SeriesSvg(plot.series[i], colors[i], L);
  svg << "</svg>\n";

  svg << "<rect x=" << Attr(L.left) << " y=" << Attr(L.top) << " width=" << Attr(L.width) << " height="
      << Attr(L.height) << " fill=\"none\" stroke=\"#888\"/>\n"
      << Text(L.left + L.width / 2, plot.height_px - 8.0, plot.x_label, "text-anchor=\"middle\"")
      << "<text transform=\"translate(16," << FormatPixel(L.top + L.height / 2) << ") rotate(-90)\" "
      << "text-anchor=\"middle\">" << Escape(plot.y_label) << "</text>\n</svg>\n";
  return svg.str();
}

}  // namespace dctsync::reports::html
