#include "sim/config/rule.hpp"

#include "sim/config/format.hpp"

namespace dctsync::config {

bool Rule::Admits(double value) const {
  if (!std::isfinite(value)) return false;
  if (lower && (lower_inclusive ? value < *lower : value <= *lower)) return false;
  if (upper && (upper_inclusive ? value > *upper : value >= *upper)) return false;
  return true;
}

std::string Rule::Describe() const {
  std::string lo = lower ? std::string(lower_inclusive ? ">= " : "> ") + FormatNumber(*lower) : "";
  std::string hi = upper ? std::string(upper_inclusive ? "<= " : "< ") + FormatNumber(*upper) : "";
  if (lower && upper) return "must be finite, " + lo + " and " + hi;
  if (lower) return "must be " + lo;
  if (upper) return "must be " + hi;
  return "must be finite";
}

}  // namespace dctsync::config
