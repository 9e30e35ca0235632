#pragma once
// calibrate.html: measured against simulated signals before and after, residuals, the interval
// table, the correlation map and the undetermined combinations.

#include <string>

#include "optimize/calibration/calibration_run.hpp"

namespace dctsync::reports {

/// Returns calibrate.html for `result`.
std::string CalibrateHtml(const optimize::calibration::CalibrationResult& result);

}  // namespace dctsync::reports
