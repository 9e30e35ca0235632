// `dctsync design`: linear analysis of the transport loop (or a user plant).

#include <iostream>
#include <memory>

#include "apps/cli_common.hpp"

namespace dctsync::apps {

void RegisterDesignCommand(CLI::App& app, CommandBody& selected) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = app.add_subcommand(
      "design", "Linear analysis: G_t(s), ZOH with delays, root locus and k_max, margins, S/T, step, tuning rules");
  AddCommonOptions(*command, *options);
  command->callback([options, &selected] {
    selected = [options] {
      const auto request = Request(*options);
      ResolveRequest(request);  // bad input is reported before the progress line
      if (ShowProgress(*options))
        std::cerr << "dctsync design: analysing the loops (margins, k_max, steps, stabilizing regions) ...\n";
      const auto folder = OutputFolder(*options, "design");
      return Finish(folder, RunDesignCommand(request, folder));
    };
  });
}

}  // namespace dctsync::apps
