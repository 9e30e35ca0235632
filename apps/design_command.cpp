// `dctsync design`: linear analysis of the transport loop (or a user plant).

#include "apps/cli_common.hpp"

namespace dctsync::apps {

void RegisterDesignCommand(CLI::App&, CommandBody&) {}

}  // namespace dctsync::apps
