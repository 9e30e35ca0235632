#include "reports/io/markdown.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace dctsync::reports {

std::string FormatSignificant(double value, int digits) {
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

std::string FormatVector(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out += ", ";
    out += FormatSignificant(values[i], 6);
  }
  return out + "]";
}

void MarkdownTable::Row(std::vector<std::string> cells) {
  if (cells.size() != headers_.size()) throw std::logic_error("MarkdownTable: row width differs from the header");
  rows_.push_back(std::move(cells));
}

std::string MarkdownTable::Render() const {
  auto line = [](const std::vector<std::string>& cells) {
    std::string out = "|";
    for (const auto& c : cells) {
      std::string escaped;  // a '|' inside a cell would end it
      for (char ch : c) escaped += ch == '|' ? std::string("\\|") : std::string(1, ch);
      out += " " + escaped + " |";
    }
    return out + "\n";
  };
  std::string out = line(headers_) + "|";
  for (std::size_t i = 0; i < headers_.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& row : rows_) out += line(row);
  return out;
}

}  // namespace dctsync::reports
