// The dog teeth inside the plant's integrator: mirror symmetry of a whole engagement, and ratcheting
// that counts the teeth passing under a sleeve pressed on the tips.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/plant/plant.hpp"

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
        if (a[i].side != 0) {  // fork events have no side
          EXPECT_NEAR(a[i].slip_rad_per_s, -b[i].slip_rad_per_s, 1e-6) << i;
        }
        EXPECT_EQ(a[i].flank, -b[i].flank) << i;
        if (std::isfinite(a[i].tooth_offset_m)) {
          EXPECT_NEAR(a[i].tooth_offset_m, -b[i].tooth_offset_m, scale) << i;
        }
      }
    }
  EXPECT_GT(touches, 8);  // the cases do reach the teeth
}

// A sleeve pressed on a wide tip land (6 of the 7 mm pitch) while the gear turns under it: it slides the
// tips, ratchets one tooth as the ridge passes (the offset there is ±p/2), stays on the land beyond it,
// and the land's friction dissipates μ_c·N·(r·∫|slip|dt), N the force pressing it (the fork's 100 N and
// the detent's pull there; the landing impact aside).
TEST(PlantTeeth, SlidingTheTipsRatchetsAtTheRidgeAndDissipatesTheFrictionWork) {
  PlantParams p;
  p.shafts.drag.static_torque_N_m = 0.0;
  p.shafts.drag.viscous_coefficient_N_m_s = 0.0;
  p.shafts.drag.churning_coefficient = 0.0;
  auto& teeth = p.sleeve.dog_teeth;
  teeth.restitution = 0.0;  // it rests on the land at the first touch
  teeth.tip_flat_m = 6.0e-3;
  const Plant plant(p, PlantSetup{});
  const double pitch = plant.teeth().pitch_m();
  for (const int direction : {1, -1}) {
    SCOPED_TRACE("slip direction " + std::to_string(direction));
    PlantState s = plant.InitialState(plant.shafts().Reference(1) + direction * 40.0);
    const double push = 100.0, start = plant.teeth().tip_m() - 1e-7;
    s.x.sleeve_position_m = start;
    s.x.sleeve_velocity_m_per_s = 1e-3;
    s.x.fork_position_m = start + push / p.coupling.stiffness_N_per_m;
    s.mode.passed_sync_side = 1;
    s.tooth_anchor_m[0] = direction * 0.7e-3;  // just onto the land, moving towards the ridge
    s.p1_valve_request_Pa = s.x.p1_Pa = push / p.hydraulics.area_1_m2;
    plant.Settle(s, nullptr);
    std::vector<PlantEvent> events;
    ASSERT_EQ(plant.Advance(s, 2.5e-3, &events).status, AdvanceStatus::kOk);
    EXPECT_EQ(s.mode.sleeve, SleeveMode::kOnTip);
    int ratchets = 0;
    double touch_s = -1.0;
    for (const PlantEvent& e : events) {
      if (e.kind == PlantEventKind::kToothTouch && touch_s < 0.0) touch_s = e.t_s;
      if (e.kind != PlantEventKind::kToothRatchet) continue;
      ++ratchets;
      EXPECT_NEAR(std::abs(e.tooth_offset_m), 0.5 * pitch, 1e-9);
    }
    EXPECT_EQ(ratchets, 1);
    ASSERT_GE(touch_s, 0.0);
    // The slide's friction work from the touch on, against the energy booked (the landing impact's
    // share, ½·m_s·(1 mm/s)² ≈ 1e-7 J, aside).
    const double travel = std::abs(plant.ToothOffset(s, s.x, 1) - direction * 0.7e-3 - (direction > 0 ? -pitch : pitch));
    const double normal = -plant.Signals(s.mode, s.x).dogging_force_N;
    EXPECT_GT(normal, push);
    EXPECT_NEAR(s.tooth_energy_J[0], teeth.chamfer_friction * normal * travel, 2e-3 * teeth.chamfer_friction * normal * travel);
  }
}

}  // namespace
}  // namespace dctsync::sim::plant
