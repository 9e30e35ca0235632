#pragma once
// A scenario over N dog-tooth offsets spread evenly over one pitch (scenario.tooth_offset_fraction =
// (i + ½)/N): whether a controller engages cleanly is a probability over the offset, which no
// sensor of the control unit sees, not the outcome of one draw.

#include <string>
#include <vector>

#include "sim/closed_loop/closed_loop.hpp"
#include "sim/config/config.hpp"
#include "sim/metrics/proportion.hpp"

namespace dctsync::sim {

/// One requested gear over the offsets: the runs' metrics and the shares of clean and clashing ones.
struct ToothOffsetGear {
  Gear gear = Gear::kPositive;
  std::vector<closed_loop::EngagementMetrics> runs;  // one per offset, in offset order
  metrics::Proportion clean;           // engaged cleanly
  metrics::Proportion clash;           // a tooth ratcheted
  metrics::Proportion undisturbed;     // engaged, no tooth ratcheted and no bounce (Q1)
};

/// The study: N offsets, each gear request's results, and whether every run finished ok.
struct ToothOffsetStudy {
  int offsets = 0;
  bool all_runs_ok = true;
  std::string failed;  // the first run that did not finish ok, and why
  std::vector<ToothOffsetGear> per_gear;  // in request order
};

/// Runs `config`'s scenario at `offsets` ≥ 1 tooth offsets (the closed loop, without traces).
ToothOffsetStudy RunToothOffsets(const config::Config& config, int offsets);

/// Returns metrics.json's `tooth_offsets` object: per gear the probabilities with their 95 % Wilson
/// intervals and the distributions (min, p50, p95, max) of the engagement metrics over the offsets.
config::Json ToothOffsetsJson(const ToothOffsetStudy& study);

}  // namespace dctsync::sim
