// dctsync: design, simulate and tune the control of a DCT synchronizer.

#include <exception>
#include <iostream>

#include "apps/cli_common.hpp"
#include "sim/config/input_error.hpp"

int main(int argc, char** argv) {
  using namespace dctsync::apps;
  CLI::App app{"dctsync " DCTSYNC_VERSION
               " — design, simulation and tuning workbench for a dual-clutch-transmission synchronizer\n"
               "(after Gustavsson, Linköping 2009, LITH-ISY-EX--09/4191--SE)"};
  app.set_version_flag("--version", "dctsync " DCTSYNC_VERSION);
  app.require_subcommand(1);
  CommandBody selected;
  for (CommandRegistrar add : {RegisterConfigCommand, RegisterScenariosCommand, RegisterDesignCommand,
                               RegisterSimulateCommand, RegisterReproduceCommand, RegisterTuneCommand,
                               RegisterSweepCommand, RegisterCalibrateCommand, RegisterReportCommand})
    add(app, selected);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }
  try {
    return selected();
  } catch (const dctsync::config::InputError& e) {
    std::cerr << "dctsync: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "dctsync: internal error: " << e.what() << "\n";
    return kInternalError;
  }
}
