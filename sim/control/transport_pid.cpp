#include "sim/control/transport_pid.hpp"

#include <stdexcept>

namespace dctsync::sim {

TransportPid::TransportPid(double sample_time_s) : ts_(sample_time_s) {
  if (!(sample_time_s > 0.0)) throw std::invalid_argument("TransportPid: sample time must be > 0");
}

double TransportPid::Step(double error_m, const PidGains& gains, bool integral_enabled) {
  if (!has_previous_) {
    previous_error_ = error_m;
    has_previous_ = true;
  }
  if (integral_enabled && !integral_was_enabled_) sum_ = 0.0;  // reset when (re-)enabled
  integral_was_enabled_ = integral_enabled;
  double integral = 0.0;
  if (integral_enabled) {
    sum_ += error_m;
    integral = gains.Ki_per_s * ts_ * sum_;
  }
  const double derivative = gains.Kd_s * (error_m - previous_error_) / ts_;
  previous_error_ = error_m;
  return gains.K_N_per_m * (error_m + integral + derivative);
}

void TransportPid::Reset() {
  sum_ = 0.0;
  previous_error_ = 0.0;
  has_previous_ = false;
  integral_was_enabled_ = false;
}

}  // namespace dctsync::sim
