#pragma once
// Resolves a configuration: built-in baseline, then a named scenario, then --config, then --set.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/config/config.hpp"

namespace dctsync::config {

/// What the user named on the command line.
struct ConfigRequest {
  std::optional<std::string> scenario_name;  // a built-in scenario, applied before the file
  std::optional<std::string> config_file;    // JSON merged onto the baseline
  std::vector<std::string> sets;             // "PATH=VALUE", applied last, in order
  std::optional<std::string> config_text = std::nullopt;  // when set, the content of config_file (not read)
};

/// A resolved configuration and where each value came from.
struct ResolvedConfig {
  Config config;
  SourceMap sources;
};

/// Parses JSON text; throws InputError naming `source` and the line/column on malformed input.
Json ParseJsonText(const std::string& text, const std::string& source);

/// Reads and parses a JSON file; throws InputError if it is missing or malformed.
Json ReadJsonFile(const std::string& path);

/// Applies a JSON patch onto `resolved` (unknown keys and wrong types throw InputError).
void ApplyPatch(const Json& patch, const std::string& source, ResolvedConfig& resolved);

/// Splits "plant.fork.mass_kg" or "scenario.gear_requests[1].time_s" into keys and indices;
/// throws InputError naming `source` for an empty key or a malformed index.
std::vector<FieldStep> SplitPath(const std::string& path, const std::string& source);

/// Applies one "PATH=VALUE" override; VALUE is JSON, or a plain string when it is not JSON.
void ApplySet(const std::string& assignment, ResolvedConfig& resolved);

/// Fills the fields derived from others (the transport gains of table 4.5 when
/// controller.transport.derive_from_model); throws InputError when a given value contradicts them.
void ResolveDerivedFields(ResolvedConfig& resolved);

/// Returns the configuration for `request`, validated and with derived fields filled in; throws InputError on any bad input.
/// `scenario_patch` maps a scenario name to its JSON patch (nullopt: unknown name).
ResolvedConfig ResolveConfig(const ConfigRequest& request,
                             const std::function<std::optional<Json>(const std::string&)>& scenario_patch);

}  // namespace dctsync::config
