#pragma once
// The plots of a sweep study: histograms, scatter against an axis, heat maps of two-axis grids
// (with level lines such as the 6 dB / 45° margin contours) and the tornado chart.

#include <string>
#include <vector>

#include "reports/html/svg_plot.hpp"

namespace dctsync::reports {

/// Returns the histogram of the finite `values` (about √n bins, 5 to 40).
html::Plot Histogram(const std::string& title, const std::vector<double>& values);

/// One named group of points of a scatter plot.
struct PointGroup {
  std::string name;
  std::vector<double> x, y;
};

/// Returns a scatter plot, one colour per group.
html::Plot Scatter(const std::string& title, const std::string& x_label, const std::string& y_label,
                   const std::vector<PointGroup>& groups);

/// A level line drawn over a heat map.
struct Level {
  std::vector<std::vector<double>> z;  // the field whose level is drawn (same grid), e.g. the phase margin
  double value = 0.0;
  std::string name;  // legend text, e.g. "PM = 45°"
  bool dashed = false;
};

/// Returns the heat map of z[i][j] at (x[i], y[j]) (sorted, distinct) on a blue-to-yellow scale
/// with `levels` drawn over it; `caption` receives the colour scale's meaning.
html::Plot HeatMap(const std::string& title, const std::string& x_label, const std::string& y_label,
                   const std::vector<double>& x, const std::vector<double>& y, const std::vector<std::vector<double>>& z,
                   const std::vector<Level>& levels, std::string* caption);

/// One bar pair of a tornado chart: the metric with the axis at its low and at its high end.
struct TornadoBar {
  std::string axis;
  double low = 0.0, high = 0.0;
};

/// Returns the tornado chart of one metric around its `nominal` value, the widest swing on top.
html::Plot Tornado(const std::string& metric, double nominal, std::vector<TornadoBar> bars);

}  // namespace dctsync::reports
