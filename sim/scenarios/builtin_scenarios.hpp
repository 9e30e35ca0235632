#pragma once
// The named scenarios of chapter 5, each a configuration patch onto the thesis baseline.

#include <optional>
#include <string>
#include <vector>

#include "sim/config/fields.hpp"

namespace dctsync::sim {

/// A built-in scenario: its name, one line of description, and its configuration patch.
struct BuiltinScenario {
  std::string name;
  std::string summary;
  config::Json patch;
};

/// Returns every built-in scenario, in the order of chapter 5.
const std::vector<BuiltinScenario>& BuiltinScenarios();

/// Returns the patch of the scenario called `name`, or nullopt when there is none.
std::optional<config::Json> BuiltinScenarioPatch(const std::string& name);

/// Returns the names of the built-in scenarios, comma-separated, in order.
std::string BuiltinScenarioNames();

}  // namespace dctsync::sim
