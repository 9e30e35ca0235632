#include "reports/html/index_page.hpp"

#include <algorithm>
#include <functional>

#include "reports/design/design_html.hpp"
#include "reports/html/csv_table.hpp"
#include "reports/html/html_page.hpp"
#include "reports/html/json_sections.hpp"
#include "reports/html/sweep_section.hpp"
#include "reports/html/trace_section.hpp"
#include "reports/tune/tune_comparison.hpp"
#include "reports/tune/tune_html.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/config/input_error.hpp"
#include "sim/config/input_limits.hpp"

namespace dctsync::reports::html {
namespace {

using config::Json;

/// A result file the index knows, its section heading and how its content is added.
struct ResultKind {
  const char* file;
  const char* heading;
  std::function<void(HtmlPage&, const std::string& text, const std::string& path)> add;
};

// Companions of the result files (the same content in other formats) and our own outputs.
constexpr const char* kCompanions[] = {"design.md", "design.html", "reproduction.md", "reproduction.html", "gain_table.csv",
                                       "gain_table.md", "tune.html", "index.html", "sweep.html",
                                       "sweep_run.json"};

Json ParseJson(const std::string& text, const std::string& path) { return config::ParseJsonText(text, path); }

void AddJsonFile(HtmlPage& page, const std::string& text, const std::string& path) {
  AddJsonSections(page, ParseJson(text, path), path, 3);
}

// Adds a JSON result file of `command` with its own section code; the file must hold `key`.
auto CommandJson(const char* command, const char* key, void (*add)(HtmlPage&, const Json&, int)) {
  return [=](HtmlPage& page, const std::string& text, const std::string& path) {
    const Json document = ParseJson(text, path);
    if (!document.is_object() || !document.contains(key))
      throw config::InputError(path + ": not a " + std::filesystem::path(path).filename().string() + " of dctsync " +
                               command + " (no \"" + key + "\")");
    add(page, document, 3);
  };
}

const std::vector<ResultKind>& Kinds() {
  static const std::vector<ResultKind> kinds = {
      {"design.json", "Design: stability margins (design.json)", CommandJson("design", "loops", AddDesignSections)},
      {"metrics.json", "Simulation metrics (metrics.json)", AddJsonFile},
      {"trace.csv", "Simulation trace (trace.csv)",
       [](HtmlPage& page, const std::string& text, const std::string& path) {
         AddTraceSection(page, ParseCsv(text, path), path);
       }},
      {"reproduction.json", "Reproduction of the thesis (reproduction.json)", AddJsonFile},
      {"tune.json", "Tuning (tune.json)", CommandJson("tune", "operating_points", AddTuneSections)},
      {"gain_table.json", "Gain table (gain_table.json)", CommandJson("tune", "points", AddGainTableSections)},
      {"summary.json", "Sweep summary (summary.json)", AddJsonFile},
      {"results.csv", "Sweep results (results.csv)",
       [](HtmlPage& page, const std::string& text, const std::string& path) {
         // summary.json beside it says the mode (tornado charts, heat maps).
         const auto summary_path = std::filesystem::path(path).parent_path() / "summary.json";
         std::optional<Json> summary;
         if (std::filesystem::is_regular_file(summary_path))
           summary = ParseJson(config::ReadInputFile(summary_path), summary_path.string());
         AddSweepSection(page, ParseCsv(text, path), path, 3, summary ? &*summary : nullptr);
       }},
  };
  return kinds;
}

// The tune.json of each subfolder of `folder` (label: the subfolder's name), in name order.
std::vector<std::pair<std::string, Json>> TuneRunsBelow(const std::filesystem::path& folder) {
  std::vector<std::pair<std::string, Json>> runs;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    const auto path = entry.path() / "tune.json";
    if (!entry.is_directory(error) || !std::filesystem::is_regular_file(path, error)) continue;
    const Json tune = ParseJson(config::ReadInputFile(path), path.string());
    if (!tune.is_object() || !tune.contains("validation"))
      throw config::InputError(path.string() + ": not a tune.json of dctsync tune (no \"validation\")");
    runs.emplace_back(entry.path().filename().string(), tune);
  }
  std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return runs;
}

}  // namespace

std::string IndexHtml(const std::filesystem::path& folder) {
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error))
    throw config::InputError(folder.string() + ": no such folder");
  const auto runs = TuneRunsBelow(folder);
  std::vector<std::string> others;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (std::any_of(runs.begin(), runs.end(), [&](const auto& run) { return run.first == name; })) continue;
    const bool known = std::any_of(Kinds().begin(), Kinds().end(), [&](const ResultKind& k) { return name == k.file; });
    const bool companion = std::find(std::begin(kCompanions), std::end(kCompanions), name) != std::end(kCompanions);
    if (!known && !companion && name.find(".tmp-") == std::string::npos) others.push_back(name);
  }
  HtmlPage page("dctsync report");
  int found = 0;
  for (const auto& kind : Kinds()) {
    const std::filesystem::path path = folder / kind.file;
    if (!std::filesystem::is_regular_file(path, error)) continue;
    ++found;
    page.Heading(kind.heading);
    try {
      kind.add(page, config::ReadInputFile(path), path.string());
    } catch (const Json::exception& e) {  // a field missing or of the wrong type
      throw config::InputError(path.string() + ": malformed: " + e.what());
    }
  }
  if (!runs.empty()) {
    found += static_cast<int>(runs.size());
    try {
      AddTuneComparison(page, runs, 2);
    } catch (const Json::exception& e) {
      throw config::InputError(folder.string() + ": a tune.json below it is malformed: " + e.what());
    }
  }
  if (found == 0) throw config::InputError("no result files in " + folder.string());
  std::sort(others.begin(), others.end());
  std::string list;
  for (const auto& name : others) list.append(list.empty() ? "" : ", ").append(name);
  page.Subtitle("dctsync " DCTSYNC_VERSION " · " + std::to_string(found) + " result file(s) in " + folder.string() +
                (others.empty() ? std::string() : " · not reported: " + list));
  return page.Render();
}

}  // namespace dctsync::reports::html
