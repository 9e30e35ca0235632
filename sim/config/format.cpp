#include "sim/config/format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace dctsync::config {

std::string ShortestNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];  // the longest shortest double, "-2.2250738585072014e-308", has 24 characters
  const auto written = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, written.ptr);
}

std::string FormatNumber(double value, int significant_digits) {
  if (!std::isfinite(value)) return ShortestNumber(value);
  const int digits = std::clamp(significant_digits, 1, 17);
  char buffer[48];  // "%.*e" rounds to the digits; parsing it back gives the nearest double to that decimal
  std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, value);
  const double rounded = std::strtod(buffer, nullptr);
  // The shortest digits of the rounded value (at most `digits`), laid out as "%.<digits>g" lays
  // them out: fixed unless the exponent is below -4 or at least `digits`.
  char* end = std::to_chars(buffer, buffer + sizeof buffer, rounded, std::chars_format::scientific).ptr;
  const char* e = std::find(static_cast<const char*>(buffer), static_cast<const char*>(end), 'e');
  const int shortest = static_cast<int>(std::count_if(static_cast<const char*>(buffer), e, [](char c) { return c >= '0' && c <= '9'; }));
  int exponent = 0;
  std::from_chars(e + 1 + (e[1] == '+'), end, exponent);
  if (exponent < -4 || exponent >= digits)
    end = std::to_chars(buffer, buffer + sizeof buffer, rounded, std::chars_format::scientific, shortest - 1).ptr;
  else
    end = std::to_chars(buffer, buffer + sizeof buffer, rounded, std::chars_format::fixed, std::max(0, shortest - 1 - exponent)).ptr;
  return std::string(buffer, end);
}

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string ClosestName(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(3, word.size() / 3) + 1;
  for (const auto& candidate : candidates) {
    const std::size_t d = EditDistance(word, candidate);
    if (d < best_distance) best_distance = d, best = candidate;
  }
  return best;
}

std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string best = ClosestName(word, candidates);
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

}  // namespace dctsync::config
