// `dctsync config --dump`: the full resolved configuration as JSON on stdout.

#include <iostream>
#include <memory>

#include "apps/cli_common.hpp"
#include "sim/config/json_text.hpp"

namespace dctsync::apps {

void RegisterConfigCommand(CLI::App& app, CommandBody& selected) {
  struct Options {
    CommonOptions common;
    bool dump = false;
    std::optional<std::string> scenario;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("config", "Resolve and check a configuration");
  AddCommonOptions(*command, options->common);
  command->add_flag("--dump", options->dump, "Print the full resolved configuration, every field present");
  command->add_option("--scenario", options->scenario, "Apply a built-in scenario first (see `dctsync scenarios`)");
  command->callback([options, &selected] {
    selected = [options] {
      const auto resolved = LoadConfig(options->common, options->scenario);
      if (options->dump) std::cout << config::JsonText(config::WriteJson(resolved.config));
      else std::cerr << "configuration is valid (use --dump to print it)\n";
      return kSuccess;
    };
  });
}

}  // namespace dctsync::apps
