#pragma once
// The cases of a sweep: which value every axis takes in case i (grid, Monte Carlo, Latin
// hypercube, one-at-a-time), drawn from the config seed by case index alone.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/config/config_loader.hpp"

namespace dctsync::optimize::sweep {

/// How an axis was given.
enum class AxisKind { kValues, kRange, kFactor };

/// One swept leaf, checked against the base configuration.
struct SweepAxis {
  std::string path;
  AxisKind kind = AxisKind::kValues;
  std::vector<double> values;      // kValues
  double low = 0.0, high = 0.0;    // kRange: min and max; kFactor: factor_min and factor_max
  int count = 0;                   // grid points of a range
};

/// One axis in one case: an absolute value, or a factor on each scenario's nominal value.
struct AxisPoint {
  double value = 0.0;
  bool factor = false;
};

/// The checked axes and how many cases the mode makes of them.
struct SweepPlan {
  sim::SweepMode mode = sim::SweepMode::kGrid;
  std::vector<SweepAxis> axes;
  std::size_t cases = 0;
  std::uint64_t seed = 0;
  std::vector<std::vector<std::uint32_t>> strata;  // latin_hypercube: strata[axis][case]

  /// Returns every axis' point in case `case_index` (< cases); the same for any jobs, shard or rank.
  std::vector<AxisPoint> CasePoint(std::size_t case_index) const;
};

/// Returns the value at config path `path` ("scenario.gear_requests[1].time_s") in `document`, or nullptr.
const config::Json* FindLeaf(const config::Json& document, const std::string& path);

/// Checks config.sweep against every scenario's resolved base (`bases`, one per sweep scenario)
/// and returns its plan; throws config::InputError naming the field, the value and the rule for
/// no axes, an unknown path, a non-numeric or integer leaf a range cannot set, a factor on a
/// missing nominal, or a grid of more than 1e8 cases.
SweepPlan MakeSweepPlan(const config::Config& config, const std::vector<config::ResolvedConfig>& bases);

}  // namespace dctsync::optimize::sweep
