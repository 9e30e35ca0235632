#pragma once
// JSON documents as files hold them: nlohmann's two-space layout, numbers in the shortest form that
// round-trips (nlohmann's Grisu2 writes a digit too many for about 3 doubles in 10000).

#include <string>

#include "sim/config/fields.hpp"

namespace dctsync::config {

/// Returns `document` indented by two spaces with a final newline; doubles as ShortestNumber
/// (with ".0" when integral, so they stay floating point), non-finite doubles as null.
std::string JsonText(const Json& document);

}  // namespace dctsync::config
