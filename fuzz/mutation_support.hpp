#pragma once
// What the structure-aware mutators draw from: the baseline configuration (every key, a valid
// value of every leaf) and values at the edges of every rule.

#include <random>
#include <string>
#include <vector>

#include "sim/config/config.hpp"

namespace dctsync::fuzz {

/// Every leaf of the baseline configuration as a path ("plant.fork.mass_kg", "scenario.gear_requests[0].time_s").
const std::vector<std::string>& BaselineLeafPaths();

/// The baseline configuration as JSON.
const config::Json& BaselineJson();

/// Returns a value a rule is likely to sit next to: 0, ±1, the edges of int and double, a
/// power of ten, a scaled copy of `near`, a string, a list or null.
config::Json EdgeValue(std::minstd_rand& random, const config::Json& near);

/// Returns the JSON node of the baseline at `path`, or null when there is none.
config::Json BaselineAt(const std::string& path);

}  // namespace dctsync::fuzz
