#pragma once
// Reading CSV result files (trace.csv, results.csv) for reports.

#include <optional>
#include <string>
#include <vector>

namespace dctsync::reports::html {

/// A CSV file as text cells: one header row and rows of the header's width.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// Returns the index of the column named `name`, or nullopt.
  std::optional<std::size_t> Column(const std::string& name) const;
  /// Returns a column as numbers (NaN where a cell is empty or not a number).
  std::vector<double> Numbers(std::size_t column) const;
  /// Returns true when every non-empty cell of the column is a number.
  bool IsNumeric(std::size_t column) const;
};

/// Parses CSV text with RFC 4180 quoting; throws config::InputError naming `file` and the line
/// for an empty file, an unterminated quote or a row whose width differs from the header.
CsvTable ParseCsv(const std::string& text, const std::string& file);

/// Returns the cell as a number, or nullopt when it is empty or not entirely a number.
std::optional<double> ParseNumber(const std::string& cell);

}  // namespace dctsync::reports::html
