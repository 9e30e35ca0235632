#pragma once
// Numerical options of the closed-loop and open-loop simulators.

#include "sim/config/fields.hpp"

namespace dctsync::sim {

using config::Rule;

/// Integration and recording options.
struct SimulationParams {
  // Upper bound on the plant integration step. The fork–sleeve mode (k_fs, reduced mass) is near
  // 130 Hz; 2e-5 s resolves it and the end-stop contact to well within the convergence target.
  double max_step_s = 2.0e-5;
  // Trace sampling interval; 0 records one row per controller sample.
  double trace_interval_s = 0.0;
  // A state leaving these bounds is reported as status "diverged".
  double max_abs_position_m = 0.05;
  double max_abs_speed_rad_per_s = 5000.0;
  // A sleeve rebounding from an end stop slower than this comes to rest against it (ends the
  // geometric series of ever smaller bounces; 1 mm/s rebounds for < 0.1 ms under 10 N).
  double contact_rest_speed_m_per_s = 1.0e-3;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("max_step_s", s.max_step_s, Rule::Above(0.0, 1.0e-2), "s");
    v.Number("trace_interval_s", s.trace_interval_s, Rule::NonNegative(), "s");
    v.Number("max_abs_position_m", s.max_abs_position_m, Rule::Positive(), "m");
    v.Number("max_abs_speed_rad_per_s", s.max_abs_speed_rad_per_s, Rule::Positive(), "rad/s");
    v.Number("contact_rest_speed_m_per_s", s.contact_rest_speed_m_per_s, Rule::Positive(), "m/s");
  }
};

}  // namespace dctsync::sim
