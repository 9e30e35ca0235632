// The plant events: guard functions and their slopes, and the handling of each located event (one
// handler per contact kind: fork friction, blocker ring, chamfers, splines, end stops).

#include <algorithm>
#include <cmath>

#include "sim/plant/plant.hpp"
#include "sim/plant/plant_internal.hpp"

namespace dctsync::sim::plant {

using namespace internal;

void Plant::Jolt(PlantState& s, double input_speed_rad_per_s) const {
  s.impact_impulse_N_m_s += shafts_.inertia_kg_m2() * (input_speed_rad_per_s - s.x.input_speed_rad_per_s);
  s.x.input_speed_rad_per_s = input_speed_rad_per_s;
}

void Plant::Redraw(PlantState& s, int side) const {
  const std::size_t i = Index(side);
  s.dogging_start_m[i] = dogging_.Start(NextUniform(s.rng_state));
  s.dogging_flank[i] = NextUniform(s.rng_state) < 0.5 ? 1 : -1;
  s.dogging_done[i] = false;
}

void Plant::Guards(const PlantState& s, const Kinematics& x, const Evaluation& e, GuardValues& g) const {
  g.fill(kInactive);
  const PlantModes& m = s.mode;
  const double position = x.sleeve_position_m;
  if (m.fork == ForkMode::kSliding) g[kForkStop] = -m.fork_direction * x.fork_velocity_m_per_s;
  else g[kForkBreakaway] = std::abs(e.fork_other_N) - fork_.static_friction_N();
  const bool locked = m.locked_gear != Gear::kNeutral;
  switch (m.sleeve) {
    case SleeveMode::kFree: {
      g[kEndStop] = std::abs(position) - sleeve_.end_stop_m();
      if (ExactFree(s)) {
        const std::size_t segment = free_sleeve_.Segment(s.x.sleeve_position_m);
        g[kDetentBreakpoint] = std::max(position - free_sleeve_.upper_m(segment), free_sleeve_.lower_m(segment) - position);
      }
      if (locked) {
        g[kGearUnlock] = sleeve_.dogging_start_m() - SideOf(m.locked_gear) * position;
        break;
      }
      // A sleeve let through after synchronizing does not arrive again until it has been back inside.
      if (m.passed_sync_side != 1) g[kSyncPositive] = position - sleeve_.sync_position_m();
      if (m.passed_sync_side != -1) g[kSyncNegative] = -position - sleeve_.sync_position_m();
      const int side = SideOf(position);
      if (!s.dogging_done[Index(side)]) g[kDoggingEntry] = side * position - s.dogging_start_m[Index(side)];
      g[kGearLock] = side * position - sleeve_.dogging_end_m();
      break;
    }
    case SleeveMode::kBlocked:
      g[kSynchronized] = -m.slip_sign_at_block * Slip(x, m.side);
      g[kBlockRelease] = -m.side * e.sleeve_other_N;
      break;
    case SleeveMode::kDogging:
      g[kDoggingSeparation] = -e.chamfer_force_N;
      g[kDoggingRetreat] = s.dogging_start_m[Index(m.side)] - m.side * position;
      g[kGearLock] = m.side * position - sleeve_.dogging_end_m();
      break;
    case SleeveMode::kAtEndStop:
      g[kEndStopRelease] = -m.side * e.sleeve_other_N;
      break;
  }
}

void Plant::GuardSlopes(const PlantState& s, const Kinematics& x, const Evaluation& e, GuardValues& d) const {
  // The same guards as Guards sets (an inactive guard has no slope, so no double-crossing search);
  // the chamfer's separation has none in closed form.
  d.fill(0.0);
  const PlantModes& m = s.mode;
  const double position = x.sleeve_position_m, v = x.sleeve_velocity_m_per_s;
  // dF_fs/dt: F_fs is linear in positions and velocities (the rates' velocities and accelerations).
  const double coupling_rate = coupling_.Force(e.rate[0], e.rate[1], e.rate[2], e.rate[3]);
  if (m.fork == ForkMode::kSliding) {
    d[kForkStop] = -m.fork_direction * e.rate[1];
  } else {
    const double piston_rate = hydraulics_.PistonForce(hydraulics_.PressureRate(x.p1_Pa, s.p1_valve_request_Pa),
                                                       hydraulics_.PressureRate(x.p2_Pa, s.p2_valve_request_Pa));
    d[kForkBreakaway] = (e.fork_other_N >= 0.0 ? 1.0 : -1.0) * (piston_rate - coupling_rate);
  }
  switch (m.sleeve) {
    case SleeveMode::kFree: {
      d[kEndStop] = SideOf(position) * v;
      if (m.locked_gear != Gear::kNeutral) {
        d[kGearUnlock] = -SideOf(m.locked_gear) * v;
      } else {
        if (m.passed_sync_side != 1) d[kSyncPositive] = v;
        if (m.passed_sync_side != -1) d[kSyncNegative] = -v;
        if (!s.dogging_done[Index(SideOf(position))]) d[kDoggingEntry] = SideOf(position) * v;
        d[kGearLock] = SideOf(position) * v;
      }
      if (ExactFree(s)) {
        const std::size_t segment = free_sleeve_.Segment(s.x.sleeve_position_m);
        d[kDetentBreakpoint] =
            position - free_sleeve_.upper_m(segment) > free_sleeve_.lower_m(segment) - position ? v : -v;
      }
      return;
    }
    case SleeveMode::kDogging:
      d[kDoggingRetreat] = -m.side * v;
      d[kGearLock] = m.side * v;
      return;
    case SleeveMode::kBlocked:
      // The sleeve rests: of F_s,r only F_fs changes; the slip changes with dω_i/dt.
      d[kSynchronized] = -m.slip_sign_at_block * e.rate[4];
      d[kBlockRelease] = -m.side * coupling_rate;
      return;
    case SleeveMode::kAtEndStop:
      d[kEndStopRelease] = -m.side * coupling_rate;
      return;
  }
}

void Plant::Log(std::vector<PlantEvent>* events, PlantEventKind kind, const Kinematics& x, int side,
                double value) const {
  if (!events) return;
  events->push_back({kind, x.t_s, side, x.sleeve_position_m, x.sleeve_velocity_m_per_s,
                     Slip(x, side == 0 ? 1 : side), value});
}

void Plant::Transition(PlantState& s, int guard, std::vector<PlantEvent>* events) const {
  switch (guard) {
    case kForkStop:
    case kForkBreakaway:
      return OnForkFriction(s, guard, events);
    case kSyncPositive:
    case kSyncNegative:
    case kSynchronized:
    case kBlockRelease:
      return OnBlockerRing(s, guard, events);
    case kDoggingEntry:
    case kDoggingSeparation:
    case kDoggingRetreat:
      return OnChamfer(s, guard, events);
    case kGearLock:
    case kGearUnlock:
      return OnSplines(s, guard, events);
    case kEndStop:
    case kEndStopRelease:
      return OnEndStop(s, guard, events);
    case kDetentBreakpoint:  // the next step's closed form is that of the segment beyond
    default:
      return;
  }
}

void Plant::OnForkFriction(PlantState& s, int guard, std::vector<PlantEvent>* events) const {
  Kinematics& x = s.x;
  PlantModes& m = s.mode;
  const Evaluation e = Evaluate(m, x);
  if (guard == kForkBreakaway) {
    m.fork = ForkMode::kSliding;
    m.fork_direction = e.fork_other_N > 0.0 ? 1 : -1;
    Log(events, PlantEventKind::kForkSlip, x, 0, e.fork_other_N);
    return;
  }
  x.fork_velocity_m_per_s = 0.0;
  if (fork_.Holds(e.fork_other_N)) {
    m.fork = ForkMode::kStuck;
    m.fork_direction = 0;
    Log(events, PlantEventKind::kForkStick, x, 0, e.fork_other_N);
  } else {
    m.fork_direction = e.fork_other_N > 0.0 ? 1 : -1;  // reverses at once: |F_a,r| > f_static
  }
}

void Plant::OnBlockerRing(PlantState& s, int guard, std::vector<PlantEvent>* events) const {
  Kinematics& x = s.x;
  PlantModes& m = s.mode;
  if (guard == kSynchronized || guard == kBlockRelease) {
    Log(events, guard == kSynchronized ? PlantEventKind::kSynchronized : PlantEventKind::kSyncReleased, x, m.side,
        s.peak_sync_force_N);
    if (guard == kSynchronized) m.passed_sync_side = m.side;
    m.sleeve = SleeveMode::kFree;
    m.side = 0;
    return;
  }
  const int side = guard == kSyncPositive ? 1 : -1;
  const double slip = Slip(x, side);
  Redraw(s, side);
  if (std::abs(slip) < sleeve_.min_blocking_slip_rad_per_s()) {
    Log(events, PlantEventKind::kSyncPassed, x, side, 0.0);
    m.passed_sync_side = side;
    return;
  }
  Log(events, PlantEventKind::kSyncArrival, x, side, 0.0);
  x.sleeve_position_m = side * sleeve_.sync_position_m();
  x.sleeve_velocity_m_per_s = 0.0;  // stopped at once by the blocker ring (2.2.1)
  m.sleeve = SleeveMode::kBlocked;
  m.side = side;
  m.slip_sign_at_block = slip > 0.0 ? 1 : -1;
  s.peak_sync_force_N = 0.0;
}

void Plant::OnChamfer(PlantState& s, int guard, std::vector<PlantEvent>* events) const {
  Kinematics& x = s.x;
  PlantModes& m = s.mode;
  if (guard == kDoggingSeparation || guard == kDoggingRetreat) {
    Log(events, guard == kDoggingSeparation ? PlantEventKind::kDoggingSeparation : PlantEventKind::kDoggingExit, x,
        m.side, s.peak_chamfer_force_N);
    if (guard == kDoggingSeparation) s.dogging_done[Index(m.side)] = true;
    m.sleeve = SleeveMode::kFree;
    m.side = 0;
    m.flank = 0;
    return;
  }
  const int side = SideOf(x.sleeve_position_m);
  const int flank = s.dogging_flank[Index(side)];
  const double outward = side * x.sleeve_velocity_m_per_s;
  const double flank_slip = flank * Slip(x, side);
  if (!dogging_.Touches(outward, flank_slip)) {
    s.dogging_done[Index(side)] = true;  // the shaft turns away faster than the chamfer asks
    return;
  }
  // A chamfer turning into the sleeve throws it back (after < 0) and the fork pushes it in again:
  // a Zeno series of ever weaker touches. A throw-back slower than contact_rest_speed_m_per_s
  // rests on the chamfer instead (as at the end stops), losing J_i·k·|after| of shaft momentum.
  double after = dogging_.SpeedAfterTouch(outward, flank_slip);
  if (after < 0.0 && -after < simulation_.contact_rest_speed_m_per_s) after = 0.0;
  Log(events, PlantEventKind::kDoggingEntry, x, side, after);
  x.sleeve_velocity_m_per_s = side * after;
  Jolt(s, shafts_.Reference(side) + flank * dogging_.turn_rad_per_m() * after);
  s.peak_chamfer_force_N = 0.0;
  m.sleeve = SleeveMode::kDogging;
  m.side = side;
  m.flank = flank;
  // Thrown back, the sleeve leaves the chamfer zone at once (the retreat guard starts at zero and rises):
  // the contact ends at this instant, unless the chamfer force of now pulls (Settle separates), the
  // sleeve left on the zone's boundary (≈1e-16 m from where the entry was located).
  // Left to the integrator, a step longer than the sleeve's reversal under the fork misses the exit.
  // Such a contact carries its impulse (the throw-back speed says how hard) and no force over any
  // interval, so it adds nothing to the peak chamfer force (the double bump): the force its
  // constraint would carry at this instant is mostly the fork–sleeve damper answering the sleeve's
  // velocity jump, c_fs·Δv (≈ 480 of 530 N in `normal`), and that acts between fork and sleeve on the
  // free, retreating sleeve, not on the chamfer.
  if (after < 0.0 && Evaluate(m, x).chamfer_force_N >= 0.0) {
    x.sleeve_position_m = side * s.dogging_start_m[Index(side)];  // on the boundary: a return fires again
    OnChamfer(s, kDoggingRetreat, events);
  }
}

void Plant::OnSplines(PlantState& s, int guard, std::vector<PlantEvent>* events) const {
  Kinematics& x = s.x;
  PlantModes& m = s.mode;
  if (guard == kGearUnlock) {
    Log(events, PlantEventKind::kGearUnlocked, x, SideOf(m.locked_gear), 0.0);
    m.locked_gear = Gear::kNeutral;
    return;
  }
  const int side = m.sleeve == SleeveMode::kDogging ? m.side : SideOf(x.sleeve_position_m);
  if (m.sleeve == SleeveMode::kDogging) Log(events, PlantEventKind::kDoggingMeshed, x, side, s.peak_chamfer_force_N);
  // The splines mesh (5.2, fig. 5.4): the output side, whose inertia the vehicle dominates, takes
  // the residual slip as one plastic impact, J_i·(i·ω_o − ω_i), booked as impact impulse.
  const double impulse = shafts_.inertia_kg_m2() * (shafts_.Reference(side) - x.input_speed_rad_per_s);
  Log(events, PlantEventKind::kGearLocked, x, side, impulse);
  Jolt(s, shafts_.Reference(side));
  m.locked_gear = GearOf(side);
  m.sleeve = SleeveMode::kFree;
  m.side = 0;
  m.flank = 0;
}

void Plant::OnEndStop(PlantState& s, int guard, std::vector<PlantEvent>* events) const {
  Kinematics& x = s.x;
  PlantModes& m = s.mode;
  if (guard == kEndStopRelease) {
    Log(events, PlantEventKind::kEndStopRelease, x, m.side, 0.0);
    m.sleeve = SleeveMode::kFree;
    m.side = 0;
    return;
  }
  const Evaluation e = Evaluate(m, x);
  const int side = SideOf(x.sleeve_position_m);
  const double impact = side * x.sleeve_velocity_m_per_s;
  const double rebound = sleeve_.restitution() * impact;
  Log(events, PlantEventKind::kEndStopImpact, x, side,
      sleeve_.penetration_per_speed_s() * impact + sleeve_.StaticPenetration(side * e.sleeve_other_N));
  x.sleeve_position_m = side * sleeve_.end_stop_m();
  if (rebound > simulation_.contact_rest_speed_m_per_s) {
    x.sleeve_velocity_m_per_s = -side * rebound;
  } else {
    x.sleeve_velocity_m_per_s = 0.0;
    m.sleeve = SleeveMode::kAtEndStop;
    m.side = side;
    Log(events, PlantEventKind::kEndStopRest, x, side, rebound);
  }
}

void Plant::Settle(PlantState& s, std::vector<PlantEvent>* events) const {
  for (int round = 0; round < 8; ++round) {
    const Evaluation e = Evaluate(s.mode, s.x);
    const PlantModes& m = s.mode;
    int guard = -1;
    if (m.fork == ForkMode::kStuck && !fork_.Holds(e.fork_other_N)) guard = kForkBreakaway;
    else if (m.sleeve == SleeveMode::kBlocked && m.side * e.sleeve_other_N <= 0.0) guard = kBlockRelease;
    else if (m.sleeve == SleeveMode::kAtEndStop && m.side * e.sleeve_other_N <= 0.0) guard = kEndStopRelease;
    else if (m.sleeve == SleeveMode::kDogging && e.chamfer_force_N < 0.0) guard = kDoggingSeparation;
    if (guard < 0) return;
    Transition(s, guard, events);
  }
}

}  // namespace dctsync::sim::plant
