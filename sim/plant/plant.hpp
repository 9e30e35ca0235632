#pragma once
// The synchronizer plant of thesis chapter 2 (figs. 2.1–2.2) and its integrator.
//
// A Plant is const: parameters (the *true* plant), the operating point and the numerics. All
// that changes lives in a PlantState the caller owns. The closed loop calls, per controller
// sample k at t_k:
//   Measurement y = plant.Measure(state.x, &rng);                 // y1, y2, y3
//   ... control software computes p1_req, p2_req ...
//   plant.CommandPressures(state, t_k, p1_req, p2_req);        // reaches the valves at t_k + T_ad
//   plant.Advance(state, t_k + T_s, &events, recorder, &carry); // integrate to the next sample
// (`carry`, optional, hands what the end of one Advance computed to the start of the next; the
// control delay T_cd is the caller's: it issues at t_k what it computed from earlier samples).
//
// Advance integrates with classical RK4 and a step bounded by SimulationParams::max_step_s (32 times
// that while the sleeve is held: with the fork stuck only ω_i is integrated; with the fork sliding
// against the blocked or end-stopped sleeve the fork follows its closed form, AnchoredFork, and ω_i
// takes the sync impulse from it; and 32 times that while the sleeve is free: fork and sleeve follow
// their closed form FreeSleeve on one detent segment, the breakpoints being located events, and only
// ω_i is integrated, by RK4 on the drag). The
// valve lag is solved exactly inside each step, and steps end exactly at the arrival instants
// of delayed pressure requests. Every other discontinuity is located by root finding on a guard
// function (to ≈1e-13 s) and handled there: fork stick↔slip, arrival at ±l_synch (blocking or
// passing), synchronization and release, the dog teeth's events (DogTeeth: the tip plane, flank and
// land touches, separation, retreat, stick/slide, the land's edge and ridge), mesh and lock at
// l_dogg,end, unlock behind the tooth tips, end-stop impact/rest/release. Each is appended to the event log.
// No allocation happens per step unless a recorder allocates; the event log grows only on events.

#include <array>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "sim/config/config.hpp"
#include "sim/params/plant_params.hpp"
#include "sim/params/simulation_params.hpp"
#include "sim/plant/anchored_fork.hpp"
#include "sim/plant/coupling.hpp"
#include "sim/plant/dog_teeth.hpp"
#include "sim/plant/fork.hpp"
#include "sim/plant/free_sleeve.hpp"
#include "sim/plant/hydraulics.hpp"
#include "sim/plant/plant_state.hpp"
#include "sim/plant/position_sensor.hpp"
#include "sim/plant/shafts.hpp"
#include "sim/plant/sleeve.hpp"
#include "sim/plant/synchronizer.hpp"

namespace dctsync::sim::plant {

class Plant;

/// Receives every integration step of Plant::Advance (e.g. to record a trace).
class PlantRecorder {
 public:
  virtual ~PlantRecorder() = default;
  /// Receives one step from `before` to `after.x`; `after.mode` held throughout the step.
  virtual void OnStep(const Plant& plant, const Kinematics& before, const PlantState& after) = 0;
};

/// The operating point and numerics a plant runs with.
struct PlantSetup {
  double oil_temperature_C = 60.0;
  double output_speed_rad_per_s = 100.0;  // ω_o ≥ 0 forward, held constant (the vehicle dominates)
  std::uint64_t seed = 0;                 // tooth-offset draws
  // The tooth offset y₀ at each release as a fraction of the pitch (y₀ = (f − ½)·p); NaN: drawn.
  double tooth_offset_fraction = std::numeric_limits<double>::quiet_NaN();
  SimulationParams simulation;
};

/// Returns the plant as it really is: `config.scenario.truth` factors and detent applied to `config.plant`.
PlantParams TruePlantParams(const config::Config& config);

/// Returns the operating point and numerics of `config` (scenario temperature and speed, seed, simulation).
PlantSetup PlantSetupOf(const config::Config& config);

/// The physical system of chapter 2.
class Plant {
 public:
  /// Builds the plant from validated true parameters `params` and `setup`.
  Plant(const PlantParams& params, const PlantSetup& setup);

  /// Returns the state at t = 0: fork and sleeve at rest in neutral, lines empty, ω_i given (rad/s).
  PlantState InitialState(double input_speed_rad_per_s) const;

  /// Issues pressure requests (Pa) at time `t_s`; they reach the valves at t_s + T_ad, clamped to
  /// [0, p_max]. Requests must be issued in time order and not before the state's time minus T_ad;
  /// throws std::logic_error otherwise.
  void CommandPressures(PlantState& state, double t_s, double p1_request_Pa, double p2_request_Pa) const;

  /// What an Advance leaves for the next: the forces, the guards and their slopes at the state it
  /// ended in. An Advance reuses them only if this plant computed them at this very state (its
  /// continuous part, modes, valve requests and tooth offsets), and recomputes them otherwise.
  class Carry;

  /// Integrates `state` to `t_end_s`, appending located events to `events` and passing every step to
  /// `recorder` (both optional). Returns kDiverged (state left where it failed) if a value becomes
  /// non-finite or leaves the simulation bounds; never throws for numerical outcomes.
  /// `carry` (optional; the same one on every call of a run) keeps what the end of this Advance
  /// computed for the start of the next one (Carry).
  AdvanceSummary Advance(PlantState& state, double t_end_s, std::vector<PlantEvent>* events = nullptr,
                         PlantRecorder* recorder = nullptr, Carry* carry = nullptr) const;

  /// Makes the modes of `state` consistent with its continuous part (stick/slip, contacts), logging to `events`.
  void Settle(PlantState& state, std::vector<PlantEvent>* events) const;

  /// Returns the state at `t_s` inside a step from `before` to `after` (the modes and valve requests of `after`
  /// held throughout), as the integrator moves it: dense output for traces.
  Kinematics Within(const Kinematics& before, const PlantState& after, double t_s) const;

  /// Returns y1 (eq. 2.7, quantised), y2 = ω_i and y3 = ω_o at `x`; adds seeded sensor noise when `rng` is given.
  Measurement Measure(const Kinematics& x, std::mt19937_64* rng) const;

  /// Returns the forces and torques acting at the instant `x` in `mode`.
  PlantSignals Signals(const PlantModes& mode, const Kinematics& x) const;

  /// Returns the tooth offset y in m on `side` at `x`, wrapped over one pitch.
  double ToothOffset(const PlantState& s, const Kinematics& x, int side) const {
    return teeth_.Wrap(UnwrappedOffset(s, x, side));
  }
  /// Returns the slip ω_i − i·ω_o in rad/s to the gear on `side` (+1 positive, −1 negative).
  double Slip(const Kinematics& x, int side) const { return shafts_.Slip(x.input_speed_rad_per_s, side); }

  const Hydraulics& hydraulics() const { return hydraulics_; }
  const Sleeve& sleeve() const { return sleeve_; }
  const DogTeeth& teeth() const { return teeth_; }
  const Shafts& shafts() const { return shafts_; }
  const Synchronizer& synchronizer() const { return synchronizer_; }
  const SimulationParams& simulation() const { return simulation_; }

 private:
  struct Evaluation;
  enum Guard : int;
  static constexpr int kGuardCount = 19;
  using GuardValues = std::array<double, kGuardCount>;

  // y = r·(θ_i − i·ω_o·t) + anchor on `side`, not wrapped.
  double UnwrappedOffset(const PlantState& s, const Kinematics& x, int side) const;
  // y at `x` on `side` continued from the gear gap nearest to it at the state `s` (within one step).
  double CellOffset(const PlantState& s, const Kinematics& x, int side) const;
  // True when the free sleeve at `x` is among the teeth on `side` (between the tips and the mesh): beyond
  // the tip plane, or on it moving in (on it moving out it is behind, so that a return fires the plane).
  bool InToothZone(const Kinematics& x, int side) const {
    const double q = side * x.sleeve_position_m;
    return q > teeth_.tip_m() || (q == teeth_.tip_m() && side * x.sleeve_velocity_m_per_s > 0.0);
  }
  // The tooth plane velocities (q̇, ẏ = r·slip) at `x` on `side`.
  ToothVelocity ToothVelocityOf(const Kinematics& x, int side) const;
  // Sets the sleeve velocity and ω_i to the tooth plane velocities `v` on `side`, booking the energy lost.
  void ApplyToothVelocity(PlantState& s, int side, const ToothVelocity& v) const;
  // True when the fork is stuck and the sleeve blocked or at an end stop: nothing stiff moves, only
  // the pressures (solved exactly) and ω_i change, so the step may exceed max_step_s.
  static bool Held(const PlantModes& mode);
  // True when the fork slides against a held sleeve (blocked or at an end stop) and AnchoredFork
  // moves it in closed form.
  bool Anchored(const PlantModes& mode) const;
  // True when the sleeve is free and FreeSleeve moves fork and sleeve in closed form on the detent
  // segment holding the sleeve at the start of the step (simulation.free_motion = "exact").
  bool ExactFree(const PlantState& s) const;
  Evaluation Evaluate(const PlantModes& mode, const Kinematics& x) const;
  // The RK4 stage rates at `y`; in a held mode only ω_i's, with the other forces taken from `k1`.
  std::array<double, 7> Rates(const PlantModes& mode, const Evaluation& k1, const Kinematics& y) const;
  void Step(const PlantState& s, const Evaluation& k1, double dt, Kinematics& out, Evaluation& out_eval) const;
  // The RK4 step of Step from `s` to `end` (pressures of `mid` and `end` already set).
  void StepRk4(const PlantState& s, const Evaluation& k1, double dt, const Kinematics& mid, Kinematics& end) const;
  // The piston force's constant part (from the valve requests) and its part following the valve lag.
  struct PistonForces {
    double constant_N;
    double decaying_N;
  };
  PistonForces PistonForcesOf(const PlantState& s) const;
  // Returns where the fork of an Anchored step of length dt from `s` has reversed inside the step
  // though its velocity has the same sign at both ends (AnchoredFork::HiddenReversal); dt otherwise.
  double HiddenForkReversal(const PlantState& s, double dt) const;
  // The AnchoredFork motion a step `kernel` after `s`.
  AnchoredFork::Motion AnchoredMotion(const PlantState& s, const AnchoredFork::Kernel& kernel) const;
  // The largest |F_s,s| strictly inside an Anchored blocked step of length dt from `s` (evaluated as
  // `start`) to its end (evaluated as `end`); 0 if F_s,s is monotone.
  double PeakSyncForce(const PlantState& s, const Evaluation& start, const Evaluation& end, double dt) const;
  // The closed-form step of Step for an Anchored mode, given the valve decays over dt/2 and dt.
  void StepAnchored(const PlantState& s, const Evaluation& k1, double dt, double half_decay, double full_decay,
                    Kinematics& end) const;
  // The closed-form step of Step for an ExactFree state, given the valve decay over dt.
  void StepFree(const PlantState& s, const Evaluation& k1, double dt, double full_decay, Kinematics& end) const;
  // Sets ω_i and the shaft impulse at the end of a step of length dt from `x` on which the sync torque
  // gives the impulses `half_sync`, `full_sync` over dt/2 and dt in closed form, the drag (torque
  // `drag_Nm` at `x`) by RK4 on ω_i − ∫M_a dt / J_i.
  void AddShaftImpulse(const Kinematics& x, double drag_Nm, double dt, double half_sync, double full_sync,
                       Kinematics& end) const;
  void Guards(const PlantState& s, const Kinematics& x, const Evaluation& e, GuardValues& g) const;
  // The guard (and its slope at velocity v) of the sleeve at `position_m` leaving the detent segment that
  // holds it at the start `s` of the step: the table's kinks end steps, closed form or RK4.
  double DetentBreakpointGuard(const PlantState& s, double position_m) const;
  double DetentBreakpointSlope(const PlantState& s, double position_m, double velocity_m_per_s) const;
  // Sets `d` to the slopes dg/dt of the guards at `x` that have one in closed form (0 for the others).
  void GuardSlopes(const PlantState& s, const Kinematics& x, const Evaluation& e, GuardValues& d) const;
  // Returns a step length ≤ dt at which a guard that is negative at both ends of the step from `s`
  // (guards g0, slopes d0) to the end (g1, d1) but rises and falls inside it has reached zero (a double
  // crossing the ends do not show); dt if none. A bracket whose ends bound the guard below zero
  // (GuardEnds::StaysBelowZero) ends the search without a trial.
  double HiddenCrossing(const PlantState& s, const Evaluation& k1, const GuardValues& g0, const GuardValues& d0,
                        double dt, const GuardValues& g1, const GuardValues& d1) const;
  // A step length at which a guard has fired, with the state, forces and guards there.
  struct Located;
  // Locates where `guard` (value g_lo and slope d_lo at the start, g_hi and d_hi at dt; a slope 0 where
  // GuardSlopes gives none) fires inside the step of length dt from `s`, to kLocateTolerance_s (a
  // fired trial whose linear extrapolation puts the root within it ends the search).
  Located Locate(const PlantState& s, const Evaluation& k1, double dt, int guard, double g_lo, double d_lo,
                 double g_hi, double d_hi) const;
  // Handles the located event of `guard` at s.x: one handler per contact kind below.
  void Transition(PlantState& s, int guard, std::vector<PlantEvent>* events) const;
  // The fork's static friction: the fork stops (sticks or reverses) or breaks away.
  void OnForkFriction(PlantState& s, int guard, std::vector<PlantEvent>* events) const;
  // The blocker ring: the sleeve arrives at a synchronizer (blocks or passes), synchronizes or is released.
  void OnBlockerRing(PlantState& s, int guard, std::vector<PlantEvent>* events) const;
  // The dog teeth: the sleeve meets the tip plane, touches a flank or the land, separates, retreats,
  // sticks or slides, drops off the land into a gap or ratchets over a ridge.
  void OnTeeth(PlantState& s, int guard, std::vector<PlantEvent>* events) const;
  // A touch on flank `flank` (±1) or the land (0): the impact, then a bounce or a sustained contact.
  void Touch(PlantState& s, int side, int flank, std::vector<PlantEvent>* events) const;
  // A tooth contact whose sliding stopped (or a held one breaking away): held, or sliding the way it is pushed.
  void Restick(PlantState& s) const;
  // The splines: the gear locks (the residual slip as one impact) or unlocks.
  void OnSplines(PlantState& s, int guard, std::vector<PlantEvent>* events) const;
  // The sleeve's end stops: an impact (rebound or rest) or the release from rest.
  void OnEndStop(PlantState& s, int guard, std::vector<PlantEvent>* events) const;
  // Draws the tooth offset y₀ on `side` as the blocker ring lets the sleeve go.
  void DrawToothOffset(PlantState& s, int side, std::vector<PlantEvent>* events) const;
  // Sets ω_i to `input_speed_rad_per_s` in one impact, booking J_i·Δω_i as impact impulse.
  void Jolt(PlantState& s, double input_speed_rad_per_s) const;
  void Log(std::vector<PlantEvent>* events, PlantEventKind kind, const Kinematics& x, int side, double value) const;
  // Logs a tooth event with its flank, the offset on `side` and `detail`.
  void LogTooth(std::vector<PlantEvent>* events, PlantEventKind kind, const PlantState& s, int side, double value,
                int flank, double detail) const;
  bool Healthy(const Kinematics& x) const;
  // Moves the valve requests that have arrived by the state's time to the valves; true if any did.
  static bool ApplyArrivedRequests(PlantState& s);

  Hydraulics hydraulics_;
  Fork fork_;
  AnchoredFork anchored_fork_;
  FreeSleeve free_sleeve_;
  Coupling coupling_;
  PositionSensor sensor_;
  Sleeve sleeve_;
  DogTeeth teeth_;
  Synchronizer synchronizer_;
  Shafts shafts_;
  SimulationParams simulation_;
  double speed_noise_rad_per_s_;
  std::uint64_t seed_;
  double tooth_offset_fraction_;
  // exp(−h/(2 a_h)) and exp(−h/a_h) for the full step h = max_step_s.
  double decay_half_;
  double decay_full_;
};

// Forces, torques and the rates of [x_f, v_f, x_s, v_s, ω_i, impulse] at one instant.
struct Plant::Evaluation {
  double actuator_N = 0.0;
  double coupling_N = 0.0;
  double fork_other_N = 0.0;   // F_a,r: all forces on the fork but its friction
  double fork_friction_N = 0.0;
  double sleeve_other_N = 0.0;  // F_s,r: all forces on the sleeve but blocking, the dog teeth, end stop
  double detent_N = 0.0;
  double sync_force_N = 0.0;
  double dogging_force_N = 0.0;
  double chamfer_force_N = 0.0;  // the tooth contact's normal force, ≥ 0 while it presses
  double tooth_force_N = 0.0;    // the axial force the teeth press the sleeve back with (the second bump)
  double tooth_tangential_N = 0.0;  // held on a flank: the friction force the contact needs (along t)
  double tooth_friction_power_W = 0.0;  // power the sliding tooth contact dissipates
  double end_stop_force_N = 0.0;
  double sync_torque_Nm = 0.0;
  double dogging_torque_Nm = 0.0;
  double drag_torque_Nm = 0.0;
  std::array<double, 7> rate{};  // and θ_i
};

class Plant::Carry {
 private:
  friend class Plant;
  // True when the evaluation, guards and slopes below are those of `plant` at the state recorded here.
  bool Matches(const Plant& plant, const PlantState& s) const;
  // Records `s` and what `plant` computed there.
  void Keep(const Plant& plant, const PlantState& s, const Evaluation& evaluation, const GuardValues& guards,
            const GuardValues& slopes);

  const Plant* plant_ = nullptr;  // none: nothing kept
  Kinematics x_;
  PlantModes mode_;
  double p1_valve_request_Pa_ = 0.0;
  double p2_valve_request_Pa_ = 0.0;
  std::array<double, 2> tooth_anchor_m_{};
  Evaluation evaluation_;
  GuardValues guards_{}, slopes_{};
};

}  // namespace dctsync::sim::plant
