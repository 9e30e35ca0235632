#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::sim {

const std::vector<BuiltinScenario>& BuiltinScenarios() {
  static const std::vector<BuiltinScenario> scenarios = {
      {"normal", "Normal conditions (5.1): 60 °C, positive gear at 0.1 s, negative gear at 0.7 s",
       config::Json::object()},
  };
  return scenarios;
}

std::optional<config::Json> BuiltinScenarioPatch(const std::string& name) {
  for (const auto& scenario : BuiltinScenarios())
    if (scenario.name == name) {
      config::Json patch = scenario.patch;
      patch["scenario"]["name"] = scenario.name;
      patch["scenario"]["description"] = scenario.summary;
      return patch;
    }
  return std::nullopt;
}

}  // namespace dctsync::sim
