#include "reports/html/number_format.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>

namespace dctsync::reports::html {

std::string FormatValue(std::optional<double> value, int digits) {
  if (!value || !std::isfinite(*value)) return "—";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, *value);
  return buffer;
}

std::string FormatTick(double value, double step) {
  if (std::abs(value) < 1e-9 * std::abs(step)) value = 0.0;  // rounding residue of the tick grid
  const double magnitude = std::max(std::abs(value), std::abs(step));
  char buffer[48];
  if (magnitude >= 1e5 || magnitude < 1e-4) {
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
  } else {
    int decimals = 0;  // the fewest that write the step exactly (2.5 needs one, 0.25 two)
    for (double scaled = std::abs(step); decimals < 8 && std::abs(scaled - std::round(scaled)) > 1e-6 * scaled;
         scaled *= 10.0)
      ++decimals;
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  }
  return buffer;
}

std::string FormatPixel(double pixel) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", pixel);
  return buffer;
}

}  // namespace dctsync::reports::html
