#include "apps/cli_common.hpp"

#include <unistd.h>

#include <iostream>

namespace dctsync::apps {

void AddCommonOptions(CLI::App& command, CommonOptions& options) {
  command.add_option("--config", options.config_file, "JSON configuration merged onto the thesis baseline")
      ->type_name("FILE");
  command.add_option("--set", options.sets, "Override one field, e.g. --set plant.hydraulics.delay_s=0.008")
      ->type_name("PATH=VALUE")
      ->take_all()
      ->allow_extra_args(false);
  command.add_option("--out", options.out_dir, "Output folder (created if missing)")->type_name("DIR");
  command.add_flag("--verbose", options.verbose, "Show progress on stderr even when it is not a terminal");
}

config::ConfigRequest Request(const CommonOptions& options, const std::optional<std::string>& scenario) {
  config::ConfigRequest request;
  request.scenario_name = scenario;
  request.config_file = options.config_file;
  request.sets = options.sets;
  return request;
}

config::ResolvedConfig LoadConfig(const CommonOptions& options, const std::optional<std::string>& scenario) {
  return ResolveRequest(Request(options, scenario));
}

int Finish(const std::filesystem::path& folder, const RunOutput& output) {
  WriteRunOutput(folder, output);
  for (const auto& line : output.messages) std::cerr << line << "\n";
  return output.status;
}

std::filesystem::path OutputFolder(const CommonOptions& options, const std::string& command) {
  return options.out_dir ? std::filesystem::path(*options.out_dir)
                         : std::filesystem::path("dctsync-out") / command;
}

bool ShowProgress(const CommonOptions& options) { return options.verbose || ::isatty(STDERR_FILENO); }

}  // namespace dctsync::apps
