#pragma once
// PID controllers in the thesis' parallel form with the gain K separable (shape C0 at K = 1).

#include <string>

#include "design/discrete_transfer_function.hpp"
#include "design/transfer_function.hpp"

namespace dctsync::design {

/// C = K·(1 + Ki/s + Kd·s) (thesis eq. 4.8); Ki = 0 gives PD, Kd = 0 PI, both 0 a pure gain.
struct PidController {
  double K = 1.0;
  double Ki_per_s = 0.0;
  double Kd_s = 0.0;
};

/// Checks K, Ki_per_s and Kd_s are finite and Ki_per_s, Kd_s >= 0; throws std::invalid_argument
/// naming the field, the value and the rule.
void Validate(const PidController& pid);
/// Returns "gain", "PI", "PD" or "PID" from which terms are nonzero.
std::string Kind(const PidController& pid);
/// Returns the same controller with gain K replaced (e.g. 1 for the loop shape C0).
PidController WithGain(const PidController& pid, double K);
/// Returns K(Kd s² + s + Ki)/s, or K(Kd s + 1) without integral action (improper for PD: fine
/// inside a loop with a strictly proper plant); throws like Validate.
TransferFunction ContinuousPid(const PidController& pid);
/// Returns the backward-Euler discretisation of eq. 4.10,
/// K(1 + Ki·T·z/(z − 1) + Kd·(z − 1)/(T·z)), at sample_time_s. Thesis erratum 2: the printed
/// integrator Ki/((1 − z)/T) is wrong; the backward-Euler integrator is Ki·T·z/(z − 1), as the
/// underbrace of eq. 4.10 shows. Throws like Validate and for sample_time_s <= 0.
DiscreteTransferFunction DiscretePid(const PidController& pid, double sample_time_s);

}  // namespace dctsync::design
