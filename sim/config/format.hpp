#pragma once
// Number formatting and name suggestions shared by configuration error messages.

#include <string>
#include <vector>

namespace dctsync::config {

/// Formats a number in the shortest form that parses back to the same double ("0.6", not
/// "0.59999999999999998"; "1e-05", "inf", "nan"): the number format of CSV and JSON files.
std::string ShortestNumber(double value);

/// Formats a number for a message as "%.<significant_digits>g" (1..17) without digits the double
/// does not need ("0.0005", "-0.4", "1e-05"; FormatNumber(1181.915813, 4) is "1182").
std::string FormatNumber(double value, int significant_digits = 10);

/// Returns the Levenshtein distance between `a` and `b` (insertions, deletions, substitutions).
std::size_t EditDistance(const std::string& a, const std::string& b);

/// Returns the candidate closest to `word` by edit distance, or "" when none is close.
std::string ClosestName(const std::string& word, const std::vector<std::string>& candidates);

/// Returns " (did you mean 'x'?)" for the closest candidate, or "" when none is close.
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace dctsync::config
