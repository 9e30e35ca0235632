#include "reports/html/csv_table.hpp"

#include <cstdlib>
#include <limits>

#include "sim/config/input_error.hpp"

namespace dctsync::reports::html {

std::optional<std::size_t> CsvTable::Column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return std::nullopt;
}

std::vector<double> CsvTable::Numbers(std::size_t column) const {
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& row : rows) out.push_back(ParseNumber(row[column]).value_or(std::numeric_limits<double>::quiet_NaN()));
  return out;
}

bool CsvTable::IsNumeric(std::size_t column) const {
  for (const auto& row : rows)
    if (!row[column].empty() && !ParseNumber(row[column])) return false;
  return true;
}

std::optional<double> ParseNumber(const std::string& cell) {
  if (cell.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size()) return std::nullopt;
  return v;
}

CsvTable ParseCsv(const std::string& text, const std::string& file) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, field_started = false;
  int line = 1;
  auto end_field = [&] {
    record.push_back(std::move(field));
    field.clear();
    field_started = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
    } else if (c == '"' && !field_started) {
      quoted = field_started = true;
    } else if (c == ',') {
      end_field();
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      end_field();
      records.push_back(std::move(record));
      record.clear();
      ++line;
    } else {
      field += c;
      field_started = true;
    }
  }
  if (quoted) throw config::InputError(file + ": line " + std::to_string(line) + ": unterminated quoted field");
  if (field_started || !record.empty()) {
    end_field();
    records.push_back(std::move(record));
  }
  if (records.empty() || (records.front().size() == 1 && records.front().front().empty()))
    throw config::InputError(file + ": empty file; expected a header row");
  CsvTable table{std::move(records.front()), {}};
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() == 1 && records[r].front().empty()) continue;  // blank line
    if (records[r].size() != table.header.size())
      throw config::InputError(file + ": line " + std::to_string(r + 1) + " has " + std::to_string(records[r].size()) +
                               " fields; the header has " + std::to_string(table.header.size()));
    table.rows.push_back(std::move(records[r]));
  }
  return table;
}

}  // namespace dctsync::reports::html
