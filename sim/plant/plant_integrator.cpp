// The plant integrator: one step in each mode (RK4, AnchoredFork, FreeSleeve), located events, Advance.

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "sim/plant/plant.hpp"
#include "sim/plant/plant_internal.hpp"

namespace dctsync::sim::plant {

using namespace internal;

std::array<double, 7> Plant::Rates(const PlantModes& m, const Evaluation& k1, const Kinematics& y) const {
  if (!Held(m)) return Evaluate(m, y).rate;
  // Fork and sleeve rest, so every force on them but the actuator's (which moves nothing while the
  // fork is stuck) is that of k1; the same sums as Evaluate's, so the result is bitwise the same.
  if (ShaftHeld(m)) return {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, y.input_speed_rad_per_s};
  const double torque = k1.sync_torque_Nm + k1.dogging_torque_Nm + shafts_.Drag(y.input_speed_rad_per_s);
  return {0.0, 0.0, 0.0, 0.0, shafts_.AngularAcceleration(torque), torque, y.input_speed_rad_per_s};
}

void Plant::Step(const PlantState& s, const Evaluation& k1, double dt, Kinematics& out, Evaluation& out_eval) const {
  const bool full = dt == simulation_.max_step_s;
  const double half_decay = full ? decay_half_ : hydraulics_.Decay(0.5 * dt);
  const double full_decay = full ? decay_full_ : half_decay * half_decay;
  const Kinematics& x = s.x;
  Kinematics mid = x, end = x;
  mid.t_s = x.t_s + 0.5 * dt;
  end.t_s = x.t_s + dt;
  mid.p1_Pa = Hydraulics::PressureAfter(x.p1_Pa, s.p1_valve_request_Pa, half_decay);
  mid.p2_Pa = Hydraulics::PressureAfter(x.p2_Pa, s.p2_valve_request_Pa, half_decay);
  end.p1_Pa = Hydraulics::PressureAfter(x.p1_Pa, s.p1_valve_request_Pa, full_decay);
  end.p2_Pa = Hydraulics::PressureAfter(x.p2_Pa, s.p2_valve_request_Pa, full_decay);
  out = end;
  if (Anchored(s.mode)) StepAnchored(s, k1, dt, half_decay, full_decay, out);
  else if (ExactFree(s)) StepFree(s, k1, dt, full_decay, out);
  else StepRk4(s, k1, dt, mid, out);
  out_eval = Evaluate(s.mode, out);
}

void Plant::StepRk4(const PlantState& s, const Evaluation& k1, double dt, const Kinematics& mid,
                    Kinematics& end) const {
  const Kinematics& x = s.x;
  auto set = [&x](Kinematics& y, const std::array<double, 7>& r, double h) {
    y.fork_position_m = x.fork_position_m + h * r[0];
    y.fork_velocity_m_per_s = x.fork_velocity_m_per_s + h * r[1];
    y.sleeve_position_m = x.sleeve_position_m + h * r[2];
    y.sleeve_velocity_m_per_s = x.sleeve_velocity_m_per_s + h * r[3];
    y.input_speed_rad_per_s = x.input_speed_rad_per_s + h * r[4];
    y.shaft_impulse_N_m_s = x.shaft_impulse_N_m_s + h * r[5];
    y.input_angle_rad = x.input_angle_rad + h * r[6];
  };
  Kinematics y = mid;
  set(y, k1.rate, 0.5 * dt);
  const std::array<double, 7> k2 = Rates(s.mode, k1, y);
  set(y, k2, 0.5 * dt);
  const std::array<double, 7> k3 = Rates(s.mode, k1, y);
  y = end;
  set(y, k3, dt);
  const std::array<double, 7> k4 = Rates(s.mode, k1, y);
  std::array<double, 7> r;
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = (k1.rate[i] + 2.0 * (k2[i] + k3[i]) + k4[i]) / 6.0;
  set(end, r, dt);
}

Plant::PistonForces Plant::PistonForcesOf(const PlantState& s) const {
  return {hydraulics_.PistonForce(s.p1_valve_request_Pa, s.p2_valve_request_Pa),
          hydraulics_.PistonForce(s.x.p1_Pa - s.p1_valve_request_Pa, s.x.p2_Pa - s.p2_valve_request_Pa)};
}

AnchoredFork::Motion Plant::AnchoredMotion(const PlantState& s, const AnchoredFork::Kernel& kernel) const {
  const Kinematics& x = s.x;
  const PistonForces f = PistonForcesOf(s);
  return anchored_fork_.After(kernel, x.fork_position_m, x.fork_velocity_m_per_s, x.sleeve_position_m,
                              s.mode.fork_direction, f.constant_N, f.decaying_N);
}

double Plant::HiddenForkReversal(const PlantState& s, double dt) const {
  if (!Anchored(s.mode)) return dt;
  const Kinematics& x = s.x;
  const PistonForces f = PistonForcesOf(s);
  return anchored_fork_.HiddenReversal(dt, x.fork_position_m, x.fork_velocity_m_per_s, x.sleeve_position_m,
                                       s.mode.fork_direction, f.constant_N, f.decaying_N);
}

double Plant::PeakSyncForce(const PlantState& s, const Evaluation& start, const Evaluation& end, double dt) const {
  const Kinematics& x = s.x;
  const int sigma = s.mode.side;
  // σ·dF_s,r/dt at the step's ends, from their evaluations (the sleeve rests: dF_fs/dt = k_fs·v_f + c_fs·a_f).
  auto rise_at = [&](const Evaluation& e) { return sigma * coupling_.Force(e.rate[0], e.rate[1], 0.0, 0.0); };
  if (rise_at(start) <= 0.0 || rise_at(end) >= 0.0) return 0.0;  // no maximum inside the step
  // Returns σ·dF_s,r/dt at t and sets `force` to F_s,r (the sleeve rests: its friction is zero, its detent constant).
  auto rise = [&](double t, double& force) {
    const double decay = hydraulics_.Decay(t);
    const AnchoredFork::Motion f = AnchoredMotion(s, anchored_fork_.KernelOf(t, decay));
    const double coupling = coupling_.Force(f.position_m, f.velocity_m_per_s, x.sleeve_position_m, 0.0);
    const double piston = hydraulics_.PistonForce(Hydraulics::PressureAfter(x.p1_Pa, s.p1_valve_request_Pa, decay),
                                                  Hydraulics::PressureAfter(x.p2_Pa, s.p2_valve_request_Pa, decay));
    const double accel = fork_.Acceleration(s.mode, f.velocity_m_per_s, piston - coupling);
    force = coupling + sleeve_.Detent(x.sleeve_position_m);
    return sigma * coupling_.Force(f.velocity_m_per_s, accel, 0.0, 0.0);  // F_fs is linear: k_fs·v + c_fs·a
  };
  double force = 0.0;
  double lo = 0.0, hi = dt;
  for (int i = 0; i < kPeakBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    (rise(mid, force) > 0.0 ? lo : hi) = mid;
  }
  rise(lo, force);
  return std::max(0.0, sigma * force);
}

void Plant::StepAnchored(const PlantState& s, const Evaluation& k1, double dt, double half_decay, double full_decay,
                         Kinematics& end) const {
  const Kinematics& x = s.x;
  const PlantModes& m = s.mode;
  const AnchoredFork::Kernel half_kernel = anchored_fork_.KernelOf(0.5 * dt, half_decay);
  const AnchoredFork::Motion half = AnchoredMotion(s, half_kernel);
  const AnchoredFork::Motion full = AnchoredMotion(s, anchored_fork_.Doubled(half_kernel, full_decay));
  end.fork_position_m = full.position_m;
  end.fork_velocity_m_per_s = full.velocity_m_per_s;
  if (ShaftHeld(m)) {
    end.input_angle_rad = x.input_angle_rad + dt * x.input_speed_rad_per_s;
    return;
  }
  // The friction torque of the blocker ring (eq. 2.9) or the tooth land is linear in the pressing force
  // σ·F_s,r = σ·(F_fs + F_s,det) (the sleeve rests, so its friction is zero): its impulse in closed form;
  // the drag, slow in ω_i, by RK4 on ω_i − ∫M dt / J_i.
  const double gain = m.sleeve == SleeveMode::kBlocked ? -m.slip_sign_at_block * synchronizer_.gain_m()
                      : m.sleeve == SleeveMode::kOnTip ? -m.slide * teeth_.friction() * teeth_.radius_m()
                                                       : 0.0;
  auto sync_impulse = [&](const AnchoredFork::Motion& f, double t) {
    return gain * m.side * (f.coupling_impulse_N_s + k1.detent_N * t);
  };
  AddShaftImpulse(x, k1.drag_torque_Nm, dt, sync_impulse(half, 0.5 * dt), sync_impulse(full, dt), end);
}

void Plant::AddShaftImpulse(const Kinematics& x, double drag_Nm, double dt, double half_sync, double full_sync,
                            Kinematics& end) const {
  // (1/J_i, not a division: the stages depend on each other, and a division in each would lengthen the chain.)
  const double per_j = shafts_.inverse_inertia_per_kg_m2();
  const double d1 = drag_Nm;
  const double d2 = shafts_.Drag(x.input_speed_rad_per_s + (half_sync + 0.5 * dt * d1) * per_j);
  const double d3 = shafts_.Drag(x.input_speed_rad_per_s + (half_sync + 0.5 * dt * d2) * per_j);
  const double w4 = x.input_speed_rad_per_s + (full_sync + dt * d3) * per_j;
  const double d4 = shafts_.Drag(w4);
  const double impulse = full_sync + dt * (d1 + 2.0 * (d2 + d3) + d4) / 6.0;
  end.input_speed_rad_per_s = x.input_speed_rad_per_s + impulse * per_j;
  end.shaft_impulse_N_m_s = x.shaft_impulse_N_m_s + impulse;
  // θ_i by the same RK4 stages (θ̇ = ω_i at each stage's speed).
  const double w2 = x.input_speed_rad_per_s + (half_sync + 0.5 * dt * d1) * per_j;
  const double w3 = x.input_speed_rad_per_s + (half_sync + 0.5 * dt * d2) * per_j;
  end.input_angle_rad = x.input_angle_rad + dt * (x.input_speed_rad_per_s + 2.0 * (w2 + w3) + w4) / 6.0;
}

void Plant::StepFree(const PlantState& s, const Evaluation& k1, double dt, double full_decay, Kinematics& end) const {
  const Kinematics& x = s.x;
  const PistonForces f = PistonForcesOf(s);
  const int direction = s.mode.fork == ForkMode::kSliding ? s.mode.fork_direction : 0;
  const FreeSleeve::Motion m =
      free_sleeve_.After(free_sleeve_.Segment(x.sleeve_position_m), direction, dt, full_decay, x.fork_position_m,
                         x.fork_velocity_m_per_s, x.sleeve_position_m, x.sleeve_velocity_m_per_s, f.constant_N,
                         f.decaying_N);
  end.fork_position_m = m.fork_position_m;
  end.fork_velocity_m_per_s = m.fork_velocity_m_per_s;
  end.sleeve_position_m = m.sleeve_position_m;
  end.sleeve_velocity_m_per_s = m.sleeve_velocity_m_per_s;
  if (!ShaftHeld(s.mode)) AddShaftImpulse(x, k1.drag_torque_Nm, dt, 0.0, 0.0, end);
  else end.input_angle_rad = x.input_angle_rad + dt * x.input_speed_rad_per_s;
}

double Plant::HiddenCrossing(const PlantState& s, const Evaluation& k1, const GuardValues& g0, const GuardValues& d0,
                             double dt, const GuardValues& g1, const GuardValues& d1) const {
  auto sleeve_position_guard = [](int i) {
    return i == kSyncPositive || i == kSyncNegative || i == kToothPlane || i == kToothRetreat || i == kGearLock ||
           i == kGearUnlock || i == kEndStop || i == kDetentBreakpoint;
  };
  // Guards negative at both ends that rise at the start and fall at the end have a maximum inside:
  // max(g0, g1, −d0, d1) < 0. Most steps have none, which the lowest of these maxima shows without a
  // branch per guard.
  double lowest = 0.0;
  for (int i = 0; i < kGuardCount; ++i)
    lowest = std::min(lowest, std::max(std::max(g0[i], g1[i]), std::max(-d0[i], d1[i])));
  double shortest = dt;
  if (!(lowest < 0.0)) return shortest;
  std::array<bool, kGuardCount> rises_and_falls{};
  for (int i = 0; i < kGuardCount; ++i) rises_and_falls[i] = g0[i] < 0.0 && g1[i] < 0.0 && d0[i] > 0.0 && d1[i] < 0.0;
  // Illinois search for the root of guard `slope_guard`'s slope, its trials at the maximum of the cubic
  // through the guard's values and slopes at the bracket's ends, returning early where any of `group`
  // has reached zero, or once the bracket shows the guard staying below zero.
  auto search = [&](int slope_guard, auto in_group) {
    Kinematics x;
    Evaluation e;
    GuardValues g, d;
    IllinoisBracket b{0.0, dt, d0[slope_guard], d1[slope_guard]};
    // The guard and its slope at the bracket's ends (b's values are the slopes, scaled by the Illinois rule).
    GuardEnds ends{g0[slope_guard], d0[slope_guard], g1[slope_guard], d1[slope_guard]};
    for (int iteration = 0; iteration < kHiddenIterations && b.hi - b.lo > kHiddenResolution * dt; ++iteration) {
      const double width = b.hi - b.lo;
      if (ends.StaysBelowZero(width)) return;
      const double peak = b.lo + width * ends.Cubic(width).Peak(0.1 * kHiddenResolution * dt / width);
      const double t = b.Next(0.5 * kHiddenResolution * dt, peak);
      Step(s, k1, t, x, e);
      Guards(s, x, e, g);
      for (int i = 0; i < kGuardCount; ++i)
        if (in_group(i) && g[i] >= 0.0) {
          shortest = std::min(shortest, t);
          return;
        }
      GuardSlopes(s, x, e, d);
      ends.Set(d[slope_guard] <= 0.0, g[slope_guard], d[slope_guard]);
      b.Update(t, d[slope_guard], d[slope_guard] <= 0.0);
    }
  };
  // The sleeve-position guards (slope ±v_s) share their maximum, where v_s = 0, and those rising
  // together differ by constants: the highest decides for them all. Every other guard is searched alone.
  int highest = -1;
  for (int i = 0; i < kGuardCount; ++i) {
    if (!rises_and_falls[i]) continue;
    if (!sleeve_position_guard(i)) search(i, [i](int j) { return j == i; });
    else if (highest < 0 || g0[i] > g0[highest]) highest = i;
  }
  if (highest >= 0) search(highest, [&](int j) { return sleeve_position_guard(j) && rises_and_falls[j]; });
  return shortest;
}

Plant::Located Plant::Locate(const PlantState& s, const Evaluation& k1, double dt, int guard, double g_lo,
                             double d_lo, double g_hi, double d_hi) const {
  // An Illinois regula falsi bracket on the step length, its trials at the root of the cubic through
  // the guard's values and slopes at the bracket's ends where the guard has a slope; returns a length
  // at which the guard has fired, with the state there (kept from the trial, so the caller need not
  // step there again). A guard starting at zero (a contact left exactly at its boundary) fires only
  // once it is positive: a length too short to move the state would otherwise count and repeat the
  // last event forever.
  const double g_start = g_lo;
  IllinoisBracket b{0.0, dt, g_lo, g_hi};
  const bool sloped = d_lo != 0.0 || d_hi != 0.0;
  GuardEnds ends{g_lo, d_lo, g_hi, d_hi};  // the guard at the bracket's ends
  Located at;
  Kinematics x;
  Evaluation e;
  GuardValues g, d{};  // d stays 0 for a guard without a slope
  for (int iteration = 0; iteration < 100 && b.hi - b.lo > kLocateTolerance_s; ++iteration) {
    const double width = b.hi - b.lo;
    // Aimed half a tolerance beyond the cubic's root (found to a tenth of the tolerance), so that a
    // converged guess fires and ends the search.
    const double guess = sloped ? b.lo + width * ends.Cubic(width).Root(0.1 * kLocateTolerance_s / width) +
                                      0.5 * kLocateTolerance_s
                                : IllinoisBracket::kNoGuess;
    const double tau = b.Next(0.5 * kLocateTolerance_s, guess);
    Step(s, k1, tau, x, e);
    Guards(s, x, e, g);
    if (sloped) GuardSlopes(s, x, e, d);
    const bool fired = Fires(g_start, g[guard]);
    ends.Set(fired, g[guard], d[guard]);
    b.Update(tau, g[guard], fired);
    if (fired) {
      at.inside = true;
      at.x = x;
      at.e = e;
      at.g = g;
      if (WithinToleranceOfRoot(g[guard], d[guard])) break;
    }
  }
  at.dt = b.hi;
  return at;
}

bool Plant::Healthy(const Kinematics& x) const {
  const double p = simulation_.max_abs_position_m, w = simulation_.max_abs_speed_rad_per_s;
  return std::isfinite(x.p1_Pa) && std::isfinite(x.p2_Pa) && std::isfinite(x.fork_velocity_m_per_s) &&
         std::isfinite(x.sleeve_velocity_m_per_s) && std::isfinite(x.shaft_impulse_N_m_s) &&
         std::abs(x.fork_position_m) <= p && std::abs(x.sleeve_position_m) <= p &&
         std::abs(x.input_speed_rad_per_s) <= w;
}

bool Plant::Carry::Matches(const Plant& plant, const PlantState& s) const {
  return plant_ == &plant && x_ == s.x && mode_ == s.mode && p1_valve_request_Pa_ == s.p1_valve_request_Pa &&
         p2_valve_request_Pa_ == s.p2_valve_request_Pa && tooth_anchor_m_ == s.tooth_anchor_m;
}

void Plant::Carry::Keep(const Plant& plant, const PlantState& s, const Evaluation& evaluation,
                        const GuardValues& guards, const GuardValues& slopes) {
  plant_ = &plant;
  x_ = s.x;
  mode_ = s.mode;
  p1_valve_request_Pa_ = s.p1_valve_request_Pa;
  p2_valve_request_Pa_ = s.p2_valve_request_Pa;
  tooth_anchor_m_ = s.tooth_anchor_m;
  evaluation_ = evaluation;
  guards_ = guards;
  slopes_ = slopes;
}

AdvanceSummary Plant::Advance(PlantState& s, double t_end_s, std::vector<PlantEvent>* events,
                              PlantRecorder* recorder, Carry* carry) const {
  // The evaluation, the guards and their slopes at the start and at the end of the step; a step
  // taken without an event swaps the two instead of copying the end to the start.
  struct StepEnd {
    Evaluation e;
    GuardValues g, d;
  };
  std::array<StepEnd, 2> step_ends;
  StepEnd* start = &step_ends[0];
  StepEnd* end = &step_ends[1];
  if (carry && carry->Matches(*this, s)) {
    start->e = carry->evaluation_;
    start->g = carry->guards_;
    start->d = carry->slopes_;
  } else {
    start->e = Evaluate(s.mode, s.x);
    Guards(s, s.x, start->e, start->g);
    GuardSlopes(s, s.x, start->e, start->d);
  }
  // True while `start` holds what Evaluate, Guards and GuardSlopes give at s (a carry may keep it).
  bool start_as_computed = true;
  Kinematics x1;
  // Regular motion needs one step per max_step_s plus a few per located event; far more means the
  // located events chatter (a Zeno sequence) and time no longer advances.
  const double span_steps = std::max(0.0, t_end_s - s.x.t_s) / simulation_.max_step_s;
  const std::uint64_t step_budget = s.steps + static_cast<std::uint64_t>(16.0 * span_steps) + kStallSteps;
  Located earliest;  // set in a step once a guard has fired there (read only then)
  while (s.x.t_s < t_end_s) {
    Evaluation& k1 = start->e;
    GuardValues &g0 = start->g, &d0 = start->d;
    Evaluation& e1 = end->e;
    GuardValues &g1 = end->g, &d1 = end->d;
    if (s.steps > step_budget) return {AdvanceStatus::kStalled, "the integrator stalled: located events chatter"};
    // A request reaching the valve changes the rate of the piston force, and so the start slopes.
    if (ApplyArrivedRequests(s)) GuardSlopes(s, s.x, k1, d0);
    // Step lengths are exact (not t_next − t) so that full steps reuse the cached valve decay.
    double dt = Held(s.mode) || Anchored(s.mode) || ExactFree(s) ? kHeldStepFactor * simulation_.max_step_s
                                                                 : simulation_.max_step_s;
    double t_next = s.x.t_s + dt;
    auto stop_at = [&](double t) {
      if (t < t_next) {
        t_next = t;
        dt = t - s.x.t_s;
      }
    };
    stop_at(t_end_s);
    if (s.pending_head < s.pending.size()) stop_at(s.pending[s.pending_head].arrival_s);
    Step(s, k1, dt, x1, e1);
    Guards(s, x1, e1, g1);
    GuardSlopes(s, x1, e1, d1);
    if (const double hidden = std::min(HiddenCrossing(s, k1, g0, d0, dt, g1, d1), HiddenForkReversal(s, dt));
        hidden < dt) {
      dt = hidden;
      t_next = s.x.t_s + dt;
      Step(s, k1, dt, x1, e1);
      Guards(s, x1, e1, g1);
      GuardSlopes(s, x1, e1, d1);
    }
    double tau = dt;
    int first = -1;  // the guard that fires first, located as `earliest`
    GuardValues d_earliest;  // the slopes at the earliest located instant, once a later guard needs them
    bool have_slopes = false;
    auto keep_if_earlier = [&](int guard, const Located& at) {
      if (first >= 0 && at.dt >= tau) return;
      tau = at.dt;
      first = guard;
      earliest = at;
      have_slopes = false;
    };
    for (int i = 0; i < kGuardCount; ++i) {
      if (!Fires(g0[i], g1[i])) continue;
      if (first < 0 || !earliest.inside) {
        keep_if_earlier(i, Locate(s, k1, dt, i, g0[i], d0[i], g1[i], d1[i]));
        continue;
      }
      // Another guard comes first only if it has fired by the earliest located instant, and shares that
      // instant if it fired within the location tolerance before it; else it is located before it.
      if (!Fires(g0[i], earliest.g[i])) continue;
      if (!have_slopes) GuardSlopes(s, earliest.x, earliest.e, d_earliest);
      have_slopes = true;
      if (WithinToleranceOfRoot(earliest.g[i], d_earliest[i])) continue;
      keep_if_earlier(i, Locate(s, k1, tau, i, g0[i], d0[i], earliest.g[i], d_earliest[i]));
    }
    const bool fired = first >= 0;
    if (fired && tau < dt) {
      x1 = earliest.x;
      e1 = earliest.e;
      g1 = earliest.g;
    }
    if (!fired || tau == dt) x1.t_s = t_next;  // land exactly on the end or the valve switch
    if (s.mode.sleeve == SleeveMode::kOnFlank || s.mode.sleeve == SleeveMode::kOnTip) {
      s.peak_chamfer_force_N = std::max({s.peak_chamfer_force_N, k1.tooth_force_N, e1.tooth_force_N});
      // The sliding friction's work, by the trapezoid over the step.
      s.tooth_energy_J[Index(s.mode.side)] +=
          0.5 * (x1.t_s - s.x.t_s) * (k1.tooth_friction_power_W + e1.tooth_friction_power_W);
    }
    if (s.mode.sleeve == SleeveMode::kBlocked) {
      // At the start (the fork's damper force jumps at arrival), inside and at the end of the step.
      const double inside = Anchored(s.mode) ? PeakSyncForce(s, k1, e1, x1.t_s - s.x.t_s) : 0.0;
      s.peak_sync_force_N =
          std::max({s.peak_sync_force_N, std::abs(k1.sync_force_N), inside, std::abs(e1.sync_force_N)});
    }
    const Kinematics before = s.x;
    s.x = x1;
    ++s.steps;
    s.peak_pressure_Pa = std::max({s.peak_pressure_Pa, x1.p1_Pa, x1.p2_Pa});
    const bool back_inside =
        s.mode.passed_sync_side != 0 && s.mode.passed_sync_side * s.x.sleeve_position_m < sleeve_.sync_position_m();
    if (back_inside) s.mode.passed_sync_side = 0;
    if (recorder) recorder->OnStep(*this, before, s);
    if (!Healthy(s.x)) return {AdvanceStatus::kDiverged, "the plant state became non-finite or left the bounds"};
    if (!fired) {
      std::swap(start, end);
      // The synchronizer's guard is active again: its slope is set, its value stays the inactive one.
      if (back_inside) GuardSlopes(s, s.x, start->e, start->d);
      start_as_computed = !back_inside;
      continue;
    }
    // The fork, the sleeve and the detent segment switch independently: one located instant may switch
    // each (the breakpoints coincide with l_synch, l_dogg,start and the end stops in the default table).
    auto group = [](int guard) { return guard == kForkStop || guard == kForkBreakaway ? 0 : guard == kDetentBreakpoint ? 2 : 1; };
    std::array<bool, 3> switched{};
    switched[group(first)] = true;
    Transition(s, first, events);
    for (int i = 0; i < kGuardCount; ++i)
      if (!switched[group(i)] && Fires(g0[i], g1[i])) {
        switched[group(i)] = true;
        Transition(s, i, events);
      }
    Settle(s, events);
    k1 = Evaluate(s.mode, s.x);
    Guards(s, s.x, k1, g0);
    GuardSlopes(s, s.x, k1, d0);
    start_as_computed = true;
  }
  // Kept before the requests arriving at the end time apply: the slopes are those of the earlier
  // ones, and the next Advance, seeing the new requests, recomputes them.
  if (carry && start_as_computed) carry->Keep(*this, s, start->e, start->g, start->d);
  else if (carry) *carry = Carry{};
  ApplyArrivedRequests(s);
  return {AdvanceStatus::kOk, "reached the end time"};
}

}  // namespace dctsync::sim::plant
