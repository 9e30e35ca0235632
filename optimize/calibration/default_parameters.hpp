#pragma once
// The parameters fitted when calibrate.parameters is empty, by the kinds of the experiments.

#include <vector>

#include "sim/config/config.hpp"

namespace dctsync::optimize::calibration {

/// Returns the default set around `base.plant`: for open-loop logs the transport (T_ad, a_h, the
/// fork's viscous and Coulomb friction, the sleeve's friction, the detent magnitude and its
/// breakpoints as factors on the table), for coast-down logs the drag law (its three
/// coefficients at 40 °C and ν(100 °C), which sets its temperature law).
std::vector<sim::CalibrateParameterParams> DefaultParameters(const config::Config& base, bool open_loop, bool coast_down);

}  // namespace dctsync::optimize::calibration
