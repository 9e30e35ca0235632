#pragma once
// Markdown building blocks: number formatting and pipe tables.

#include <string>
#include <vector>

namespace dctsync::reports {

/// Formats a number with `digits` significant digits ("3.74e+04", "0.0193").
std::string FormatSignificant(double value, int digits);

/// Formats numbers as "[a, b, c]" with 6 significant digits.
std::string FormatVector(const std::vector<double>& values);

/// A Markdown pipe table built row by row.
class MarkdownTable {
 public:
  /// Creates a table with these column headers.
  explicit MarkdownTable(std::vector<std::string> headers) : headers_(std::move(headers)) {}
  /// Appends a row; it must have as many cells as there are headers.
  void Row(std::vector<std::string> cells);
  /// Returns the table as Markdown text, one line per row.
  std::string Render() const;

 private:
  std::vector<std::string> headers_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace dctsync::reports
