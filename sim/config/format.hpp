#pragma once
// Number formatting and name suggestions shared by configuration error messages.

#include <string>
#include <vector>

namespace dctsync::config {

/// Formats a number compactly with up to 10 significant digits ("0.003125", "-0.4", "inf").
std::string FormatNumber(double value);

/// Returns the Levenshtein distance between `a` and `b` (insertions, deletions, substitutions).
std::size_t EditDistance(const std::string& a, const std::string& b);

/// Returns the candidate closest to `word` by edit distance, or "" when none is close.
std::string ClosestName(const std::string& word, const std::vector<std::string>& candidates);

/// Returns " (did you mean 'x'?)" for the closest candidate, or "" when none is close.
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace dctsync::config
