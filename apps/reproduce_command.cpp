// `dctsync reproduce`: every docs/reference.md row, the thesis' figure beside ours.

#include <memory>

#include "apps/cli_common.hpp"

namespace dctsync::apps {

void RegisterReproduceCommand(CLI::App& app, CommandBody& selected) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = app.add_subcommand(
      "reproduce", "Run the design analysis and the chapter-5 scenarios; compare with the thesis row by row");
  AddCommonOptions(*command, *options);
  command->callback([options, &selected] {
    selected = [options] {
      const auto folder = OutputFolder(*options, "reproduce");
      return Finish(folder, RunReproduceCommand(Request(*options), folder));
    };
  });
}

}  // namespace dctsync::apps
