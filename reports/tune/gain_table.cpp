#include "reports/tune/gain_table.hpp"

#include <algorithm>
#include <sstream>

#include "reports/io/envelope.hpp"
#include "reports/io/markdown.hpp"
#include "reports/tune/gain_parameters.hpp"
#include "reports/tune/gain_table_text.hpp"
#include "sim/config/json_number.hpp"

namespace dctsync::reports {
namespace {

using config::Json;
using config::NumberOrNull;

Json PidJson(const sim::StatePid& pid) {
  Json out = Json::object();
  for (const auto& gain : kPidGains) out[gain.name] = NumberOrNull(pid.*gain.value);
  return out;
}

// The margins of `state`'s loop, or null when the evaluation has none (an invalid design point).
Json MarginJson(const std::vector<sim::StateLoopMargins>& margins, const std::string& state) {
  const auto m = std::find_if(margins.begin(), margins.end(), [&](const auto& s) { return s.state == state; });
  if (m == margins.end()) return nullptr;
  return {{"stable", m->stable}, {"gain_margin_dB", OrNull(m->gain_margin_dB)},
          {"phase_margin_deg", OrNull(m->phase_margin_deg)}};
}

Json PointJson(const optimize::TunePointResult& p) {
  const auto& baseline = p.baseline_config.controller;
  const auto& tuned = p.tuned_config.controller;
  Json transport = Json::object();
  for (const auto& state : kTransportStates)
    transport[state.name] = {{"thesis_state", state.thesis_state},
                             {"baseline", PidJson(baseline.transport.*state.pid)},
                             {"tuned", PidJson(tuned.transport.*state.pid)},
                             {"margins",
                              {{"baseline", MarginJson(p.baseline.margins, state.name)},
                               {"tuned", MarginJson(p.tuned.margins, state.name)}}}};
  Json out = {{"operating_point", p.operating_point},
          {"sample_time_s", baseline.sample_time_s},
          {"oil_temperature_C", p.baseline_config.scenario.oil_temperature_C},
          {"status", std::string(optimize::ToString(p.summary.status))},
          {"tuned_usable", p.tuned_usable},
          {"objective", {{"baseline", NumberOrNull(p.baseline.objective)}, {"tuned", NumberOrNull(p.tuned.objective)}}},
          {"transport", std::move(transport)}};
  for (const auto& parameter : kControllerParameters)
    out[parameter.group][parameter.name] = {{"symbol", parameter.symbol},
                                            {"unit", parameter.unit},
                                            {"baseline", NumberOrNull(parameter.of(baseline))},
                                            {"tuned", NumberOrNull(parameter.of(tuned))}};
  return out;
}

// A CSV cell of a JSON number: 10 significant digits, empty for null.
std::string CsvNumber(const Json& value) { return value.is_null() ? "" : config::FormatNumber(value.get<double>()); }

std::string Markdown(const TextTable& table) {
  MarkdownTable out(table.headers);
  for (const auto& row : table.rows) out.Row(row);
  return out.Render();
}

}  // namespace

config::Json GainTableJson(const optimize::TuneResult& result, const config::Config& base) {
  Json out = Envelope(base);
  Json points = Json::array();
  for (const auto& p : result.points) points.push_back(PointJson(p));
  out["points"] = std::move(points);
  return out;
}

std::string GainTableCsv(const optimize::TuneResult& result) {
  std::ostringstream csv;
  csv << "sample_time_s,oil_temperature_C,status,objective_baseline,objective_tuned";
  for (const auto& state : kTransportStates)
    for (const auto& gain : kPidGains)
      for (const char* which : {"baseline", "tuned"}) csv << ',' << state.name << '.' << gain.name << '.' << which;
  for (const auto& parameter : kControllerParameters)
    for (const char* which : {"baseline", "tuned"}) csv << ',' << parameter.group << '.' << parameter.name << '.' << which;
  csv << '\n';
  for (const auto& p : result.points) {
    const Json point = PointJson(p);
    csv << CsvNumber(point["sample_time_s"]) << ',' << CsvNumber(point["oil_temperature_C"]) << ','
        << point["status"].get<std::string>() << ',' << CsvNumber(point["objective"]["baseline"]) << ','
        << CsvNumber(point["objective"]["tuned"]);
    for (const auto& state : kTransportStates)
      for (const auto& gain : kPidGains)
        for (const char* which : {"baseline", "tuned"})
          csv << ',' << CsvNumber(point["transport"][state.name][which][gain.name]);
    for (const auto& parameter : kControllerParameters)
      for (const char* which : {"baseline", "tuned"})
        csv << ',' << CsvNumber(point[parameter.group][parameter.name][which]);
    csv << '\n';
  }
  return csv.str();
}

std::string GainTableMarkdown(const optimize::TuneResult& result) {
  std::ostringstream md;
  md << "# dctsync tune — gain table\n\n"
     << result.points.size() << " operating point(s); baseline = the thesis controller at that point, tuned = "
     << "the result of `dctsync tune`.\n";
  for (const auto& p : result.points) {
    const Json point = PointJson(p);
    md << "\n## " << PointHeading(point) << "\n\n"
       << ObjectiveLine(point) << "\n\n"
       << "Transport PID per state, u = K·(e + K_i·∫e dt + K_d·de/dt):\n\n"
       << Markdown(PidTable(point)) << "\n" << kManualTableTitle << ":\n\n"
       << Markdown(ManualTable(point)) << "\nTransport loop margins:\n\n"
       << Markdown(MarginTable(point));
  }
  return md.str();
}

}  // namespace dctsync::reports
