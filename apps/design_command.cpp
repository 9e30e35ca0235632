// `dctsync design`: linear analysis of the transport loop (or a user plant).

#include <iostream>
#include <memory>

#include "apps/cli_common.hpp"
#include "reports/design/design_html.hpp"
#include "reports/design/design_report.hpp"
#include "reports/io/atomic_file.hpp"

namespace dctsync::apps {

void RegisterDesignCommand(CLI::App& app, CommandBody& selected) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = app.add_subcommand(
      "design", "Linear analysis: G_t(s), ZOH with delays, root locus and k_max, margins, S/T, step, tuning rules");
  AddCommonOptions(*command, *options);
  command->callback([options, &selected] {
    selected = [options] {
      const auto resolved = LoadConfig(*options);
      const auto study = sim::RunDesignStudy(resolved.config);
      const auto folder = OutputFolder(*options, "design");
      const auto json = reports::DesignJson(study, resolved.config);
      reports::WriteOutputs(folder, {{"design.json", json.dump(2) + "\n"},
                                     {"design.md", reports::DesignMarkdown(study)},
                                     {"design.html", reports::DesignHtml(json)}});
      std::cerr << "dctsync design: wrote " << (folder / "design.json").string() << ", design.md and design.html\n";
      return kSuccess;
    };
  });
}

}  // namespace dctsync::apps
