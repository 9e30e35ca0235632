// `dctsync simulate [--scenario NAME]`: the closed loop (control software + plant) -> metrics.json, trace.csv;
// `--open-loop`: the plant alone under scenario.pressure_profile.

#include <cmath>
#include <iostream>
#include <memory>

#include "apps/cli_common.hpp"
#include "reports/io/atomic_file.hpp"
#include "sim/closed_loop/closed_loop.hpp"
#include "sim/config/json_number.hpp"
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

using config::NumberOrNull;

Json EventJson(const sim::plant::PlantEvent& e) {
  return Json{{"kind", sim::plant::EventKindName(e.kind)},
              {"t_s", e.t_s},
              {"side", e.side},
              {"sleeve_position_m", e.sleeve_position_m},
              {"sleeve_velocity_m_per_s", e.sleeve_velocity_m_per_s},
              {"slip_rad_per_s", e.slip_rad_per_s},
              {"value", e.value}};
}

Json EngagementJson(const sim::plant::EngagementSummary& s) {
  const bool engaged = std::isfinite(s.engaged_at_s);
  return Json{{"gear", s.side > 0 ? "positive" : "negative"},
              {"blocked", s.blocked},
              {"engaged", engaged},
              {"sync_start_s", NumberOrNull(s.sync_start_s)},
              {"sync_end_s", NumberOrNull(s.sync_end_s)},
              {"sync_time_s", NumberOrNull(s.sync_end_s - s.sync_start_s)},
              {"slip_at_sync_start_rad_per_s", NumberOrNull(s.slip_at_sync_start_rad_per_s)},
              {"engaged_at_s", NumberOrNull(s.engaged_at_s)},
              {"sleeve_speed_at_sync_m_per_s", NumberOrNull(s.sleeve_speed_at_sync_m_per_s)},
              {"sleeve_speed_at_end_stop_m_per_s", NumberOrNull(s.sleeve_speed_at_end_stop_m_per_s)},
              {"peak_sync_force_N", NumberOrNull(s.peak_sync_force_N)}};
}

int RunOpenLoopCommand(const CommonOptions& common, const std::optional<std::string>& scenario) {
  const auto resolved = LoadConfig(common, scenario);
  const auto result = sim::plant::RunOpenLoop(resolved.config, true);
  const bool ok = result.summary.status == sim::plant::AdvanceStatus::kOk;
  Json engagements = Json::array();
  for (const auto& s : sim::plant::SummarizeEngagements(result.events)) engagements.push_back(EngagementJson(s));
  Json events = Json::array();
  for (const auto& e : result.events) events.push_back(EventJson(e));
  Json metrics{{"dctsync_version", DCTSYNC_VERSION},
               {"status", ok ? "ok" : "diverged"},
               {"message", result.summary.message},
               {"scenario", resolved.config.scenario.name},
               {"open_loop", true},
               {"end_time_s", result.final_state.x.t_s},
               {"integration_steps", result.final_state.steps},
               {"max_pressure_Pa", result.final_state.peak_pressure_Pa},
               {"max_end_stop_penetration_m", result.max_end_stop_penetration_m},
               {"engagements", std::move(engagements)},
               {"events", std::move(events)},
               {"config", config::WriteJson(resolved.config)}};
  reports::WriteOutputs(OutputFolder(common, "simulate"),
                        {{"metrics.json", metrics.dump(2) + "\n"}, {"trace.csv", result.trace->ToCsv()}});
  if (!ok) std::cerr << "dctsync: simulation diverged at t = " << result.final_state.x.t_s << " s\n";
  return ok ? kSuccess : kResultFailure;
}

int RunClosedLoopCommand(const CommonOptions& common, const std::optional<std::string>& scenario) {
  const auto resolved = LoadConfig(common, scenario);
  sim::closed_loop::ClosedLoopOptions options;
  options.record_trace = true;
  const auto result = sim::closed_loop::RunClosedLoop(resolved.config, options);
  Json metrics{{"dctsync_version", DCTSYNC_VERSION}, {"scenario", resolved.config.scenario.name}, {"open_loop", false}};
  metrics.update(sim::closed_loop::MetricsJson(result));
  metrics["config"] = config::WriteJson(resolved.config);
  reports::WriteOutputs(OutputFolder(common, "simulate"),
                        {{"metrics.json", metrics.dump(2) + "\n"}, {"trace.csv", result.trace->ToCsv()}});
  if (result.status != sim::closed_loop::RunStatus::kOk) {
    std::cerr << "dctsync: simulation " << sim::closed_loop::RunStatusName(result.status) << " at t = "
              << result.end_time_s << " s: " << result.message << "\n";
    return kResultFailure;
  }
  bool all_engaged = true;
  for (const auto& m : result.engagements)
    if (!m.engaged) {
      all_engaged = false;
      std::cerr << "dctsync: the " << (m.gear == sim::Gear::kPositive ? "positive" : "negative")
                << " gear requested at " << m.requested_at_s << " s did not engage\n";
    }
  return all_engaged ? kSuccess : kResultFailure;
}

}  // namespace

void RegisterSimulateCommand(CLI::App& app, CommandBody& selected) {
  struct Options {
    CommonOptions common;
    bool open_loop = false;
    std::optional<std::string> scenario;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("simulate", "Simulate a scenario in closed loop (or --open-loop); writes metrics.json and trace.csv");
  AddCommonOptions(*command, options->common);
  command->add_flag("--open-loop", options->open_loop,
                    "Drive the plant alone with scenario.pressure_profile (no controller)");
  command->add_option("--scenario", options->scenario, "Apply a built-in scenario first (see `dctsync scenarios`)");
  command->callback([options, &selected] {
    selected = [options] {
      CheckScenarioName(options->scenario);
      return options->open_loop ? RunOpenLoopCommand(options->common, options->scenario)
                                : RunClosedLoopCommand(options->common, options->scenario);
    };
  });
}

}  // namespace dctsync::apps
