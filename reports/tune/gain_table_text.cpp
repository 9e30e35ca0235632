#include "reports/tune/gain_table_text.hpp"

#include <cmath>
#include <cstdio>

#include "reports/html/json_values.hpp"
#include "reports/html/number_format.hpp"
#include "reports/tune/gain_parameters.hpp"

namespace dctsync::reports {
namespace {

using config::Json;

// Gains go into controller software: six significant digits; "—" for null.
std::string Number(const Json& value) { return html::FormatValue(html::OptionalNumber(value), 6); }

// The change from `baseline` to `tuned` in per cent of |baseline| ("+12.5"), "—" when undefined.
std::string Change(const Json& baseline, const Json& tuned) {
  const auto b = html::OptionalNumber(baseline), t = html::OptionalNumber(tuned);
  if (!b || !t || *b == 0.0 || !std::isfinite(*b) || !std::isfinite(*t)) return "—";
  char text[32];
  std::snprintf(text, sizeof text, "%+.1f", 100.0 * (*t - *b) / std::abs(*b));
  return text;
}

// A margin of one side ("baseline" or "tuned") of a state's loop; "—" when the loop has none.
std::string Margin(const Json& margins, const char* side, const char* key) {
  const Json& m = margins.at(side);
  return m.is_null() ? "—" : Number(m.at(key));
}

std::string StateLabel(const TransportState& state) {
  return std::string(state.name) + " (" + state.thesis_state + ")";
}

}  // namespace

std::string PointHeading(const Json& point) {
  const auto T_s = html::OptionalNumber(point.at("sample_time_s"));
  return "T_s = " + html::FormatValue(T_s ? std::optional<double>(*T_s * 1e3) : std::nullopt) + " ms, oil " +
         html::FormatValue(html::OptionalNumber(point.at("oil_temperature_C"))) + " °C";
}

std::string ObjectiveLine(const Json& point) {
  const Json& objective = point.at("objective");
  return "Solver status " + point.at("status").get<std::string>() + "; objective " +
         Number(objective.at("baseline")) + " (baseline) → " + Number(objective.at("tuned")) + " (tuned), change " +
         Change(objective.at("baseline"), objective.at("tuned")) + " %.";
}

TextTable PidTable(const Json& point) {
  TextTable table{{"state"}, {}};
  for (const auto& gain : kPidGains)
    for (const char* side : {"baseline", "tuned"})
      table.headers.push_back(std::string(gain.symbol) + " [" + gain.unit + "] " + side);
  for (const auto& state : kTransportStates) {
    const Json& entry = point.at("transport").at(state.name);
    std::vector<std::string> row = {StateLabel(state)};
    for (const auto& gain : kPidGains)
      for (const char* side : {"baseline", "tuned"}) row.push_back(Number(entry.at(side).at(gain.name)));
    table.rows.push_back(std::move(row));
  }
  return table;
}

TextTable ManualTable(const Json& point) {
  TextTable table{{"parameter", "unit", "baseline", "tuned", "change [%]"}, {}};
  for (const auto& parameter : kControllerParameters) {
    const Json& entry = point.at(parameter.group).at(parameter.name);
    table.rows.push_back({std::string(parameter.symbol) + " (" + parameter.name + ")", parameter.unit,
                          Number(entry.at("baseline")), Number(entry.at("tuned")),
                          Change(entry.at("baseline"), entry.at("tuned"))});
  }
  return table;
}

TextTable MarginTable(const Json& point) {
  TextTable table{{"state", "GM [dB] baseline", "GM [dB] tuned", "PM [°] baseline", "PM [°] tuned"}, {}};
  for (const auto& state : kTransportStates) {
    const Json& margins = point.at("transport").at(state.name).at("margins");
    table.rows.push_back({StateLabel(state), Margin(margins, "baseline", "gain_margin_dB"),
                          Margin(margins, "tuned", "gain_margin_dB"), Margin(margins, "baseline", "phase_margin_deg"),
                          Margin(margins, "tuned", "phase_margin_deg")});
  }
  return table;
}

}  // namespace dctsync::reports
