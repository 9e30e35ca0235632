#pragma once
// The fields every JSON output carries: the dctsync version and the full resolved configuration.

#include "sim/config/config.hpp"

namespace dctsync::reports {

using config::Json;

/// Returns {"dctsync_version": ..., "config": {...}} to which a command adds its results.
Json Envelope(const config::Config& config);

/// Returns the value as JSON, or null when it is absent (JSON has no infinity).
Json OrNull(const std::optional<double>& value);

}  // namespace dctsync::reports
