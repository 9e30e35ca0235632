#pragma once
// tune.uncertainty_from: the robust tune's uncertainty set narrowed (or widened) to what a
// calibration left open, so the tune covers the calibrated plant's 95 % intervals.

#include <string>
#include <vector>

#include "optimize/tuning/uncertainty_set.hpp"

namespace dctsync::optimize::calibration {

/// Returns `set` with the range of each parameter whose plant leaf `calibrate_json` (a
/// calibrate.json from `source`) estimated as identifiable replaced by its 95 % interval: a truth
/// factor's as the interval over `nominal`'s value of the leaf (a list leaf's, such as the detent
/// forces, over the estimate itself: use with the calibrated_config.json), an absolute sensor
/// value's as the interval itself (cut at 0). Throws config::InputError when the document has no
/// estimates.
std::vector<UncertainParameter> NarrowToCalibration(std::vector<UncertainParameter> set, const config::Config& nominal,
                                                    const config::Json& calibrate_json, const std::string& source);

}  // namespace dctsync::optimize::calibration
