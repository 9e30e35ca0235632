#pragma once
// Reading result-file JSON for reports: optional numbers, number arrays, cell text.

#include <optional>
#include <string>
#include <vector>

#include "sim/config/config.hpp"

namespace dctsync::reports::html {

/// Returns the number, or nullopt for null; throws nlohmann's type_error for any other type.
std::optional<double> OptionalNumber(const config::Json& value);

/// Returns an array of numbers with null as NaN; throws nlohmann's type_error otherwise.
std::vector<double> NumberArray(const config::Json& value);

/// Returns the value as table text: numbers with 4 significant digits, true/false as "yes"/"no",
/// null as "—", strings as they are, arrays as [a, b, …] of these, objects as compact JSON.
std::string CellText(const config::Json& value);

}  // namespace dctsync::reports::html
