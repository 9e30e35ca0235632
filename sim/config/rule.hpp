#pragma once
// Value rules of numeric configuration fields: finiteness and optional (in)clusive bounds.

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>

namespace dctsync::config {

/// A numeric field's admissible set: always finite, optionally bounded below and above; a list
/// field also has at most `max_count` elements.
struct Rule {
  std::optional<double> lower;
  bool lower_inclusive = true;
  std::optional<double> upper;
  bool upper_inclusive = true;
  std::size_t max_count = std::numeric_limits<std::size_t>::max();

  /// Returns true when `value` is finite and within the bounds.
  bool Admits(double value) const;
  /// Describes the rule for error messages, e.g. "must be > 0".
  std::string Describe() const;

  static Rule Any() { return {}; }
  static Rule Positive() { return {0.0, false, std::nullopt, true}; }
  static Rule NonNegative() { return {0.0, true, std::nullopt, true}; }
  static Rule AtLeast(double v) { return {v, true, std::nullopt, true}; }
  static Rule Between(double lo, double hi) { return {lo, true, hi, true}; }
  static Rule Above(double lo, double hi) { return {lo, false, hi, true}; }  // lo < x <= hi
  static Rule Open(double lo, double hi) { return {lo, false, hi, false}; }  // lo < x < hi
  static Rule Fraction() { return {0.0, true, 1.0, false}; }                  // 0 <= x < 1
  /// Returns this rule for a list of at most `n` elements.
  Rule AtMostElements(std::size_t n) const {
    Rule r = *this;
    r.max_count = n;
    return r;
  }
};

}  // namespace dctsync::config
