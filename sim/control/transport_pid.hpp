#pragma once
// Discrete transport PID of eq. 4.10 (backward Euler).

#include "sim/control/transport_gains.hpp"

namespace dctsync::sim {

/// u_k = K (e_k + K_i T_s Σ_{j≤k} e_j + K_d (e_k − e_{k−1})/T_s), eq. 4.10 with erratum 2 (the
/// integrator is K_i T_s z/(z−1), so the sum includes the current error).
///
/// The sum restarts at zero whenever the integral part is (re-)enabled; the derivative uses
/// e_{k−1} = e_k on the first sample after Reset() (no kick when the controller is switched in).
class TransportPid {
 public:
  /// Creates a controller running at `sample_time_s` (> 0).
  explicit TransportPid(double sample_time_s);

  /// Returns u_k in N for error `error_m` = reference − position, with `gains`; the integral part
  /// is used only while `integral_enabled`.
  double Step(double error_m, const PidGains& gains, bool integral_enabled);
  /// Forgets the previous error and the integral (ControllerTenable low).
  void Reset();

  double error_sum_m() const { return sum_; }

 private:
  double ts_;
  double sum_ = 0.0;
  double previous_error_ = 0.0;
  bool has_previous_ = false;
  bool integral_was_enabled_ = false;
};

}  // namespace dctsync::sim
