#include "reports/html/json_sections.hpp"

#include <algorithm>

#include "reports/html/json_values.hpp"
#include "sim/config/input_error.hpp"

namespace dctsync::reports::html {
namespace {

using config::Json;

constexpr std::size_t kMaxRows = 300;

bool IsRecordArray(const Json& v) {
  return v.is_array() && !v.empty() && std::all_of(v.begin(), v.end(), [](const Json& e) { return e.is_object(); });
}

Cell ValueCell(const std::string& key, const Json& value) {
  std::string css = VerdictClass(key, value);
  if (css.empty() && value.is_number()) css = "num";
  return Cell(CellText(value), css);
}

void AddRecords(HtmlPage& page, const Json& records) {
  std::vector<std::string> columns;
  for (const auto& r : records)
    for (const auto& [key, value] : r.items())
      if (std::find(columns.begin(), columns.end(), key) == columns.end()) columns.push_back(key);
  std::vector<std::vector<Cell>> rows;
  for (const auto& r : records) {
    if (rows.size() == kMaxRows) break;
    std::vector<Cell> row;
    for (const auto& c : columns) row.push_back(r.contains(c) ? ValueCell(c, r.at(c)) : Cell(""));
    rows.push_back(std::move(row));
  }
  page.Table(columns, rows);
  if (records.size() > kMaxRows)
    page.Paragraph("First " + std::to_string(kMaxRows) + " of " + std::to_string(records.size()) + " rows shown.");
}

void AddObject(HtmlPage& page, const Json& object, const std::string& prefix, int level) {
  std::vector<std::vector<Cell>> scalars;
  for (const auto& [key, value] : object.items())
    if (!value.is_object() && !IsRecordArray(value) && key != "config" && key != "dctsync_version")
      scalars.push_back({key, ValueCell(key, value)});
  if (!scalars.empty()) page.Table({"field", "value"}, scalars);
  for (const auto& [key, value] : object.items()) {
    if (key == "config") continue;
    if (IsRecordArray(value)) {
      page.Heading(prefix + key, level);
      AddRecords(page, value);
    } else if (value.is_object() && !value.empty()) {
      page.Heading(prefix + key, level);
      AddObject(page, value, prefix + key + ".", level);
    }
  }
}

}  // namespace

std::string VerdictClass(const std::string& key, const Json& value) {
  static const char* const kVerdictKeys[] = {"pass", "all_pass", "engaged", "all_engaged", "closed_loop_stable"};
  if (value.is_boolean() && std::find(std::begin(kVerdictKeys), std::end(kVerdictKeys), key) != std::end(kVerdictKeys))
    return value.get<bool>() ? "pass" : "fail";
  if (key != "status" || !value.is_string()) return "";
  static const char* const kFailures[] = {"failed", "diverged", "error", "unstable", "not_engaged"};
  const std::string status = value.get<std::string>();
  if (status == "ok") return "pass";
  if (std::find(std::begin(kFailures), std::end(kFailures), status) != std::end(kFailures)) return "fail";
  return "";
}

void AddJsonSections(HtmlPage& page, const Json& document, const std::string& file, int level) {
  if (!document.is_object()) throw config::InputError(file + ": expected a JSON object at the top level");
  AddObject(page, document, "", level);
}

}  // namespace dctsync::reports::html
