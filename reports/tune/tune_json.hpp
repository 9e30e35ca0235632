#pragma once
// tune.json of `dctsync tune` (docs/formats.md): the first operating point at the top level, every
// operating point in full under "operating_points".

#include "optimize/tuning/tune_run.hpp"
#include "sim/config/config.hpp"

namespace dctsync::reports {

/// Returns tune.json for `result` run from `base`: envelope, solver, status, evaluations, seed,
/// wall_s, baseline and tuned of the first point, and per point its summary, variables,
/// constraints, aggregates, cases, loop margins, sync-time bounds, history, line scan, Pareto
/// front, uncertainty set, held-out validation (also at the top level, of the first point) and
/// tuned configuration leaves; non-finite numbers are null, timings are the *wall_s fields;
/// throws std::invalid_argument when `result` has no operating point.
config::Json TuneJson(const optimize::TuneResult& result, const config::Config& base);

/// Returns tuned_config.json of one point: only the leaves the design vector sets (and
/// controller.transport.derive_from_model = false when it sets transport gains), so that
/// `--config` with it changes nothing else of a scenario.
config::Json TunedConfigJson(const optimize::TunePointResult& point);

}  // namespace dctsync::reports
