#pragma once
// What the config targets share: resolve as the commands do, then the property that one field
// list drives load and dump (a resolved dump, read back, resolves to itself).

#include <optional>
#include <string>
#include <vector>

#include "fuzz/fuzz_target.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::fuzz {

/// Resolves a request as every command does; nullopt when it is bad input (an InputError).
inline std::optional<config::ResolvedConfig> TryResolve(const config::ConfigRequest& request) {
  try {
    return config::ResolveConfig(request, sim::BuiltinScenarioPatch);
  } catch (const config::InputError&) {
    return std::nullopt;
  }
}

/// Requires that the dump of `resolved`, given back as a configuration file, resolves to the same dump.
inline void RequireRoundTrip(const config::ResolvedConfig& resolved) {
  const std::string dump = config::WriteJson(resolved.config).dump();
  config::ConfigRequest again;
  again.config_file = "dump.json";
  again.config_text = dump;
  const auto reread = TryResolve(again);
  Require(reread.has_value(), "the dump of a valid configuration is refused when read back: " + dump);
  Require(config::WriteJson(reread->config).dump() == dump, "the dump read back differs: " + dump);
}

}  // namespace dctsync::fuzz
