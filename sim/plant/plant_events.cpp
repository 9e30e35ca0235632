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

void Plant::DrawToothOffset(PlantState& s, int side, std::vector<PlantEvent>* events) const {
  const std::size_t i = Index(side);
  const double fraction = std::isnan(tooth_offset_fraction_) ? NextUniform(s.rng_state) : tooth_offset_fraction_;
  const double y0 = (fraction - 0.5) * teeth_.pitch_m();
  s.tooth_anchor_m[i] = 0.0;
  s.tooth_anchor_m[i] = y0 - UnwrappedOffset(s, s.x, side);
  s.tooth_drawn[i] = true;
  s.tooth_touched[i] = false;
  s.tooth_energy_J[i] = 0.0;
  s.peak_chamfer_force_N = 0.0;
  LogTooth(events, PlantEventKind::kToothOffsetDrawn, s, side, y0, 0, 0.0);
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
      if (ExactFree(s)) g[kDetentBreakpoint] = DetentBreakpointGuard(s, position);
      if (locked) {
        g[kGearUnlock] = teeth_.tip_m() - SideOf(m.locked_gear) * position;
        break;
      }
      // A sleeve let through after synchronizing does not arrive again until it has been back inside.
      if (m.passed_sync_side != 1) g[kSyncPositive] = position - sleeve_.sync_position_m();
      if (m.passed_sync_side != -1) g[kSyncNegative] = -position - sleeve_.sync_position_m();
      const int side = SideOf(position);
      if (m.passed_sync_side != side) break;
      // Behind the tips (judged at the step's start) only the tip plane; in the gap funnel the flanks.
      const double q = side * position;
      if (!InToothZone(s.x, side)) {
        g[kToothPlane] = q - teeth_.tip_m();
        break;
      }
      const double y = CellOffset(s, x, side);
      g[kFlankPositive] = -teeth_.FlankGap(1, q, y);
      g[kFlankNegative] = -teeth_.FlankGap(-1, q, y);
      g[kToothRetreat] = teeth_.tip_m() - q;
      g[kGearLock] = q - teeth_.mesh_m();
      break;
    }
    case SleeveMode::kBlocked:
      g[kSynchronized] = -m.slip_sign_at_block * Slip(x, m.side);
      g[kBlockRelease] = -m.side * e.sleeve_other_N;
      break;
    case SleeveMode::kOnFlank: {
      const double q = m.side * position;
      g[kContactRelease] = -e.chamfer_force_N;
      if (m.slide == 0) {
        g[kContactSlide] = std::abs(e.tooth_tangential_N) - teeth_.friction() * e.chamfer_force_N;
        break;
      }
      g[kContactSlide] = -m.slide * m.side * x.sleeve_velocity_m_per_s;
      g[kDetentBreakpoint] = DetentBreakpointGuard(s, position);  // RK4 steps end at the detent's kinks
      g[kToothRetreat] = teeth_.tip_m() - q;
      g[kGearLock] = q - teeth_.mesh_m();
      break;
    }
    case SleeveMode::kOnTip: {
      g[kContactRelease] = -e.chamfer_force_N;
      if (m.slide == 0) {
        g[kContactSlide] = std::abs(e.drag_torque_Nm) - teeth_.friction() * teeth_.radius_m() * e.chamfer_force_N;
        break;
      }
      g[kContactSlide] = -m.slide * Slip(x, m.side);
      const double y = std::abs(CellOffset(s, x, m.side));
      g[kLandEdge] = teeth_.land_edge_m() - y;
      g[kRidge] = y - 0.5 * teeth_.pitch_m();
      break;
    }
    case SleeveMode::kAtEndStop:
      g[kEndStopRelease] = -m.side * e.sleeve_other_N;
      break;
  }
}

double Plant::DetentBreakpointGuard(const PlantState& s, double position_m) const {
  const std::size_t segment = free_sleeve_.Segment(s.x.sleeve_position_m);
  return std::max(position_m - free_sleeve_.upper_m(segment), free_sleeve_.lower_m(segment) - position_m);
}

double Plant::DetentBreakpointSlope(const PlantState& s, double position_m, double velocity_m_per_s) const {
  const std::size_t segment = free_sleeve_.Segment(s.x.sleeve_position_m);
  return position_m - free_sleeve_.upper_m(segment) > free_sleeve_.lower_m(segment) - position_m ? velocity_m_per_s
                                                                                                 : -velocity_m_per_s;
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
      const int side = SideOf(position);
      d[kEndStop] = side * v;
      if (m.locked_gear != Gear::kNeutral) {
        d[kGearUnlock] = -SideOf(m.locked_gear) * v;
      } else {
        if (m.passed_sync_side != 1) d[kSyncPositive] = v;
        if (m.passed_sync_side != -1) d[kSyncNegative] = -v;
        if (m.passed_sync_side == side) {
          if (!InToothZone(s.x, side)) {
            d[kToothPlane] = side * v;
          } else {
            const ToothVelocity tv = ToothVelocityOf(x, side);
            d[kFlankPositive] = -teeth_.FlankGapRate(1, tv);
            d[kFlankNegative] = -teeth_.FlankGapRate(-1, tv);
            d[kToothRetreat] = -side * v;
            d[kGearLock] = side * v;
          }
        }
      }
      if (ExactFree(s)) d[kDetentBreakpoint] = DetentBreakpointSlope(s, position, v);
      return;
    }
    case SleeveMode::kOnFlank:
      if (m.slide == 0) return;
      d[kContactSlide] = -m.slide * m.side * e.rate[3];
      d[kDetentBreakpoint] = DetentBreakpointSlope(s, position, v);
      d[kToothRetreat] = -m.side * v;
      d[kGearLock] = m.side * v;
      return;
    case SleeveMode::kOnTip: {
      if (m.slide == 0) return;
      d[kContactSlide] = -m.slide * e.rate[4];
      const double y_rate = teeth_.radius_m() * Slip(x, m.side) * (CellOffset(s, x, m.side) >= 0.0 ? 1.0 : -1.0);
      d[kLandEdge] = -y_rate;
      d[kRidge] = y_rate;
      return;
    }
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

void Plant::LogTooth(std::vector<PlantEvent>* events, PlantEventKind kind, const PlantState& s, int side,
                     double value, int flank, double detail) const {
  if (!events) return;
  Log(events, kind, s.x, side, value);
  events->back().flank = flank;
  events->back().tooth_offset_m = ToothOffset(s, s.x, side);
  events->back().detail = detail;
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
    case kToothPlane:
    case kFlankPositive:
    case kFlankNegative:
    case kToothRetreat:
    case kContactRelease:
    case kContactSlide:
    case kLandEdge:
    case kRidge:
      return OnTeeth(s, guard, events);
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
    const int side = m.side;
    m.sleeve = SleeveMode::kFree;
    m.side = 0;
    if (guard == kSynchronized) {
      m.passed_sync_side = side;
      DrawToothOffset(s, side, events);  // ∫slip over a synchronization spans many pitches
    }
    return;
  }
  const int side = guard == kSyncPositive ? 1 : -1;
  const double slip = Slip(x, side);
  if (std::abs(slip) < sleeve_.min_blocking_slip_rad_per_s()) {
    Log(events, PlantEventKind::kSyncPassed, x, side, 0.0);
    m.passed_sync_side = side;
    if (!s.tooth_drawn[Index(side)]) DrawToothOffset(s, side, events);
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

void Plant::Touch(PlantState& s, int side, int flank, std::vector<PlantEvent>* events) const {
  PlantModes& m = s.mode;
  const ToothVelocity before = ToothVelocityOf(s.x, side);
  const ToothImpact impact = flank == 0 ? teeth_.TipImpact(before) : teeth_.FlankImpact(flank, before);
  s.tooth_touched[Index(side)] = true;
  LogTooth(events, PlantEventKind::kToothTouch, s, side, impact.normal_impulse_N_s, flank,
           side * s.x.sleeve_position_m - teeth_.tip_m());
  ToothVelocity after = impact.after;
  if (flank != 0) s.x.sleeve_position_m = side * teeth_.OnFlankPlane(flank, CellOffset(s, s.x, side));
  const double separating = flank == 0 ? -after.q_m_per_s : teeth_.FlankGapRate(flank, after);
  if (separating > simulation_.contact_rest_speed_m_per_s) {  // a rebound: the sleeve stays free
    ApplyToothVelocity(s, side, after);
    if (flank == 0) {
      // Off the land it is behind the tips at once: the bounce is logged here, and the sleeve starts just
      // behind the tip plane, so that its return fires the plane's guard (a retreat guard starting at zero
      // would miss an excursion out and back within one step).
      s.x.sleeve_position_m = side * std::nextafter(teeth_.tip_m(), 0.0);
      LogTooth(events, PlantEventKind::kToothRetreat, s, side, s.peak_chamfer_force_N, 0, 0.0);
      s.tooth_touched[Index(side)] = false;
    }
    return;
  }
  // Too slow a rebound to leave (the fork presses the sleeve back at once): it rests in contact.
  if (flank == 0) {
    after.q_m_per_s = 0.0;
    s.x.sleeve_position_m = side * teeth_.tip_m();
  } else {
    // A plastic normal impulse takes the residual rebound; a tangentially stuck impact leaves it at rest.
    after = impact.stuck ? ToothVelocity{} : teeth_.OntoFlank(flank, after);
  }
  ApplyToothVelocity(s, side, after);
  m.sleeve = flank == 0 ? SleeveMode::kOnTip : SleeveMode::kOnFlank;
  m.side = side;
  m.flank = flank;
  const double sliding = flank == 0 ? after.y_m_per_s : teeth_.FlankSlideRate(flank, after);
  m.slide = sliding > 0.0 ? 1 : sliding < 0.0 ? -1 : 0;
  if (m.slide == 0) Restick(s);
}

void Plant::Restick(PlantState& s) const {
  PlantModes& m = s.mode;
  m.slide = 0;
  s.x.sleeve_velocity_m_per_s = 0.0;
  if (m.sleeve == SleeveMode::kOnFlank) {
    Jolt(s, shafts_.Reference(m.side));
    const Evaluation held = Evaluate(m, s.x);
    if (std::abs(held.tooth_tangential_N) <= teeth_.friction() * held.chamfer_force_N) return;
    m.slide = teeth_.FlankPushDirection(m.flank, m.side * held.sleeve_other_N,
                                        held.drag_torque_Nm / teeth_.radius_m());
    return;
  }
  // On the land the slip has reached zero: held while the drag stays within the land's friction.
  Jolt(s, shafts_.Reference(m.side));
  const Evaluation held = Evaluate(m, s.x);
  if (std::abs(held.drag_torque_Nm) <= teeth_.friction() * teeth_.radius_m() * held.chamfer_force_N) return;
  m.slide = held.drag_torque_Nm > 0.0 ? 1 : -1;
}

void Plant::OnTeeth(PlantState& s, int guard, std::vector<PlantEvent>* events) const {
  Kinematics& x = s.x;
  PlantModes& m = s.mode;
  const int side = m.sleeve == SleeveMode::kFree ? SideOf(x.sleeve_position_m) : m.side;
  const std::size_t i = Index(side);
  auto release = [&](PlantEventKind kind) {
    LogTooth(events, kind, s, side, s.peak_chamfer_force_N, m.flank, 0.0);
    m.sleeve = SleeveMode::kFree;
    m.side = 0;
    m.flank = 0;
    m.slide = 0;
  };
  switch (guard) {
    case kToothPlane:
      // In the gap funnel nothing touches; on the land the tips meet.
      if (std::abs(ToothOffset(s, x, side)) > teeth_.land_edge_m()) {
        x.sleeve_position_m = side * teeth_.tip_m();
        Touch(s, side, 0, events);
      }
      return;
    case kFlankPositive:
    case kFlankNegative:
      return Touch(s, side, guard == kFlankPositive ? 1 : -1, events);
    case kToothRetreat:
      if (s.tooth_touched[i]) {
        release(PlantEventKind::kToothRetreat);
        s.tooth_touched[i] = false;
      } else {
        release(PlantEventKind::kToothSeparation);
      }
      return;
    case kContactRelease:
      return release(PlantEventKind::kToothSeparation);
    case kContactSlide:
      if (m.slide != 0) return Restick(s);
      // A held contact breaks away the way the applied forces push it.
      if (m.sleeve == SleeveMode::kOnFlank) {
        const Evaluation e = Evaluate(m, x);
        m.slide = teeth_.FlankPushDirection(m.flank, side * e.sleeve_other_N, e.drag_torque_Nm / teeth_.radius_m());
      } else {
        m.slide = shafts_.Drag(x.input_speed_rad_per_s) > 0.0 ? 1 : -1;
      }
      return;
    case kLandEdge:
      // Off the land onto the chamfer's edge, moving towards the gap: the flank falls away below it.
      m.sleeve = SleeveMode::kFree;
      m.side = 0;
      m.flank = 0;
      m.slide = 0;
      return;
    case kRidge:
      LogTooth(events, PlantEventKind::kToothRatchet, s, side, 0.0, 0, 0.0);
      return;
    default:
      return;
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
  const int side = m.sleeve == SleeveMode::kOnFlank ? m.side : SideOf(x.sleeve_position_m);
  // On a flank the whole slip is the indexing's, −d·k·q̇; a sleeve tooth entering untouched adds none.
  const double indexing_slip = m.sleeve == SleeveMode::kOnFlank ? Slip(x, side) : 0.0;
  LogTooth(events, PlantEventKind::kTeethMeshed, s, side, s.peak_chamfer_force_N, m.flank, indexing_slip);
  // The splines mesh (5.2, fig. 5.4): the output side, whose inertia the vehicle dominates, takes
  // the residual slip as one plastic impact, J_i·(i·ω_o − ω_i), booked as impact impulse.
  const double impulse = shafts_.inertia_kg_m2() * (shafts_.Reference(side) - x.input_speed_rad_per_s);
  LogTooth(events, PlantEventKind::kGearLocked, s, side, impulse, 0, s.tooth_energy_J[Index(side)]);
  Jolt(s, shafts_.Reference(side));
  m.locked_gear = GearOf(side);
  m.sleeve = SleeveMode::kFree;
  m.side = 0;
  m.flank = 0;
  m.slide = 0;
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
    else if ((m.sleeve == SleeveMode::kOnFlank || m.sleeve == SleeveMode::kOnTip) && e.chamfer_force_N < 0.0)
      guard = kContactRelease;
    if (guard < 0) return;
    Transition(s, guard, events);
  }
}

}  // namespace dctsync::sim::plant
