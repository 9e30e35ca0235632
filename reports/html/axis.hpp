#pragma once
// Plot axes: automatic ranges, "nice" tick values and the map from data to pixels.

#include <vector>

namespace dctsync::reports::html {

/// Linear axis or base-10 logarithmic axis (which ignores values <= 0).
enum class AxisScale { kLinear, kLog10 };

/// A closed data interval [low, high] shown on an axis.
struct AxisRange {
  double low = 0.0;
  double high = 1.0;
};

/// Returns the tick spacing 1, 2, 2.5 or 5 × 10^k giving about `target_count` ticks over [low, high].
double NiceStep(double low, double high, int target_count = 6);

/// Returns the range covering the finite (for log: positive) values, widened to whole ticks
/// (linear) or whole decades (log); [0, 1] (log: [1, 10]) when there are none.
AxisRange AutoRange(const std::vector<double>& values, AxisScale scale);

/// Returns the major tick values inside `range`: multiples of NiceStep (linear) or decades (log,
/// every n-th decade when there are more than ten).
std::vector<double> MajorTicks(const AxisRange& range, AxisScale scale);

/// Returns 2·10^k … 9·10^k inside a log `range` spanning at most six decades, else nothing.
std::vector<double> MinorLogTicks(const AxisRange& range);

/// Maps data values on one axis to pixel coordinates (pixel_low is where range.low lands).
class AxisMap {
 public:
  /// Creates the map of `range` on `scale` onto the pixel interval [pixel_low, pixel_high].
  AxisMap(AxisRange range, AxisScale scale, double pixel_low, double pixel_high);
  /// Returns the pixel coordinate of `value` (NaN when it cannot be shown, e.g. <= 0 on a log axis).
  double ToPixel(double value) const;
  /// Returns the shown data range.
  const AxisRange& range() const { return range_; }
  /// Returns the axis scale.
  AxisScale scale() const { return scale_; }

 private:
  AxisRange range_;
  AxisScale scale_;
  double pixel_low_, pixel_high_;
};

}  // namespace dctsync::reports::html
