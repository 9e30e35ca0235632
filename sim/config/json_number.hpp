#pragma once
// Numbers in JSON output: JSON has no NaN or infinity, so a missing or non-finite value is null.

#include <cmath>

#include "sim/config/fields.hpp"

namespace dctsync::config {

/// Returns `value` as JSON, or null when it is NaN or infinite (an event that did not happen).
inline Json NumberOrNull(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

}  // namespace dctsync::config
