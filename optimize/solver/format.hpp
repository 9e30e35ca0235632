#pragma once
// Number formatting for messages (shortest round-trip form, "inf", "nan").

#include <string>

namespace dctsync::optimize {

/// Returns x formatted for a user-facing message, e.g. "0.1", "-inf", "nan", "1e+20".
std::string FormatNumber(double x);

}  // namespace dctsync::optimize
