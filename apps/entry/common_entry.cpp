#include "apps/entry/entry_points.hpp"

#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::apps {

void WriteRunOutput(const std::filesystem::path& folder, const RunOutput& output) {
  if (!output.files.empty()) reports::WriteOutputs(folder, output.files);
}

config::ResolvedConfig ResolveRequest(const config::ConfigRequest& request) {
  return config::ResolveConfig(request, sim::BuiltinScenarioPatch);
}

}  // namespace dctsync::apps
