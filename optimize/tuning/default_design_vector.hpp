#pragma once
// The default design vector of `dctsync tune`: the transport PID of every transport state and the
// seven parameters of the manual synchronization controller, and the state machine's post-release
// motion, bounded around the baseline.

#include <vector>

#include "optimize/tuning/design_vector.hpp"

namespace dctsync::optimize {

/// Returns the config path of a transport state's PID group, e.g. "controller.transport.engaging".
const std::vector<std::string>& TransportStatePaths();

/// Returns the largest f_max the actuator can deliver without saturating the active line with the
/// idle line at its back pressure, on both sides (CheckAgainstPlant's rules), in N.
double ReachableSyncForceLimit_N(const config::Config& config);

/// Returns K, K_i, K_d of the four transport states (±1, ±3, ±4, 10) and f_0, f_ss, f_max, f_end,
/// k_s,lo, k_s,hi, Ω_end, with bounds around the values in `base` (the thesis baseline: ZN seed
/// and section-5 values). The force bounds are split at the midpoints between the baseline forces
/// so that every point inside them keeps f_0 <= f_ss <= f_max and f_end <= f_ss, and f_max stays
/// below ReachableSyncForceLimit_N; k_s,lo and k_s,hi are split at their geometric mean. With
/// controller.transport.feedback = kalman, also the predictor's three noise parameters (×/÷ 10).
/// Last, the post-release motion: the engaging ramp rate, the integral delays of ±3 and ±4 and the
/// ±3 -> ±4 handover offset.
std::vector<DesignVariable> DefaultDesignVariables(const config::Config& base);

}  // namespace dctsync::optimize
