#pragma once
// State, events and per-instant signals of the synchronizer plant (thesis chapter 2).
//
// Slip convention (docs/model.md, erratum 5): slip = ω_i − RotSpeedReference with
// RotSpeedReference = i·ω_o and ω_o ≥ 0 when driving forward. The thesis' eq. 2.14 writes
// ω_i + i·ω_o with ω_o negative forward; both give the same number, this form is used everywhere.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "sim/params/scenario_params.hpp"

namespace dctsync::sim::plant {

/// Fork friction mode of eq. 2.3: held by static friction, or sliding against Coulomb friction.
enum class ForkMode : std::uint8_t { kStuck, kSliding };

/// Sleeve contact mode.
enum class SleeveMode : std::uint8_t {
  kFree,       // moving; only the fork, friction and detent act (and the splines, when locked)
  kBlocked,    // held at ±l_synch by the blocker ring while the slip is not synchronized (eq. 2.9)
  kOnFlank,    // in contact with a dog-tooth chamfer flank: sliding along it (turning the input
               // shaft, eqs. 2.11–2.12) or held on it by friction
  kOnTip,      // resting on the tooth tips' land, the teeth sliding past under the slip or held by friction
  kAtEndStop,  // resting against an end stop
};

/// The continuously evolving part of the state, SI.
struct Kinematics {
  double t_s = 0.0;
  double p1_Pa = 0.0;
  double p2_Pa = 0.0;
  double fork_position_m = 0.0;
  double fork_velocity_m_per_s = 0.0;
  double sleeve_position_m = 0.0;
  double sleeve_velocity_m_per_s = 0.0;
  double input_speed_rad_per_s = 0.0;
  // θ_i = ∫ω_i dt, rad: with the gear's i·ω_o·t it gives the relative tooth angle ψ (dψ/dt = slip).
  double input_angle_rad = 0.0;
  // ∫ (sync + dog-teeth + drag torque) dt while the input shaft is not locked to a gear, N m s.
  // With PlantState::impact_impulse_N_m_s: J_i·Δω_i = Δshaft_impulse + Δimpact_impulse.
  double shaft_impulse_N_m_s = 0.0;
  bool operator==(const Kinematics&) const = default;
};

/// The discrete modes; constant between located events.
struct PlantModes {
  ForkMode fork = ForkMode::kStuck;
  int fork_direction = 0;    // ±1 while sliding: the sign of the fork velocity
  SleeveMode sleeve = SleeveMode::kFree;
  int side = 0;              // ±1 while blocked, on the teeth or at an end stop: the gear side
  int slip_sign_at_block = 0;  // sign of the slip when the blocking began
  int flank = 0;             // ±1 on a flank: the one at offset y > 0 (+1) or y < 0 (−1)
  int slide = 0;             // on the teeth: the sliding direction (on a flank the sign of v_t, +1 inward;
                             // on the tips the sign of the slip), 0 held by friction
  int passed_sync_side = 0;  // ±1 once let through on that side, until the sleeve is back inside
  Gear locked_gear = Gear::kNeutral;  // the gear the input shaft is locked to (splines meshed)
  bool operator==(const PlantModes&) const = default;
};

/// A pressure request on its way to the valve (actuator delay T_ad).
struct PendingRequest {
  double arrival_s = 0.0;  // issue time + T_ad
  double p1_Pa = 0.0;
  double p2_Pa = 0.0;
};

/// Everything the plant needs to continue from an instant. Plain data; a Plant advances it.
struct PlantState {
  Kinematics x;
  PlantModes mode;
  // The requests now acting on the valves (issued T_ad ago, clamped to [0, p_max]).
  double p1_valve_request_Pa = 0.0;
  double p2_valve_request_Pa = 0.0;
  // The most recent requests issued (for traces).
  double p1_request_Pa = 0.0;
  double p2_request_Pa = 0.0;
  // Requests not yet at the valve, in arrival order, from index pending_head on.
  std::vector<PendingRequest> pending;
  std::size_t pending_head = 0;
  // Per side [positive, negative]: the tooth offset is y = r·(θ_i − i·ω_o·t) + tooth_anchor_m, wrapped
  // over one pitch (DogTeeth); the anchor is set when the blocker ring releases, from the offset y₀
  // drawn then (uniform over a pitch from `rng_state`, or the scenario's fixed fraction). Before the
  // first draw (`tooth_drawn`) the offset is that of θ_i = 0 at a gap's centre, which nothing reads.
  std::array<double, 2> tooth_anchor_m{};
  std::array<bool, 2> tooth_drawn{};
  // A touch happened since the sleeve last came up to the tooth tips (a retreat after it is a bounce).
  std::array<bool, 2> tooth_touched{};
  // Energy the teeth dissipated (impacts and sliding friction) since the draw, J.
  std::array<double, 2> tooth_energy_J{};
  std::uint64_t rng_state = 0;
  // Angular impulse the impacts (chamfer touches, the lock) have given the input shaft since t = 0,
  // N m s: each is J_i times the jump in ω_i it causes.
  double impact_impulse_N_m_s = 0.0;
  // Running peaks: pressure over the run; sync force over the current blocking; axial tooth contact
  // force since the tooth offset was drawn (the second bump).
  double peak_pressure_Pa = 0.0;
  double peak_sync_force_N = 0.0;
  double peak_chamfer_force_N = 0.0;
  std::uint64_t steps = 0;  // integration steps taken
};

/// What happened at a located discontinuity.
enum class PlantEventKind : std::uint8_t {
  kForkStick,         // the fork stopped and static friction holds it
  kForkSlip,          // static friction broke away
  kSyncArrival,       // the sleeve reached ±l_synch with |slip| ≥ the blocking limit: blocked
  kSyncPassed,        // it reached ±l_synch with a smaller slip: no blocking (thesis' plant, 5.2)
  kSynchronized,      // the slip reached zero: the blocker ring lets the sleeve pass
  kSyncReleased,      // the net force pulled the sleeve back from the synchronization position
  kToothOffsetDrawn,  // the blocker ring let the sleeve go: the tooth offset y₀ is drawn (value: y₀, m)
  kToothTouch,        // the sleeve tooth hit a chamfer flank or the tip land (value: normal impulse, N s;
                      // flank: ±1, 0 the land; detail: depth q − q_tip, m; speeds those before the impact)
  kToothSeparation,   // a sustained tooth contact ended with the sleeve in the gap funnel (value: peak tooth force)
  kToothRetreat,      // the sleeve withdrew behind the tooth tips after a touch: a bounce (value: peak tooth force)
  kToothRatchet,      // on the tip land a gear tooth's ridge passed the sleeve tooth: a tooth ratcheted (clash)
  kTeethMeshed,       // the sleeve tooth entered the gear gap at l_dogg,end (value: peak tooth force;
                      // detail: the slip the flank's indexing imposed, −d·k·q̇, rad/s; 0 entering untouched)
  kGearLocked,        // the teeth meshed: input shaft locked to the gear (value: the lock's angular impulse
                      // on the input shaft, N m s; slip: the slip just before; detail: energy the teeth
                      // dissipated since the draw, J)
  kGearUnlocked,      // the sleeve withdrew below l_dogg,start: input shaft free
  kEndStopImpact,     // the sleeve hit an end stop (value: peak penetration, m)
  kEndStopRest,       // it came to rest against the end stop
  kEndStopRelease,    // the net force pulled it off the end stop
};

/// Returns the snake_case name of an event kind as written in metrics.json.
const char* EventKindName(PlantEventKind kind);

/// One located event. Speeds are those just before the event's velocity jump.
struct PlantEvent {
  PlantEventKind kind = PlantEventKind::kForkStick;
  double t_s = 0.0;
  int side = 0;  // ±1 gear side, 0 for fork events
  double sleeve_position_m = 0.0;
  double sleeve_velocity_m_per_s = 0.0;
  double slip_rad_per_s = 0.0;  // to the gear on `side` (the positive gear for fork events)
  double value = 0.0;           // kind-specific, see PlantEventKind
  int flank = 0;                // tooth events: the flank (±1) or 0
  double tooth_offset_m = std::numeric_limits<double>::quiet_NaN();  // tooth events: the offset y on `side`
  double detail = 0.0;          // kind-specific, see PlantEventKind
};

/// The forces and torques at one instant, for traces (signs: positive towards +l / accelerating ω_i).
struct PlantSignals {
  double actuator_force_N = 0.0;    // A_1·p_1 − A_2·p_2 (eq. 2.2)
  double coupling_force_N = 0.0;    // F_fs (eq. 2.5), on the fork with a minus sign
  double fork_friction_N = 0.0;     // F_a,sc + F_a,vf (eqs. 2.3–2.4)
  double sync_force_N = 0.0;        // F_s,s (eq. 2.9), acting on the sleeve with a minus sign
  double detent_force_N = 0.0;      // F_s,det (eq. 2.10)
  double dogging_force_N = 0.0;     // F_s,dogg (eq. 2.12): the dog teeth's axial force on the sleeve
  double end_stop_force_N = 0.0;    // resting-contact force, acting on the sleeve
  double sync_torque_Nm = 0.0;      // M_a (eq. 2.15)
  double dogging_torque_Nm = 0.0;   // the dog teeth's torque on the input shaft
  double drag_torque_Nm = 0.0;      // M_drag (truth model)
  double slip_positive_rad_per_s = 0.0;
  double slip_negative_rad_per_s = 0.0;
};

/// The three measurements the control software sees (figure 2.1).
struct Measurement {
  double y1_fork_position_m = 0.0;
  double y2_input_speed_rad_per_s = 0.0;
  double y3_output_speed_rad_per_s = 0.0;
};

/// Why an Advance stopped.
enum class AdvanceStatus : std::uint8_t {
  kNotRun,
  kOk,
  kDiverged,  // a value became non-finite or left the simulation bounds
  kStalled,   // more integration steps than any regular motion over the interval needs (event chatter)
};

/// Summary of one Advance call.
struct AdvanceSummary {
  AdvanceStatus status = AdvanceStatus::kNotRun;
  const char* message = "not run";  // static text
};

}  // namespace dctsync::sim::plant
