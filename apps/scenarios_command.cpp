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
      for (const auto& scenario : sim::BuiltinScenarios())
        std::cout << std::left << std::setw(22) << scenario.name << " " << scenario.summary << "\n";
      return kSuccess;
    };
  });
}

}  // namespace dctsync::apps
