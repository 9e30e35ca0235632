#include "apps/entry/entry_points.hpp"
#include "reports/design/design_html.hpp"
#include "reports/design/design_report.hpp"
#include "sim/config/input_limits.hpp"

namespace dctsync::apps {
namespace {

// The tuned point of a tune.json already in the output folder, to mark in the region plots;
// nothing when there is none, and a note (not a failure) when it cannot be read.
std::optional<reports::TunedPoint> TunedPointBeside(const std::filesystem::path& folder, RunOutput& output) {
  const auto path = folder / "tune.json";
  if (folder.empty() || !std::filesystem::exists(path)) return std::nullopt;
  std::optional<reports::TunedPoint> point;
  try {
    point = reports::TunedPointOf(config::ParseJsonText(config::ReadInputFile(path), path.string()));
  } catch (const config::InputError&) {
  }
  if (!point) output.messages.push_back("dctsync design: " + path.string() + " holds no tuned before-sync PID; not marked");
  return point;
}

}  // namespace

RunOutput RunDesignCommand(const config::ConfigRequest& request, const std::filesystem::path& folder) {
  const auto resolved = ResolveRequest(request);
  const auto study = sim::RunDesignStudy(resolved.config);
  const auto json = reports::DesignJson(study, resolved.config);
  RunOutput output;
  const auto tuned = TunedPointBeside(folder, output);
  output.files = {{"design.md", reports::DesignMarkdown(study)},
                  {"design.html", reports::DesignHtml(json, tuned)}};
  output.documents = {{"design.json", json}};
  output.messages.push_back("dctsync design: wrote " + (folder / "design.json").string() + ", design.md and design.html");
  return output;
}

}  // namespace dctsync::apps
