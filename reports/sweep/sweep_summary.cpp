#include "reports/sweep/sweep_summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "sim/config/input_error.hpp"
#include "sim/metrics/proportion.hpp"
#include "sim/metrics/quantile.hpp"

namespace dctsync::reports {
namespace {

using config::Json;

// A share summary.json reports with its Wilson interval: result columns ending in `suffix` (one per
// gear), the event's name (empty: the column's own) and which values count as the event. Only these:
// a numeric column that happens to hold only 0 and 1 (a count, a time) is no probability.
struct Share {
  const char* suffix;
  const char* event;
  bool (*counts)(double value);
};
constexpr Share kShares[] = {
    {".engaged", "", [](double x) { return x == 1.0; }},
    {".engaged_cleanly", "", [](double x) { return x == 1.0; }},
    {".blocked", "", [](double x) { return x == 1.0; }},
    {".dog_teeth.teeth_ratcheted", ".clash", [](double x) { return x >= 1.0; }},  // a tooth tipped over
    {".dog_teeth.bounces", ".bounced", [](double x) { return x >= 1.0; }},        // back behind the tips
};

std::size_t Require(const html::CsvTable& t, const char* name) {
  const auto c = t.Column(name);
  if (!c) throw config::InputError(std::string("results.csv: no column '") + name + "'");
  return *c;
}

}  // namespace

std::vector<std::size_t> MetricColumns(const html::CsvTable& results) {
  const std::size_t status = Require(results, "status");
  const std::size_t end = results.Column("message").value_or(results.header.size());
  std::vector<std::size_t> out;
  for (std::size_t c = status + 1; c < end; ++c) out.push_back(c);
  return out;
}

std::vector<std::size_t> AxisColumns(const html::CsvTable& results) {
  const std::size_t status = Require(results, "status");
  const std::size_t first = results.Column("scenario").value_or(0) + 1;
  std::vector<std::size_t> out;
  for (std::size_t c = first; c < status; ++c) out.push_back(c);
  return out;
}

Json SweepSummaryJson(const html::CsvTable& results, const Json& config, const SweepTiming& timing) {
  const std::size_t case_column = Require(results, "case"), status = Require(results, "status");
  std::map<std::string, bool> case_ok;  // case -> every row ok
  std::vector<std::string> order;
  Json status_counts = Json::object();
  std::size_t failed_rows = 0;
  for (const auto& row : results.rows) {
    const std::string& id = row[case_column];
    if (!case_ok.count(id)) order.push_back(id), case_ok[id] = true;
    const bool ok = row[status] == "ok";
    case_ok[id] = case_ok[id] && ok;
    failed_rows += !ok;
    status_counts[row[status]] = status_counts.value(row[status], 0) + 1;
  }
  const auto completed = static_cast<std::size_t>(std::count_if(case_ok.begin(), case_ok.end(), [](const auto& c) { return c.second; }));
  Json metrics = Json::object();
  Json probabilities = Json::object();  // kShares' events as shares of rows
  for (const std::size_t c : MetricColumns(results)) {
    if (!results.IsNumeric(c)) continue;
    std::vector<double> v;
    for (const double x : results.Numbers(c))
      if (std::isfinite(x)) v.push_back(x);
    if (v.empty()) {
      metrics[results.header[c]] = {{"count", 0}};
      continue;
    }
    std::sort(v.begin(), v.end());
    const std::string& name = results.header[c];
    for (const Share& share : kShares) {
      const std::string suffix = share.suffix;
      if (name.size() <= suffix.size() || !name.ends_with(suffix)) continue;
      const std::string event = *share.event ? name.substr(0, name.size() - suffix.size()) + share.event : name;
      const auto events = static_cast<int>(std::count_if(v.begin(), v.end(), share.counts));
      const auto p = sim::metrics::WilsonProportion(events, static_cast<int>(v.size()));
      probabilities[event + "_probability"] = p.share;
      probabilities[event + "_wilson95"] = {p.lower, p.upper};
    }
    double sum = 0.0;
    for (const double x : v) sum += x;
    metrics[results.header[c]] = {{"count", v.size()},          {"min", v.front()},
                                  {"p05", sim::metrics::SortedQuantile(v, 0.05)},
                                  {"mean", sum / static_cast<double>(v.size())},
                                  {"p50", sim::metrics::SortedQuantile(v, 0.5)},
                                  {"p95", sim::metrics::SortedQuantile(v, 0.95)},
                                  {"max", v.back()}};
  }
  const double rate = timing.wall_s > 0.0 ? static_cast<double>(timing.cases_run) / timing.wall_s : 0.0;
  return {{"dctsync_version", DCTSYNC_VERSION},
          {"cases", order.size()},
          {"completed", completed},
          {"failed", order.size() - completed},
          {"rows", results.rows.size()},
          {"failed_rows", failed_rows},
          {"status_counts", status_counts},
          {"seed", config.at("seed")},
          {"wall_s", timing.wall_s},
          {"cases_run", timing.cases_run},
          {"cases_per_s", rate},
          {"metrics", metrics},
          {"probabilities", probabilities},
          {"config", config}};
}

}  // namespace dctsync::reports
