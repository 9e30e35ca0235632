#pragma once
// Numerical options of the closed-loop and open-loop simulators.

#include <cstdint>

#include "sim/config/fields.hpp"

namespace dctsync::sim {

using config::Rule;

/// What a clean engagement may show at most (docs/reference.md, engagement quality), besides meshing with
/// no tooth ratcheted and no bounce: beyond any of these the gear engaged but clashed, and
/// metrics.json names the tolerance.
struct CleanEngagementParams {
  // Slip when the splines mesh: about 30 rpm, the speed difference below which transmission
  // controllers commonly treat the shafts as synchronous; above it the lock is an audible clash.
  double max_slip_at_lock_rad_per_s = 3.0;
  // Peak chamfer force while indexing the dog teeth over the peak synchronization force: the
  // "double bump" that synchronizer design practice keeps at or below 1/3 (docs/reference.md).
  double max_second_force_peak_ratio = 1.0 / 3.0;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("max_slip_at_lock_rad_per_s", s.max_slip_at_lock_rad_per_s, Rule::NonNegative(), "rad/s");
    v.Number("max_second_force_peak_ratio", s.max_second_force_peak_ratio, Rule::NonNegative(), "");
  }
};

/// How the plant integrates the free sleeve (sliding or stuck fork, no contact).
enum class FreeMotion : std::uint8_t {
  kExact,  // linear parts in closed form between located events (detent breakpoints included)
  kRk4,    // classical RK4 at max_step_s: the reference integrator of the accuracy gate
};

/// Most integration steps of one simulation, scenario.duration_s over the smaller of max_step_s
/// and the controller's sample time (seconds of CPU at the measured ~0.1 µs per step).
inline constexpr double kMaxSimulationSteps = 1.0e8;
/// Most rows of one trace.csv (about 0.5 GB of CSV).
inline constexpr double kMaxTraceRows = 2.0e6;

/// Integration and recording options.
struct SimulationParams {
  // Upper bound on the plant integration step (RK4; valve lag exact; events located; end-stop
  // impacts in closed form). The fastest remaining mode, fork–sleeve at |λ| ≈ 900 1/s, gives
  // h·|λ| ≈ 0.09 at 1e-4 s. Measured (open loop, 6 bar engagement): halving 1e-4 s changes the
  // sync time by 0.01 % and both impact speeds by < 0.001 % (issue #3 asks < 0.2 %); 2e-4 s is
  // still within 0.08 %. Raised from 2e-5 s for the 0.5 ms per simulated second target.
  double max_step_s = 1.0e-4;
  // The free sleeve: "exact" takes steps up to 32·max_step_s (as while the sleeve is held), solving
  // hydraulic lag, fork–sleeve spring/damper, viscous frictions and the detent segment exactly, with
  // only ω_i by RK4; "rk4" integrates it as before (tests/sim/closed_loop/accuracy_gate_test.cpp).
  FreeMotion free_motion = FreeMotion::kExact;
  // Trace sampling interval; 0 records one row per controller sample.
  double trace_interval_s = 0.0;
  // A state leaving these bounds is reported as status "diverged".
  double max_abs_position_m = 0.05;
  double max_abs_speed_rad_per_s = 5000.0;
  // A sleeve rebounding from an end stop slower than this comes to rest against it (ends the
  // geometric series of ever smaller bounces; 1 mm/s rebounds for < 0.1 ms under 10 N).
  double contact_rest_speed_m_per_s = 1.0e-3;
  CleanEngagementParams clean_engagement;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("max_step_s", s.max_step_s, Rule::Above(0.0, 1.0e-2), "s");
    v.Choice("free_motion", s.free_motion,
             config::Choices<FreeMotion>{{"exact", FreeMotion::kExact}, {"rk4", FreeMotion::kRk4}});
    v.Number("trace_interval_s", s.trace_interval_s, Rule::NonNegative(), "s");
    v.Number("max_abs_position_m", s.max_abs_position_m, Rule::Positive(), "m");
    v.Number("max_abs_speed_rad_per_s", s.max_abs_speed_rad_per_s, Rule::Positive(), "rad/s");
    v.Number("contact_rest_speed_m_per_s", s.contact_rest_speed_m_per_s, Rule::Positive(), "m/s");
    v.Group("clean_engagement", s.clean_engagement);
  }
};

}  // namespace dctsync::sim
