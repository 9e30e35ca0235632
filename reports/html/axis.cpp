#include "reports/html/axis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dctsync::reports::html {

double NiceStep(double low, double high, int target_count) {
  const double raw = std::abs(high - low) / std::max(1, target_count - 1);
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double nice : {1.0, 2.0, 2.5, 5.0})
    if (raw <= nice * decade * (1.0 + 1e-9)) return nice * decade;
  return 10.0 * decade;
}

AxisRange AutoRange(const std::vector<double>& values, AxisScale scale) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const double v : values) {
    if (!std::isfinite(v) || (scale == AxisScale::kLog10 && v <= 0.0)) continue;
    low = std::min(low, v);
    high = std::max(high, v);
  }
  if (scale == AxisScale::kLog10) {
    if (low > high) return {1.0, 10.0};
    double lo = std::floor(std::log10(low) + 1e-9), hi = std::ceil(std::log10(high) - 1e-9);
    if (hi <= lo) hi = lo + 1.0;
    return {std::pow(10.0, lo), std::pow(10.0, hi)};
  }
  if (low > high) return {0.0, 1.0};
  if (high - low <= 1e-12 * std::max(std::abs(low), std::abs(high))) {  // one value: centre it
    const double half = low == 0.0 ? 1.0 : 0.1 * std::abs(low);
    low -= half;
    high += half;
  }
  const double step = NiceStep(low, high);
  return {std::floor(low / step + 1e-9) * step, std::ceil(high / step - 1e-9) * step};
}

std::vector<double> MajorTicks(const AxisRange& range, AxisScale scale) {
  std::vector<double> ticks;
  if (scale == AxisScale::kLog10) {
    const int lo = static_cast<int>(std::ceil(std::log10(range.low) - 1e-9));
    const int hi = static_cast<int>(std::floor(std::log10(range.high) + 1e-9));
    const int every = std::max(1, (hi - lo + 9) / 10);
    for (int e = lo; e <= hi; e += every) ticks.push_back(std::pow(10.0, e));
    return ticks;
  }
  const double step = NiceStep(range.low, range.high);
  const double span = range.high - range.low;
  // Tick indices must stay exact integers (|low/step| < 2^53): a range far narrower than its
  // distance from 0, or not finite, gets its two ends as ticks instead.
  if (!std::isfinite(span) || !(span > 0.0) || !(std::max(std::abs(range.low), std::abs(range.high)) / step < 1e15)) {
    if (std::isfinite(range.low)) ticks.push_back(range.low);
    if (std::isfinite(range.high) && range.high != range.low) ticks.push_back(range.high);
    return ticks;
  }
  for (double k = std::ceil(range.low / step - 1e-9); k * step <= range.high + 1e-9 * span; k += 1.0)
    ticks.push_back(k * step);
  return ticks;
}

std::vector<double> MinorLogTicks(const AxisRange& range) {
  std::vector<double> ticks;
  const int lo = static_cast<int>(std::floor(std::log10(range.low)));
  const int hi = static_cast<int>(std::ceil(std::log10(range.high)));
  if (hi - lo > 6) return ticks;
  for (int e = lo; e < hi; ++e)
    for (int m = 2; m <= 9; ++m) {
      const double v = m * std::pow(10.0, e);
      if (v > range.low && v < range.high) ticks.push_back(v);
    }
  return ticks;
}

AxisMap::AxisMap(AxisRange range, AxisScale scale, double pixel_low, double pixel_high)
    : range_(range), scale_(scale), pixel_low_(pixel_low), pixel_high_(pixel_high) {}

double AxisMap::ToPixel(double value) const {
  double a = range_.low, b = range_.high, v = value;
  if (scale_ == AxisScale::kLog10) {
    if (!(value > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    a = std::log10(a);
    b = std::log10(b);
    v = std::log10(v);
  }
  return pixel_low_ + (v - a) / (b - a) * (pixel_high_ - pixel_low_);
}

}  // namespace dctsync::reports::html
