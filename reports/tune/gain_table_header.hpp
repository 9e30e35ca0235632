#pragma once
// gain_table.h of `dctsync tune`: the tuned gain table as a C99 header for controller software.

#include <string>

#include "optimize/tuning/tune_run.hpp"

namespace dctsync::reports {

/// Returns gain_table.h: a struct type with units in its field names, one `static const`
/// initializer block per operating point (the tuned transport PID per state and the seven
/// manual-controller parameters), the point count and an inline accessor. Plain C99 that compiles
/// alone with `cc -std=c99 -Wall -Werror -c`; numbers round-trip (17 significant digits).
std::string GainTableHeader(const optimize::TuneResult& result, const std::string& dctsync_version);

}  // namespace dctsync::reports
