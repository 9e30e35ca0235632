#include "reports/html/json_values.hpp"

#include <cmath>
#include <limits>

#include "reports/html/number_format.hpp"

namespace dctsync::reports::html {

std::optional<double> OptionalNumber(const config::Json& value) {
  if (value.is_null()) return std::nullopt;
  return value.get<double>();
}

std::vector<double> NumberArray(const config::Json& value) {
  std::vector<double> out;
  for (const auto& v : value.get_ref<const config::Json::array_t&>())
    out.push_back(OptionalNumber(v).value_or(std::numeric_limits<double>::quiet_NaN()));
  return out;
}

std::string CellText(const config::Json& value) {
  if (value.is_null()) return "—";
  if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
  if (value.is_number_integer() || value.is_number_unsigned()) return value.dump();
  if (value.is_number()) return FormatValue(value.get<double>());
  if (value.is_string()) return value.get<std::string>();
  if (value.is_array()) {  // e.g. an interval [lo, hi], each end as its own cell would show it
    std::string out = "[";
    for (std::size_t i = 0; i < value.size(); ++i) out += (i ? ", " : "") + CellText(value[i]);
    return out + "]";
  }
  return value.dump();
}

}  // namespace dctsync::reports::html
