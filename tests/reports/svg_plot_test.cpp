// The SVG plot writer: data-to-pixel maps, log axes, nice ticks, escaping, gaps at NaN.

#include "reports/html/svg_plot.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "reports/html/escape.hpp"
#include "reports/html/number_format.hpp"

namespace dctsync::reports::html {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(AxisMap, LinearEndsAndMidpoint) {
  const AxisMap y({-10.0, 30.0}, AxisScale::kLinear, 300.0, 100.0);  // screen y grows downwards
  EXPECT_DOUBLE_EQ(y.ToPixel(-10.0), 300.0);
  EXPECT_DOUBLE_EQ(y.ToPixel(30.0), 100.0);
  EXPECT_DOUBLE_EQ(y.ToPixel(10.0), 200.0);
}

TEST(AxisMap, LogDecadesAreEvenlySpacedAndNonPositiveIsNotShown) {
  const AxisMap x({1.0, 1000.0}, AxisScale::kLog10, 0.0, 300.0);
  EXPECT_DOUBLE_EQ(x.ToPixel(10.0), 100.0);
  EXPECT_DOUBLE_EQ(x.ToPixel(100.0), 200.0);
  EXPECT_NEAR(x.ToPixel(std::sqrt(10.0)), 50.0, 1e-9);
  EXPECT_TRUE(std::isnan(x.ToPixel(0.0)));
  EXPECT_TRUE(std::isnan(x.ToPixel(-5.0)));
}

TEST(NiceTicks, StepsAreOneTwoTwoAndAHalfOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(NiceStep(0.0, 10.0), 2.0);
  EXPECT_DOUBLE_EQ(NiceStep(0.0, 1.0), 0.2);
  EXPECT_DOUBLE_EQ(NiceStep(0.0, 12.5), 2.5);
  EXPECT_DOUBLE_EQ(NiceStep(0.0, 4.6e4), 1e4);
  const AxisRange r = AutoRange({0.13, 0.87, kNaN}, AxisScale::kLinear);
  EXPECT_DOUBLE_EQ(r.low, 0.0);
  EXPECT_NEAR(r.high, 1.0, 1e-12);
  const std::vector<double> ticks = MajorTicks(r, AxisScale::kLinear);
  ASSERT_EQ(ticks.size(), 6u);
  EXPECT_NEAR(ticks[3], 0.6, 1e-12);
  EXPECT_EQ(FormatTick(ticks[3], 0.2), "0.6");
  EXPECT_EQ(FormatTick(2.5, 2.5), "2.5");
  EXPECT_EQ(FormatTick(-1e-17, 0.25), "0.00");
  EXPECT_EQ(FormatTick(20000.0, 5000.0), "20000");
  EXPECT_EQ(FormatTick(3e5, 1e5), "3e+05");
}

// Found by the design property test (trial 1358 of 3000, a design.html plot): on a range far
// narrower than its distance from 0, k += 1 no longer changed the tick index and the loop only
// ended when memory did.
TEST(NiceTicks, NarrowRangeFarFromZeroOrNonFiniteGetsItsEnds) {
  const std::vector<double> far = MajorTicks({1e20, 1e20 + 1e4}, AxisScale::kLinear);
  EXPECT_EQ(far, (std::vector<double>{1e20, 1e20 + 1e4}));
  EXPECT_EQ(MajorTicks({0.0, INFINITY}, AxisScale::kLinear), (std::vector<double>{0.0}));
  EXPECT_EQ(MajorTicks({2.0, 2.0}, AxisScale::kLinear), (std::vector<double>{2.0}));
}

TEST(NiceTicks, LogRangeIsWholeDecadesAndIgnoresNonPositiveValues) {
  const AxisRange r = AutoRange({0.0, -3.0, 2.0, 800.0}, AxisScale::kLog10);
  EXPECT_DOUBLE_EQ(r.low, 1.0);
  EXPECT_DOUBLE_EQ(r.high, 1000.0);
  EXPECT_EQ(MajorTicks(r, AxisScale::kLog10), (std::vector<double>{1.0, 10.0, 100.0, 1000.0}));
  EXPECT_EQ(MinorLogTicks(r).size(), 24u);
  EXPECT_EQ(FormatTick(0.01, 0.01), "0.01");
}

TEST(NiceTicks, SingleValueAndEmptyDataGetAUsableRange) {
  const AxisRange one = AutoRange({5.0}, AxisScale::kLinear);
  EXPECT_LT(one.low, 5.0);
  EXPECT_GT(one.high, 5.0);
  const AxisRange none = AutoRange({kNaN}, AxisScale::kLinear);
  EXPECT_DOUBLE_EQ(none.low, 0.0);
  EXPECT_DOUBLE_EQ(none.high, 1.0);
}

TEST(RenderSvg, KnownPointLandsAtItsPixelCoordinates) {
  Plot plot;
  plot.x_range = AxisRange{0.0, 10.0};
  plot.y_range = AxisRange{0.0, 100.0};
  plot.series.push_back(Markers("p", {2.5}, {75.0}, MarkerShape::kCircle));
  const PlotLayout layout = ComputeLayout(plot);
  const double px = layout.left + 0.25 * layout.width, py = layout.top + 0.25 * layout.height;
  EXPECT_DOUBLE_EQ(layout.x.ToPixel(2.5), px);
  EXPECT_DOUBLE_EQ(layout.y.ToPixel(75.0), py);
  const std::string svg = RenderSvg(plot);
  EXPECT_NE(svg.find("cx=\"" + FormatPixel(px) + "\" cy=\"" + FormatPixel(py) + "\""), std::string::npos) << svg;
}

TEST(RenderSvg, LogAxisPlacesDecadeTicksEvenly) {
  Plot plot;
  plot.x_scale = AxisScale::kLog10;
  plot.series.push_back(Line("L", {1.0, 10.0, 100.0}, {0.0, 1.0, 2.0}));
  const PlotLayout layout = ComputeLayout(plot);
  EXPECT_DOUBLE_EQ(layout.x.range().low, 1.0);
  EXPECT_DOUBLE_EQ(layout.x.range().high, 100.0);
  const std::string svg = RenderSvg(plot);
  const std::string mid = FormatPixel(layout.left + layout.width / 2);
  EXPECT_NE(svg.find("L" + mid + ","), std::string::npos);  // the point at x = 10 is mid-axis
  EXPECT_NE(svg.find(">10</text>"), std::string::npos);
  EXPECT_NE(svg.find(">100</text>"), std::string::npos);
}

TEST(RenderSvg, NaNBreaksTheLineIntoPieces) {
  Plot plot;
  plot.series.push_back(Line("s", {0, 1, 2, 3, 4, 5}, {0, 1, kNaN, 3, 4, 5}));
  const std::string svg = RenderSvg(plot);
  const auto at = svg.find("<path d=\"M");
  ASSERT_NE(at, std::string::npos);
  const std::string d = svg.substr(at, svg.find('"', at + 9) - at);
  EXPECT_EQ(Count(d, "M"), 2) << d;
  EXPECT_EQ(Count(d, "L"), 3) << d;
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

TEST(RenderSvg, EscapesTitlesLabelsAndSeriesNames) {
  Plot plot;
  plot.title = "a<b & \"c\">";
  plot.x_label = "x <&>";
  plot.y_label = "y \"q\"";
  plot.series.push_back(Line("<script>", {0, 1}, {0, 1}));
  plot.horizontal_lines.push_back({0.5, "ref & <line>"});
  const std::string svg = RenderSvg(plot);
  EXPECT_EQ(svg.find("<script>"), std::string::npos);
  EXPECT_EQ(svg.find("a<b"), std::string::npos);
  EXPECT_NE(svg.find("a&lt;b &amp; &quot;c&quot;&gt;"), std::string::npos);
  EXPECT_NE(svg.find("x &lt;&amp;&gt;"), std::string::npos);
  EXPECT_NE(svg.find("y &quot;q&quot;"), std::string::npos);
  EXPECT_NE(svg.find("&lt;script&gt;"), std::string::npos);
  EXPECT_NE(svg.find("ref &amp; &lt;line&gt;"), std::string::npos);
  EXPECT_EQ(Escape("<&>\"'"), "&lt;&amp;&gt;&quot;&#39;");
}

TEST(RenderSvg, LegendListsEachNamedSeriesOnce) {
  Plot plot;
  plot.series.push_back(Line("branch", {0, 1}, {0, 1}));
  plot.series.push_back(Line("branch", {0, 1}, {1, 0}));
  plot.series.push_back(Line("", {0, 1}, {0.5, 0.5}));
  plot.series.push_back(Markers("poles", {0.5}, {0.5}, MarkerShape::kCross));
  const std::string svg = RenderSvg(plot);
  EXPECT_EQ(Count(svg, ">branch</text>"), 1);
  EXPECT_EQ(Count(svg, ">poles</text>"), 1);
}

TEST(RenderSvg, EqualAspectGivesBothAxesTheSameScale) {
  Plot plot;
  plot.equal_aspect = true;
  plot.x_range = plot.y_range = AxisRange{-1.0, 1.0};
  plot.series.push_back(Line("circle", {-1, 1}, {0, 0}));
  const PlotLayout L = ComputeLayout(plot);
  const double x_unit = L.x.ToPixel(1.0) - L.x.ToPixel(0.0), y_unit = L.y.ToPixel(0.0) - L.y.ToPixel(1.0);
  EXPECT_NEAR(x_unit, y_unit, 1e-9);
}

}  // namespace
}  // namespace dctsync::reports::html
