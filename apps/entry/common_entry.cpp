#include "apps/entry/entry_points.hpp"

#include "sim/config/json_text.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::apps {

std::vector<reports::OutputFile> RenderedFiles(const RunOutput& output) {
  std::vector<reports::OutputFile> files;
  for (const auto& d : output.documents) files.push_back({d.name, config::JsonText(d.document)});
  files.insert(files.end(), output.files.begin(), output.files.end());
  return files;
}

void WriteRunOutput(const std::filesystem::path& folder, const RunOutput& output) {
  if (!output.documents.empty() || !output.files.empty()) reports::WriteOutputs(folder, RenderedFiles(output));
}

config::ResolvedConfig ResolveRequest(const config::ConfigRequest& request) {
  return config::ResolveConfig(request, sim::BuiltinScenarioPatch);
}

}  // namespace dctsync::apps
