#include "apps/entry/entry_points.hpp"
#include "sim/analysis/tooth_offsets.hpp"
#include "sim/config/format.hpp"
#include "sim/metrics/engagement_metrics.hpp"
#include "sim/plant/open_loop.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::apps {
namespace {

using config::Json;

// Throws InputError for an unknown scenario name, listing the built-in ones.
void CheckScenarioName(const std::optional<std::string>& scenario) {
  if (scenario && !sim::BuiltinScenarioPatch(*scenario))
    throw config::InputError("--scenario " + *scenario + ": unknown scenario; the built-in scenarios are " +
                             sim::BuiltinScenarioNames());
}

// Appends the members of `from` to `to` without copying them (Json::update copies).
void MoveMembers(Json from, Json& to) {
  for (auto it = from.begin(); it != from.end(); ++it) to[it.key()] = std::move(*it);
}

// metrics.json and (with a trace) trace.csv.
RunOutput Outputs(Json metrics, std::optional<sim::plant::TraceRecorder>& trace) {
  RunOutput output;
  output.documents.push_back({"metrics.json", std::move(metrics)});
  if (trace) {
    output.files.push_back({"trace.csv", trace->ToCsv()});
    output.trace = std::make_shared<const sim::plant::TraceRecorder>(std::move(*trace));
  }
  return output;
}

RunOutput RunOpenLoop(const config::ResolvedConfig& resolved, bool record_trace) {
  auto result = sim::plant::RunOpenLoop(resolved.config, record_trace);
  const bool ok = result.summary.status == sim::plant::AdvanceStatus::kOk;
  const auto& events = result.events;
  const auto engagements = sim::metrics::Summarize(events, sim::metrics::ArrivalWindows(events),
                                                   resolved.config.simulation.clean_engagement);
  Json metrics{{"dctsync_version", DCTSYNC_VERSION}, {"scenario", resolved.config.scenario.name}, {"open_loop", true}};
  MoveMembers(sim::metrics::MetricsJson({ok ? "ok" : "diverged", result.summary.message, result.final_state.x.t_s,
                                         result.final_state.steps, result.final_state.peak_pressure_Pa},
                                        engagements, events),
              metrics);
  metrics["config"] = config::WriteJson(resolved.config);
  RunOutput output = Outputs(std::move(metrics), result.trace);
  if (!ok) {
    output.messages.push_back("dctsync: simulation diverged at t = " + config::FormatNumber(result.final_state.x.t_s, 6) + " s");
    output.status = kResultFailure;
  }
  return output;
}

RunOutput RunClosedLoop(const config::ResolvedConfig& resolved, bool record_trace, int tooth_offsets) {
  sim::closed_loop::ClosedLoopOptions options;
  options.record_trace = record_trace;
  auto result = sim::closed_loop::RunClosedLoop(resolved.config, options);
  Json metrics{{"dctsync_version", DCTSYNC_VERSION}, {"scenario", resolved.config.scenario.name}, {"open_loop", false}};
  MoveMembers(sim::closed_loop::MetricsJson(result), metrics);
  if (tooth_offsets > 0) metrics["tooth_offsets"] = sim::ToothOffsetsJson(sim::RunToothOffsets(resolved.config, tooth_offsets));
  metrics["config"] = config::WriteJson(resolved.config);
  RunOutput output = Outputs(std::move(metrics), result.trace);
  if (result.status != sim::closed_loop::RunStatus::kOk) {
    output.messages.push_back("dctsync: simulation " + std::string(sim::closed_loop::RunStatusName(result.status)) +
                              " at t = " + config::FormatNumber(result.end_time_s, 6) + " s: " + result.message);
    output.status = kResultFailure;
    return output;
  }
  for (const auto& m : result.engagements)
    if (!m.engaged) {
      output.messages.push_back(std::string("dctsync: the ") + (m.gear == sim::Gear::kPositive ? "positive" : "negative") +
                                " gear requested at " + config::FormatNumber(m.requested_at_s, 6) + " s did not engage");
      output.status = kResultFailure;
    }
  return output;
}

}  // namespace

RunOutput RunSimulateCommand(const config::ConfigRequest& request, const SimulateOptions& options) {
  CheckScenarioName(request.scenario_name);
  const auto resolved = ResolveRequest(request);
  return options.open_loop ? RunOpenLoop(resolved, options.record_trace) : RunClosedLoop(resolved, options.record_trace, options.tooth_offsets);
}

}  // namespace dctsync::apps
