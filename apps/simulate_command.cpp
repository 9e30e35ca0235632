// `dctsync simulate [--scenario NAME]`: the closed loop (control software + plant) -> metrics.json, trace.csv;
// `--open-loop`: the plant alone under scenario.pressure_profile.

#include <iostream>
#include <memory>

#include "apps/cli_common.hpp"
#include "reports/io/atomic_file.hpp"
#include "sim/analysis/tooth_offsets.hpp"
#include "sim/closed_loop/closed_loop.hpp"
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

int RunOpenLoopCommand(const CommonOptions& common, const std::optional<std::string>& scenario) {
  const auto resolved = LoadConfig(common, scenario);
  const auto result = sim::plant::RunOpenLoop(resolved.config, true);
  const bool ok = result.summary.status == sim::plant::AdvanceStatus::kOk;
  const auto& events = result.events;
  const auto engagements = sim::metrics::Summarize(events, sim::metrics::ArrivalWindows(events),
                                                   resolved.config.simulation.clean_engagement);
  Json metrics{{"dctsync_version", DCTSYNC_VERSION}, {"scenario", resolved.config.scenario.name}, {"open_loop", true}};
  metrics.update(sim::metrics::MetricsJson({ok ? "ok" : "diverged", result.summary.message, result.final_state.x.t_s,
                                            result.final_state.steps, result.final_state.peak_pressure_Pa},
                                           engagements, events));
  metrics["config"] = config::WriteJson(resolved.config);
  reports::WriteOutputs(OutputFolder(common, "simulate"),
                        {{"metrics.json", metrics.dump(2) + "\n"}, {"trace.csv", result.trace->ToCsv()}});
  if (!ok) std::cerr << "dctsync: simulation diverged at t = " << result.final_state.x.t_s << " s\n";
  return ok ? kSuccess : kResultFailure;
}

int RunClosedLoopCommand(const CommonOptions& common, const std::optional<std::string>& scenario, int tooth_offsets) {
  const auto resolved = LoadConfig(common, scenario);
  sim::closed_loop::ClosedLoopOptions options;
  options.record_trace = true;
  const auto result = sim::closed_loop::RunClosedLoop(resolved.config, options);
  Json metrics{{"dctsync_version", DCTSYNC_VERSION}, {"scenario", resolved.config.scenario.name}, {"open_loop", false}};
  metrics.update(sim::closed_loop::MetricsJson(result));
  if (tooth_offsets > 0) metrics["tooth_offsets"] = sim::ToothOffsetsJson(sim::RunToothOffsets(resolved.config, tooth_offsets));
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
    int tooth_offsets = 0;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("simulate", "Simulate a scenario in closed loop (or --open-loop); writes metrics.json and trace.csv");
  AddCommonOptions(*command, options->common);
  command->add_flag("--open-loop", options->open_loop,
                    "Drive the plant alone with scenario.pressure_profile (no controller)");
  command->add_option("--scenario", options->scenario, "Apply a built-in scenario first (see `dctsync scenarios`)");
  command->add_option("--tooth-offsets", options->tooth_offsets,
                      "Also run the scenario at N dog-tooth offsets spread over one pitch and report P(clean), "
                      "P(clash) and the distributions in metrics.json (tooth_offsets)")
      ->check(CLI::Range(1, 100000));
  command->callback([options, &selected] {
    selected = [options] {
      CheckScenarioName(options->scenario);
      return options->open_loop ? RunOpenLoopCommand(options->common, options->scenario)
                                : RunClosedLoopCommand(options->common, options->scenario, options->tooth_offsets);
    };
  });
}

}  // namespace dctsync::apps
