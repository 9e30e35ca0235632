// `dctsync simulate [--scenario NAME]`: the closed loop (control software + plant) -> metrics.json, trace.csv;
// `--open-loop`: the plant alone under scenario.pressure_profile.

#include <memory>

#include "apps/cli_common.hpp"

namespace dctsync::apps {

void RegisterSimulateCommand(CLI::App& app, CommandBody& selected) {
  struct Options {
    CommonOptions common;
    bool open_loop = false;
    std::optional<std::string> scenario;
    int tooth_offsets = 0;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("simulate", "Simulate a scenario in closed loop (or --open-loop); writes metrics.json and trace.csv");
  AddCommonOptions(*command, options->common);
  command->add_flag("--open-loop", options->open_loop,
                    "Drive the plant alone with scenario.pressure_profile (no controller)");
  command->add_option("--scenario", options->scenario, "Apply a built-in scenario first (see `dctsync scenarios`)");
  command->add_option("--tooth-offsets", options->tooth_offsets,
                      "Also run the scenario at N dog-tooth offsets spread over one pitch and report P(clean), "
                      "P(clash) and the distributions in metrics.json (tooth_offsets)")
      ->check(CLI::Range(1, 100000));
  command->callback([options, &selected] {
    selected = [options] {
      const SimulateOptions simulate{.open_loop = options->open_loop, .record_trace = true,
                                    .tooth_offsets = options->tooth_offsets};
      return Finish(OutputFolder(options->common, "simulate"),
                    RunSimulateCommand(Request(options->common, options->scenario), simulate));
    };
  });
}

}  // namespace dctsync::apps
