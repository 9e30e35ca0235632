#pragma once
// Numbers as people read them in reports and on plot axes.

#include <optional>
#include <string>

namespace dctsync::reports::html {

/// Formats a value with `digits` significant digits ("3.135e+04", "0.0193"); "—" when absent or not finite.
std::string FormatValue(std::optional<double> value, int digits = 4);

/// Formats an axis tick at `value` on a grid of spacing `step`: just enough decimals, no "-0".
std::string FormatTick(double value, double step);

/// Formats an SVG coordinate with two decimals.
std::string FormatPixel(double pixel);

}  // namespace dctsync::reports::html
