#pragma once
// Hydraulics (thesis 2.1.1): two lines, each a first-order valve lag a_h behind its request
// delayed by T_ad (eq. 2.1), saturated to [0, p_max]; the piston force A_1·p_1 − A_2·p_2 (eq. 2.2).

#include "sim/params/plant_params.hpp"

namespace dctsync::sim::plant {

/// The two hydraulic lines and the piston.
class Hydraulics {
 public:
  /// Builds the lines from validated parameters.
  explicit Hydraulics(const HydraulicsParams& params);

  /// Returns `request_Pa` clamped to what the supply can deliver, [0, p_max].
  double Saturate(double request_Pa) const;
  /// Returns exp(−dt/a_h), the lag's decay over `dt_s` seconds.
  double Decay(double dt_s) const;
  /// Returns the exact solution of eq. 2.1 after a step whose decay is `decay`, in Pa.
  static double PressureAfter(double pressure_Pa, double request_Pa, double decay) {
    return request_Pa + (pressure_Pa - request_Pa) * decay;
  }
  /// Returns dp/dt of eq. 2.1 in Pa/s for a line at `pressure_Pa` following `request_Pa`.
  double PressureRate(double pressure_Pa, double request_Pa) const { return (request_Pa - pressure_Pa) / time_constant_s_; }
  /// Returns the piston force A_1·p_1 − A_2·p_2 in N (eq. 2.2).
  double PistonForce(double p1_Pa, double p2_Pa) const { return area_1_m2_ * p1_Pa - area_2_m2_ * p2_Pa; }

  double delay_s() const { return delay_s_; }
  double max_pressure_Pa() const { return max_pressure_Pa_; }

 private:
  double delay_s_;
  double time_constant_s_;
  double max_pressure_Pa_;
  double area_1_m2_;
  double area_2_m2_;
};

}  // namespace dctsync::sim::plant
