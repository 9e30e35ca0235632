// `dctsync design`: linear analysis of the transport loop (or a user plant).

#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/cli_common.hpp"
#include "reports/design/design_html.hpp"
#include "reports/design/design_report.hpp"
#include "reports/io/atomic_file.hpp"
#include "sim/config/input_limits.hpp"

namespace dctsync::apps {
namespace {

// The tuned point of a tune.json already in the output folder, to mark in the region plots;
// nothing when there is none, and a note (not a failure) when it cannot be read.
std::optional<reports::TunedPoint> TunedPointBeside(const std::filesystem::path& folder) {
  const auto path = folder / "tune.json";
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::optional<reports::TunedPoint> point;
  try {
    point = reports::TunedPointOf(config::ParseJsonText(config::ReadInputFile(path), path.string()));
  } catch (const config::InputError&) {
  }
  if (!point) std::cerr << "dctsync design: " << path.string() << " holds no tuned before-sync PID; not marked\n";
  return point;
}

}  // namespace

void RegisterDesignCommand(CLI::App& app, CommandBody& selected) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = app.add_subcommand(
      "design", "Linear analysis: G_t(s), ZOH with delays, root locus and k_max, margins, S/T, step, tuning rules");
  AddCommonOptions(*command, *options);
  command->callback([options, &selected] {
    selected = [options] {
      const auto resolved = LoadConfig(*options);
      if (ShowProgress(*options))
        std::cerr << "dctsync design: analysing the loops (margins, k_max, steps, stabilizing regions) ...\n";
      const auto study = sim::RunDesignStudy(resolved.config);
      const auto folder = OutputFolder(*options, "design");
      const auto json = reports::DesignJson(study, resolved.config);
      reports::WriteOutputs(folder, {{"design.json", json.dump(2) + "\n"},
                                     {"design.md", reports::DesignMarkdown(study)},
                                     {"design.html", reports::DesignHtml(json, TunedPointBeside(folder))}});
      std::cerr << "dctsync design: wrote " << (folder / "design.json").string() << ", design.md and design.html\n";
      return kSuccess;
    };
  });
}

}  // namespace dctsync::apps
