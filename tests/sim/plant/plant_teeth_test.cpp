// The dog teeth inside the plant's integrator: mirror symmetry of a whole engagement, and ratcheting
// that follows the teeth passing under a sleeve pressed on the tips.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/closed_loop/closed_loop.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/plant/plant.hpp"
#include "sim/plant/trace_recorder.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::sim::plant {
namespace {

// A sleeve just past the synchronization position on `side`, moving out at 0.05 m/s with the fork
// pressing 100 N behind it, slip `slip` to that gear, tooth offset y₀ = `offset`; drag-free shafts, so
// that only the slip (not ω_i itself) enters the motion.
std::vector<PlantEvent> Engage(const Plant& plant, const PlantParams& p, int side, double slip, double offset) {
  PlantState s = plant.InitialState(plant.shafts().Reference(side) + slip);
  const double push = 100.0, start = side * 3.2e-3;
  s.x.sleeve_position_m = start;
  s.x.sleeve_velocity_m_per_s = side * 0.05;
  s.x.fork_position_m = start + side * push / p.coupling.stiffness_N_per_m;
  s.x.fork_velocity_m_per_s = side * 0.05;
  s.mode.fork = ForkMode::kSliding;
  s.mode.fork_direction = side;
  s.mode.passed_sync_side = side;
  s.tooth_anchor_m[side > 0 ? 0 : 1] = offset;  // y at t = 0, θ_i = 0
  const double pressure = push / p.hydraulics.area_1_m2;
  if (side > 0) s.p1_valve_request_Pa = s.x.p1_Pa = pressure;
  else s.p2_valve_request_Pa = s.x.p2_Pa = pressure;
  plant.Settle(s, nullptr);
  std::vector<PlantEvent> events;
  EXPECT_EQ(plant.Advance(s, 0.05, &events).status, AdvanceStatus::kOk);
  return events;
}

// (y₀, slip, σ) → (−y₀, −slip, −σ) gives the mirrored motion, event for event.
TEST(PlantTeeth, MirroredEngagementIsTheMirrorImage) {
  PlantParams p;
  p.hydraulics.area_2_m2 = p.hydraulics.area_1_m2;  // the actuator mirrored too
  p.shafts.drag.static_torque_N_m = 0.0;
  p.shafts.drag.viscous_coefficient_N_m_s = 0.0;
  p.shafts.drag.churning_coefficient = 0.0;
  const Plant plant(p, PlantSetup{});
  const double pitch = plant.teeth().pitch_m();
  int touches = 0;
  for (const double slip : {0.0, 2.0, -6.0, 25.0})
    for (const double fraction : {0.02, 0.3, 0.45, 0.49}) {
      SCOPED_TRACE("slip " + std::to_string(slip) + ", y0 " + std::to_string(fraction) + " p");
      const auto a = Engage(plant, p, 1, slip, fraction * pitch);
      const auto b = Engage(plant, p, -1, -slip, -fraction * pitch);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].kind, b[i].kind) << i;
        touches += a[i].kind == PlantEventKind::kToothTouch;
        const double scale = 1e-9;
        EXPECT_NEAR(a[i].t_s, b[i].t_s, scale) << i;
        EXPECT_EQ(a[i].side, -b[i].side) << i;
        EXPECT_NEAR(a[i].sleeve_position_m, -b[i].sleeve_position_m, scale) << i;
        EXPECT_NEAR(a[i].sleeve_velocity_m_per_s, -b[i].sleeve_velocity_m_per_s, scale) << i;
        EXPECT_NEAR(a[i].slip_rad_per_s, -b[i].slip_rad_per_s, 1e-6) << i;
        EXPECT_EQ(a[i].flank, -b[i].flank) << i;
        if (std::isfinite(a[i].tooth_offset_m))
          EXPECT_NEAR(a[i].tooth_offset_m, -b[i].tooth_offset_m, scale) << i;
      }
    }
  EXPECT_GT(touches, 8);  // the cases do reach the teeth
}

// With the blocker ring out of play the sleeve meets the teeth at the full slip: pressed on the tip
// land, it ratchets one tooth per pitch the gear turns under it, r·∫|slip|dt/p over its time there
// (within one tooth per stay on the land).
TEST(PlantTeeth, RatchetingFollowsTheTeethPassingUnderTheTips) {
  config::ConfigRequest request;
  request.scenario_name = "normal";
  request.sets = {"plant.sleeve.min_blocking_slip_rad_per_s=10000", "simulation.trace_interval_s=2e-6",
                  "scenario.duration_s=0.5"};
  const config::Config config = config::ResolveConfig(request, BuiltinScenarioPatch).config;
  closed_loop::ClosedLoopOptions options;
  options.record_trace = true;
  const closed_loop::ClosedLoopResult r = closed_loop::RunClosedLoop(config, options);
  ASSERT_EQ(r.status, closed_loop::RunStatus::kOk) << r.message;
  const TraceRecorder& t = *r.trace;
  const double radius = config.plant.sleeve.dog_teeth.pitch_radius_m, pitch = config.plant.sleeve.dog_teeth.pitch_m();
  const double on_tip = static_cast<double>(SleeveMode::kOnTip);
  double travel = 0.0;
  int stays = 0;
  for (std::size_t i = 1; i < t.rows(); ++i) {
    const bool here = t.Value(i - 1, "sleeve_mode") == on_tip && t.Value(i, "sleeve_mode") == on_tip;
    if (t.Value(i, "sleeve_mode") == on_tip && t.Value(i - 1, "sleeve_mode") != on_tip) ++stays;
    if (!here) continue;
    const double dt = t.Value(i, "t_s") - t.Value(i - 1, "t_s");
    travel += 0.5 * dt * radius * (std::abs(t.Value(i, "slip_rad_per_s")) + std::abs(t.Value(i - 1, "slip_rad_per_s")));
  }
  int ratchets = 0;
  for (const PlantEvent& e : r.events) ratchets += e.kind == PlantEventKind::kToothRatchet;
  ASSERT_GT(travel / pitch, 5.0);  // it does slide the tips for several teeth
  EXPECT_LE(std::abs(ratchets - travel / pitch), stays + 1.0) << ratchets << " ratchets, " << travel / pitch
                                                              << " pitches slid over " << stays << " stays";
}

}  // namespace
}  // namespace dctsync::sim::plant
