#pragma once
// calibrate.json (CONTRACTS.md "calibrate"): estimates with intervals, correlations, singular
// values, undetermined combinations, the error per experiment and signal, the solver's summary.

#include "optimize/calibration/calibration_run.hpp"
#include "sim/config/config.hpp"

namespace dctsync::reports {

/// Returns calibrate.json for `result` of a run with `config`.
config::Json CalibrateJson(const config::Config& config, const optimize::calibration::CalibrationResult& result);

}  // namespace dctsync::reports
