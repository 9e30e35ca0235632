// `dctsync scenarios`: the built-in scenario names, one line each.

#include <iomanip>
#include <iostream>

#include "apps/cli_common.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::apps {

void RegisterScenariosCommand(CLI::App& app, CommandBody& selected) {
  CLI::App* command = app.add_subcommand("scenarios", "List the built-in scenarios (chapter 5 cases)");
  command->callback([&selected] {
    selected = [] {
      // Every scenario starts from a fixed initial condition, whatever controller is simulated.
      for (const auto& scenario : sim::BuiltinScenarios()) {
        const double slip = scenario.patch.contains("scenario") && scenario.patch["scenario"].contains("initial_slip_rad_per_s")
                                ? scenario.patch["scenario"]["initial_slip_rad_per_s"].get<double>()
                                : sim::ScenarioParams{}.initial_slip_rad_per_s;
        std::cout << std::left << std::setw(22) << scenario.name << " " << scenario.summary << " [initial slip "
                  << slip << " rad/s]\n";
      }
      return kSuccess;
    };
  });
}

}  // namespace dctsync::apps
